// A run's wire as pcapng: the fixture recordings, captured, decode in Debian's tshark with the
// generated dissector exactly as the bench's decoder decodes the same packets, losing no frame;
// and `hilbench run --pcap`/`--trace` and `hilbench record --pcap` write that capture without
// touching the trace files or their hash.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>

#include "../hilbench_cli.hpp"
#include "hil/bench/trace/candump_codec.hpp"
#include "hil/bench/trace/file_io.hpp"
#include "hil/bench/trace/trace_files.hpp"
#include "hil/bench/trace/wire_pcapng.hpp"
#include "hil/protocol/serial.hpp"
#include "temp_dir.hpp"
#include "tshark.hpp"

namespace hil::bench::test {
namespace {

using ::testing::HasSubstr;
namespace tr = hil::bench::trace;

struct FrameCounts {
  std::size_t host_to_firmware = 0;
  std::size_t firmware_to_host = 0;
};

// Frames per direction as the bench's receivers find them in the trace's wire events: the
// serial deframer over each direction's byte stream, one frame per CAN event.
FrameCounts frames_in(const tr::Trace& trace) {
  FrameCounts counts;
  protocol::Deframer deframers[2];
  for (const tr::WireEvent& event : trace.wire_events) {
    const bool to_firmware = event.direction == tr::WireDirection::kHostToFirmware;
    std::size_t& count = to_firmware ? counts.host_to_firmware : counts.firmware_to_host;
    const auto* chunk = std::get_if<tr::SerialChunk>(&event.payload);
    if (chunk == nullptr) {
      ++count;
      continue;
    }
    std::span<const std::uint8_t> rest(chunk->bytes);
    while (!rest.empty()) {
      const auto pushed = deframers[to_firmware ? 0 : 1].push(rest);
      count += pushed.result.status == protocol::RxStatus::Frame ? 1U : 0U;
      rest = rest.subspan(pushed.consumed);
    }
  }
  return counts;
}

class RecordingCapture : public ::testing::TestWithParam<const char*> {};

TEST_P(RecordingCapture, DecodesInTsharkAsTheBenchDecodesItFieldByField) {
  ASSERT_EQ(hil::test::tshark_problem(), "");
  const std::string name = GetParam();
  auto trace = tr::read_trace_directory(std::string(HIL_SOURCE_DIR) + "/fixtures/recordings/" + name,
                                        tr::candump_codec());
  ASSERT_TRUE(trace.ok()) << trace.error().message;
  TempDir dir("wire-pcapng-" + name);
  const std::string capture = (dir.path() / "wire.pcapng").string();
  ASSERT_TRUE(tr::write_wire_pcapng(capture, trace.value()).ok());

  const hil::test::BenchCapture bench = hil::test::bench_decode(capture);
  ASSERT_EQ(bench.problem, "");
  const FrameCounts frames = frames_in(trace.value());
  EXPECT_EQ(bench.host_to_firmware, frames.host_to_firmware) << "every frame of the recording, one packet each";
  EXPECT_EQ(bench.firmware_to_host, frames.firmware_to_host);
  const hil::test::TsharkRows decoded = hil::test::tshark_fields(capture, hil::test::comparison_fields());
  ASSERT_EQ(decoded.problem, "");
  const hil::test::FieldComparison comparison = hil::test::compare_capture(decoded.rows, bench.packets);
  std::printf("recording %s: %zu packets (%zu host to firmware, %zu firmware to host); %s\n", name.c_str(),
              bench.packets.size(), bench.host_to_firmware, bench.firmware_to_host, comparison.summary().c_str());
  EXPECT_TRUE(comparison.differences.empty()) << comparison.details();
  EXPECT_EQ(comparison.equal, comparison.compared);
  EXPECT_GT(comparison.compared, 10000);
}

// One recording of each link kind: serial (in process) and CAN.
INSTANTIATE_TEST_SUITE_P(Fixtures, RecordingCapture, ::testing::Values("mecanum_strafe_right", "mecanum_forward_can"));

const std::string kScenario = std::string(HIL_SOURCE_DIR) + "/fixtures/scenarios/recordings/mecanum_strafe_right.yaml";

TEST(WirePcapngCli, RunWritesTheCaptureBesideTheTraceAndToPcapOutsideTheHash) {
  TempDir dir("wire-pcapng-run");
  const std::string pcap = (dir.path() / "run.pcapng").string();
  const std::string traces = (dir.path() / "traces").string();
  const CliRun run = run_hilbench("run " + kScenario + " --seed 1 --trace " + traces + " --pcap " + pcap);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const std::filesystem::path trace_dir = std::filesystem::path(traces) / "mecanum_strafe_right";
  const auto beside = tr::read_whole_file(trace_dir / tr::kWireCaptureFileName);
  const auto given = tr::read_whole_file(pcap);
  ASSERT_TRUE(beside.ok() && given.ok()) << run.output;
  EXPECT_EQ(beside.value(), given.value()) << "one run, one capture, byte for byte";
  const auto manifest = tr::read_whole_file(trace_dir / tr::kManifestFileName);
  ASSERT_TRUE(manifest.ok());
  EXPECT_THAT(manifest.value(), ::testing::Not(HasSubstr("pcapng"))) << "not a data file of the trace";
  // The recording of the same scenario and seed holds the same trace hash: the capture moved none.
  const auto recorded = tr::read_trace_hash(std::string(HIL_SOURCE_DIR) + "/fixtures/recordings/mecanum_strafe_right");
  const auto hash = tr::read_trace_hash(trace_dir);
  ASSERT_TRUE(recorded.ok() && hash.ok());
  EXPECT_EQ(hash.value(), recorded.value());
  EXPECT_EQ(given.value(), tr::render_wire_pcapng(tr::read_trace_directory(trace_dir, tr::candump_codec()).value()));
}

TEST(WirePcapngCli, PcapTakesOneRunAndSaysWhatToDoWithSeveral) {
  TempDir dir("wire-pcapng-several");
  const CliRun run = run_hilbench("run " + kScenario + " --seeds 2 --pcap " + (dir.path() / "x.pcapng").string());
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_THAT(run.output, HasSubstr("takes the capture of one run, and these are 2"));
  EXPECT_THAT(run.output, HasSubstr("--trace DIR (each run's wire.pcapng)"));
}

TEST(WirePcapngCli, RecordWritesTheCaptureOutsideTheRecording) {
  TempDir dir("wire-pcapng-record");
  const std::string pcap = (dir.path() / "record.pcapng").string();
  const std::filesystem::path out = dir.path() / "rec";
  const CliRun run = run_hilbench("record " + kScenario + " --out " + out.string() + " --seed 1 --pcap " + pcap);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto written = tr::read_whole_file(pcap);
  const auto recording = tr::read_trace_directory(out, tr::candump_codec());
  ASSERT_TRUE(written.ok() && recording.ok());
  EXPECT_EQ(written.value(), tr::render_wire_pcapng(recording.value()));
  EXPECT_FALSE(std::filesystem::exists(out / tr::kWireCaptureFileName)) << "fixture recordings stay text";
}

TEST(WirePcapngCli, AnUnwritablePcapIsAFileErrorWithExitCode2) {
  const CliRun run = run_hilbench("run " + kScenario + " --pcap /nonexistent-dir/x.pcapng");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_THAT(run.output, HasSubstr("/nonexistent-dir/x.pcapng"));
}

}  // namespace
}  // namespace hil::bench::test
