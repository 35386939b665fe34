// Fixture recordings (trace files plus recording.json): what hilbench record writes and what
// comparisons and replays read back.
#include "hil/bench/trace/fixture_recording.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "hil/bench/trace/candump_codec.hpp"
#include "recording_fixture.hpp"
#include "temp_dir.hpp"

namespace hil::bench::trace {
namespace {

RecordingProvenance provenance() {
  RecordingProvenance out;
  out.scenario = "wheel_order/mecanum_forward";
  out.scenario_file = "../scenario.yaml";
  out.seed = 1;
  out.bench_version = "0.1.0";
  out.bench_commit = "0123abcd";
  out.command = "hilbench record s.yaml --out r --seed 1 --force";
  return out;
}

class FixtureRecordingTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    trace_ = new Trace(test::run_trace(test::bundled_scenario("wheel_order/mecanum_forward")));
  }
  static void TearDownTestSuite() { delete trace_; }
  static Trace* trace_;
  test::TempDir dir_{"fixture-recording"};
};
Trace* FixtureRecordingTest::trace_ = nullptr;

TEST_F(FixtureRecordingTest, ReadsBackTheTraceAndItsProvenance) {
  const auto path = dir_.path() / "rec";
  auto hash =
      write_fixture_recording(path, *trace_, trace::candump_codec(), provenance(), false);
  ASSERT_TRUE(hash.ok()) << hash.error().message;
  auto read = read_fixture_recording(path, trace::candump_codec());
  ASSERT_TRUE(read.ok()) << read.error().message;
  EXPECT_EQ(read->trace.samples, trace_->samples);
  EXPECT_EQ(read->trace.wire_events, trace_->wire_events);
  RecordingProvenance expected = provenance();
  expected.trace_hash = *hash;
  EXPECT_EQ(read->provenance, expected);
}

TEST_F(FixtureRecordingTest, RefusesToOverwriteUnlessAsked) {
  const auto path = dir_.path() / "rec";
  ASSERT_TRUE(
      write_fixture_recording(path, *trace_, trace::candump_codec(), provenance(), false).ok());
  auto again =
      write_fixture_recording(path, *trace_, trace::candump_codec(), provenance(), false);
  ASSERT_FALSE(again.ok());
  EXPECT_NE(again.error().message.find("--force"), std::string::npos) << again.error().message;
  EXPECT_TRUE(
      write_fixture_recording(path, *trace_, trace::candump_codec(), provenance(), true).ok());
}

TEST_F(FixtureRecordingTest, OverwritingRemovesTheOtherMediumsWireLog) {
  const auto path = dir_.path() / "rec";
  std::filesystem::create_directories(path);
  std::ofstream(path / kCanWireFileName) << "(0.000000) can0 123#00\n";
  ASSERT_TRUE(
      write_fixture_recording(path, *trace_, trace::candump_codec(), provenance(), true).ok());
  EXPECT_FALSE(std::filesystem::exists(path / kCanWireFileName));
  EXPECT_TRUE(std::filesystem::exists(path / kSerialWireFileName));
}

TEST_F(FixtureRecordingTest, ATraceReplacedBehindItsProvenanceIsReported) {
  const auto path = dir_.path() / "rec";
  const auto other = dir_.path() / "other";
  ASSERT_TRUE(
      write_fixture_recording(path, *trace_, trace::candump_codec(), provenance(), false).ok());
  Trace changed = *trace_;
  changed.samples.back().truth_world.x_m += 1e-3;
  ASSERT_TRUE(write_trace_directory(other, changed, trace::candump_codec()).ok());
  for (const std::string_view name :
       {kManifestFileName, kRunFileName, kSamplesFileName, kSerialWireFileName}) {
    std::filesystem::copy_file(other / name, path / name,
                               std::filesystem::copy_options::overwrite_existing);
  }
  auto read = read_fixture_recording(path, trace::candump_codec());
  ASSERT_FALSE(read.ok());
  EXPECT_NE(read.error().message.find("regenerate the recording with: hilbench record"),
            std::string::npos)
      << read.error().message;
}

TEST(RecordingJson, ABrokenFileSaysWhereAndWhatToDo) {
  auto parsed =
      parse_recording_json(R"({"format": "hilbench-recording", "version": 1})", "r/recording.json");
  ASSERT_FALSE(parsed.ok());
  EXPECT_EQ(parsed.error().code, ErrorCode::kBadFile);
  EXPECT_EQ(parsed.error().message.rfind("r/recording.json: ", 0), 0U) << parsed.error().message;
  EXPECT_NE(parsed.error().message.find("regenerate"), std::string::npos);
}

}  // namespace
}  // namespace hil::bench::trace
