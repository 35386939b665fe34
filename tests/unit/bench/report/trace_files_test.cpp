#include "hil/bench/trace/trace_files.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "example_trace.hpp"
#include "hil/bench/trace/file_io.hpp"
#include "hil/bench/trace/trace_hash.hpp"
#include "temp_dir.hpp"

namespace hil::bench::trace {
namespace {

std::string slurp(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

// Stands in for the candump -L codec: a trivially checkable text, not the format.
CandumpCodec fake_candump() {
  CandumpCodec codec;
  codec.render = [](const TraceHeader&, const std::vector<WireEvent>& events) {
    return "fake candump of " + std::to_string(events.size()) + " frames\n";
  };
  codec.parse = [](std::string_view, std::string_view) -> Result<std::vector<WireEvent>> {
    return std::vector<WireEvent>{{5, WireDirection::kFirmwareToHost, CanFrameRecord{0x123, 1, {9}}}};
  };
  return codec;
}

Trace can_trace() {
  Trace trace = test::make_example_trace();
  trace.header.wire_medium = WireMedium::kCan;
  trace.header.link_spec = "can:vcan0";
  trace.wire_events = {{5, WireDirection::kFirmwareToHost, CanFrameRecord{0x123, 1, {9}}}};
  return trace;
}

TEST(TraceFiles, DirectoryReadsBackAsTheSameTrace) {
  const test::TempDir dir("trace-roundtrip");
  const Trace trace = test::make_example_trace();
  const auto hash = write_trace_directory(dir.path() / "run", trace, {});
  ASSERT_TRUE(hash.ok()) << hash.error().message;
  const auto read = read_trace_directory(dir.path() / "run", {});
  ASSERT_TRUE(read.ok()) << read.error().message;
  EXPECT_EQ(*read, trace);
  EXPECT_EQ(read_trace_hash(dir.path() / "run").value(), *hash);
}

TEST(TraceFiles, TheCorruptionAuditIsInRunJsonOfAuditedRunsOnly) {
  const test::TempDir dir("trace-audit");
  Trace audited = test::make_example_trace();
  audited.audit = CorruptionAudit{343, 17, 18, 17, 0};
  ASSERT_TRUE(write_trace_directory(dir.path() / "audited", audited, {}).ok());
  ASSERT_TRUE(write_trace_directory(dir.path() / "plain", test::make_example_trace(), {}).ok());
  const auto read = read_trace_directory(dir.path() / "audited", {});
  ASSERT_TRUE(read.ok()) << read.error().message;
  EXPECT_EQ(read->audit, audited.audit);
  const auto text = [&](const char* run) {
    return read_whole_file(dir.path() / run / "run.json").value();
  };
  EXPECT_NE(text("audited").find("\"corruption_audit\": {\n  \"frames_sent\": 343,"),
            std::string::npos);
  // A run without the audit keeps the run.json (and trace hash) it had before the audit.
  EXPECT_EQ(text("plain").find("corruption_audit"), std::string::npos);
  EXPECT_FALSE(read_trace_directory(dir.path() / "plain", {})->audit.has_value());
}

TEST(TraceFiles, AnInconclusiveVerdictReadsBackAndOnlyItHasTheKey) {
  const test::TempDir dir("trace-inconclusive");
  Trace loaded = test::make_example_trace();
  loaded.verdict.passed = false;
  loaded.verdict.inconclusive = "machine too loaded: 1 of 300 control ticks started late";
  ASSERT_TRUE(write_trace_directory(dir.path() / "run", loaded, {}).ok());
  const auto read = read_trace_directory(dir.path() / "run", {});
  ASSERT_TRUE(read.ok()) << read.error().message;
  EXPECT_EQ(read->verdict, loaded.verdict);
}

TEST(TraceFiles, ManifestListsEachFileWithSizeAndHash) {
  const test::TempDir dir("trace-manifest");
  const Trace trace = test::make_example_trace();
  const auto hash = write_trace_directory(dir.path(), trace, {});
  ASSERT_TRUE(hash.ok()) << hash.error().message;
  const auto manifest = nlohmann::json::parse(slurp(dir.path() / "manifest.json"));
  EXPECT_EQ(manifest.at("format"), "hilbench-trace");
  ASSERT_EQ(manifest.at("files").size(), 3U);
  const std::array<std::string, 3> names{"run.json", "samples.csv", "wire.log"};
  for (std::size_t i = 0; i < names.size(); ++i) {
    const auto& file = manifest.at("files").at(i);
    const std::string bytes = slurp(dir.path() / names.at(i));
    EXPECT_EQ(file.at("name"), names.at(i));
    EXPECT_EQ(file.at("bytes").get<std::size_t>(), bytes.size());
    EXPECT_EQ(file.at("fnv1a64"), format_hash(fnv1a64(bytes)));
  }
  EXPECT_EQ(manifest.at("trace_hash"), format_hash(*hash));
  EXPECT_EQ(trace_hash(trace, {}).value(), *hash);
}

TEST(TraceFiles, AnEditedRecordingIsReportedNotRead) {
  const test::TempDir dir("trace-edited");
  ASSERT_TRUE(write_trace_directory(dir.path(), test::make_example_trace(), {}).ok());
  std::string csv = slurp(dir.path() / "samples.csv");
  csv[csv.size() - 2] = csv[csv.size() - 2] == '1' ? '2' : '1';
  std::ofstream(dir.path() / "samples.csv", std::ios::binary) << csv;
  const auto read = read_trace_directory(dir.path(), {});
  ASSERT_FALSE(read.ok());
  EXPECT_EQ(read.error().code, ErrorCode::kBadFile);
  EXPECT_NE(read.error().message.find("samples.csv: size or hash differs from manifest.json"),
            std::string::npos)
      << read.error().message;
}

TEST(TraceFiles, CanTracesUseTheCandumpHook) {
  const Trace trace = can_trace();
  const auto without_hook = render_data_files(trace, {});
  ASSERT_FALSE(without_hook.ok());
  EXPECT_EQ(without_hook.error().code, ErrorCode::kMissingHook);

  const test::TempDir dir("trace-can");
  const auto hash = write_trace_directory(dir.path(), trace, fake_candump());
  ASSERT_TRUE(hash.ok()) << hash.error().message;
  EXPECT_EQ(slurp(dir.path() / "wire.candump.log"), "fake candump of 1 frames\n");
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "wire.log"));
  const auto read = read_trace_directory(dir.path(), fake_candump());
  ASSERT_TRUE(read.ok()) << read.error().message;
  EXPECT_EQ(*read, trace);
  EXPECT_EQ(read_trace_directory(dir.path(), {}).error().code, ErrorCode::kMissingHook);
}

TEST(TraceFiles, InconsistentTracesAreRefusedWithTheSampleIndex) {
  Trace trace = test::make_example_trace();
  trace.samples.at(4).wheel_speed_rad_s.pop_back();
  const auto files = render_data_files(trace, {});
  ASSERT_FALSE(files.ok());
  EXPECT_EQ(files.error().code, ErrorCode::kInconsistentTrace);
  EXPECT_NE(files.error().message.find("sample 4 has 3 wheel speeds"), std::string::npos)
      << files.error().message;

  Trace backwards = test::make_example_trace();
  backwards.samples.at(2).time_us = backwards.samples.at(1).time_us;
  EXPECT_FALSE(render_data_files(backwards, {}).ok());

  Trace bad_wheel = test::make_example_trace();
  bad_wheel.header.wheel_names.at(0) = "Front Left";
  EXPECT_FALSE(render_data_files(bad_wheel, {}).ok());
}

TEST(TraceFiles, UnwritableDirectoryIsAnError) {
  const test::TempDir dir("trace-unwritable");
  std::ofstream(dir.path() / "file") << "x";
  const auto hash = write_trace_directory(dir.path() / "file" / "run", test::make_example_trace(), {});
  ASSERT_FALSE(hash.ok());
  EXPECT_EQ(hash.error().code, ErrorCode::kIo);
  EXPECT_NE(hash.error().message.find("cannot create directory"), std::string::npos);
}

}  // namespace
}  // namespace hil::bench::trace
