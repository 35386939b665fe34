// A candump log the bench recorded (the in-process CAN scenario: configuration, then a stream
// of forward wheel commands and heartbeats), behind a Hello, replayed by can-utils' canplayer
// onto vcan0 while hilemu serves can:vcan0. candump records the bus meanwhile; the bench's
// reader reads that log back, and hilemu must have answered the Hello and turned every wheel
// forward as commanded.
// Needs vcan0 up (ci/vcan-uml).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "hil/bench/hilemu_client/hilemu_process.hpp"
#include "hil/bench/trace/candump_codec.hpp"
#include "hil/bench/trace/candump_wire_log.hpp"
#include "hil/bench/trace/trace_files.hpp"
#include "hil/protocol/can.hpp"
#include "hil/protocol/protocol.hpp"
#include "hilbench_cli.hpp"

namespace hil::bench::test {
namespace {

namespace proto = hil::protocol;
using trace::WireDirection;
using trace::WireEvent;

std::string slurp(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<WireEvent> read_log(const std::filesystem::path& path) {
  auto events = trace::parse_candump_wire_log(slurp(path), path.string());
  EXPECT_TRUE(events.ok()) << events.error().message;
  return events.ok() ? std::move(events).value() : std::vector<WireEvent>{};
}

std::vector<WireEvent> in_direction(const std::vector<WireEvent>& events, WireDirection direction) {
  std::vector<WireEvent> kept;
  std::copy_if(events.begin(), events.end(), std::back_inserter(kept),
               [direction](const WireEvent& event) { return event.direction == direction; });
  return kept;
}

proto::CanFrame can_frame(const WireEvent& event) {
  const auto& record = std::get<trace::CanFrameRecord>(event.payload);
  proto::CanFrame frame{record.id, record.len, {}};
  std::copy(record.data.begin(), record.data.end(), frame.data);
  return frame;
}

// The host's Hello at time 0, then `frames` 200 ms later: hilemu answers a Hello within a
// few milliseconds, and 200 ms leaves room for scheduling inside User-Mode Linux, so the
// firmware has agreed on the version before the first command arrives.
std::vector<WireEvent> after_a_hello(const std::vector<WireEvent>& frames) {
  constexpr std::uint64_t kHandshakeLeadUs = 200'000;
  proto::CanSender host(proto::kDefaultNodeId);
  proto::CanFrame hello;
  EXPECT_EQ(host.encode(proto::Hello{proto::kProtocolVersion}, hello), proto::Error::Ok);
  trace::CanFrameRecord record{hello.id, hello.len, {}};
  std::copy(hello.data, hello.data + proto::kCanMaxDataBytes, record.data.begin());
  std::vector<WireEvent> out{WireEvent{0, WireDirection::kHostToFirmware, record}};
  const std::uint64_t first_us = frames.front().time_us;
  for (WireEvent event : frames) {
    event.time_us = event.time_us - first_us + kHandshakeLeadUs;
    out.push_back(event);
  }
  return out;
}

// What the firmware side of a captured bus said, decoded as the bench's host would.
struct FirmwareReplies {
  bool hello_reply = false;
  bool hello_acknowledged = false;
  // Telemetry samples per port with the wheel clearly turning forward or backward.
  std::array<int, 4> forward_samples{};
  std::array<int, 4> backward_samples{};
  std::uint32_t rejected = 0;
};

// A wheel is clearly turning above 100 BEMF counts: far above the standstill noise and the
// small negative targets (about -35 counts/s) the recorded run ends with to stop, far below
// the ~900 counts of its 0.6 m/s cruise.
constexpr int kTurningCounts = 100;

FirmwareReplies decode_replies(const std::vector<WireEvent>& firmware_frames) {
  FirmwareReplies replies;
  proto::CanReceiver host(proto::kDefaultNodeId);
  for (const WireEvent& event : firmware_frames) {
    proto::CanRecord record;
    if (host.accept(can_frame(event), record).status != proto::CanRxStatus::Accepted) continue;
    proto::HelloReply hello;
    proto::Ack ack;
    proto::MotorTelemetry telemetry;
    if (record.id == static_cast<std::uint8_t>(proto::MessageId::HelloReply) &&
        proto::decode_payload(record.payload, hello) == proto::Error::Ok) {
      replies.hello_reply = hello.protocol_version == proto::kProtocolVersion;
    } else if (record.id == static_cast<std::uint8_t>(proto::MessageId::Ack) &&
               proto::decode_payload(record.payload, ack) == proto::Error::Ok) {
      replies.hello_acknowledged |=
          ack.message_id == static_cast<std::uint8_t>(proto::MessageId::Hello) &&
          ack.result == proto::Error::Ok;
    } else if (record.id == static_cast<std::uint8_t>(proto::MessageId::MotorTelemetry) &&
               proto::decode_payload(record.payload, telemetry) == proto::Error::Ok) {
      replies.forward_samples[telemetry.motor] += telemetry.bemf_counts > kTurningCounts ? 1 : 0;
      replies.backward_samples[telemetry.motor] += telemetry.bemf_counts < -kTurningCounts ? 1 : 0;
    }
  }
  replies.rejected = host.counters().rejected();
  return replies;
}

// candump in the background on the frames the test reads: the host's (0x000-0x1FF), the
// replies and status (0x200-0x23F) and motor telemetry (0x300-0x30F). Inside User-Mode Linux
// candump reads more slowly than hilemu sends, so its socket buffer (-r, 8 MiB) holds the whole
// run, and it exits by itself after 1.5 s without a frame (-T) once hilemu has stopped, having
// read everything; its exit status lands in CAPTURE.status.
void start_candump(const std::filesystem::path& capture) {
  const std::string path = capture.string();
  const CommandRun started = run_command(
      "(candump -T 1500 -r 8388608 -L vcan0,000:600,200:7C0,300:7F0 >" + path + " 2>" + path +
      ".err; echo $? >" + path + ".status) >/dev/null 2>&1 &");
  ASSERT_EQ(started.exit_code, 0) << started.output;
}

// Until candump has exited (its status file exists); 20 s bounds the drain on a loaded UML.
bool wait_for_candump(const std::filesystem::path& capture) {
  const std::filesystem::path status = capture.string() + ".status";
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (std::chrono::steady_clock::now() < deadline) {
    if (std::filesystem::exists(status) && std::filesystem::file_size(status) > 0) {
      const std::string code = slurp(status);
      EXPECT_EQ(code, "0\n") << "candump: " << slurp(capture.string() + ".err");
      return true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ADD_FAILURE() << "candump did not exit within 20 s of the bus going quiet";
  return false;
}

class CanplayerIntoHilemu : public ::testing::Test {
 protected:
  std::filesystem::path dir_ = std::filesystem::path(HIL_BINARY_DIR) / "test-tmp" /
                               ("canplayer-hilemu-" + std::to_string(::getpid()));
  void SetUp() override {
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override {
    if (!HasFailure()) std::filesystem::remove_all(dir_);  // kept to look at otherwise
  }
};

TEST_F(CanplayerIntoHilemu, HilemuAnswersTheHelloAndTurnsTheWheelsAsTheRecordedRunCommanded) {
  // 1. The bench records a CAN run: its trace directory holds wire.candump.log.
  const CommandRun run = hilbench(std::string("run ") + HIL_SOURCE_DIR +
                                  "/fixtures/scenarios/link/mecanum_forward_can_frames.yaml "
                                  "--trace " + (dir_ / "trace").string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  std::filesystem::path recorded;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(dir_ / "trace")) {
    if (entry.path().filename() == trace::kCanWireFileName) recorded = entry.path();
  }
  ASSERT_FALSE(recorded.empty()) << "no " << trace::kCanWireFileName << " under " << dir_;

  // 2. Only the host's half is replayed: the recorded firmware's frames would share
  // identifiers with hilemu's own and could not be told apart on the bus. A trace starts
  // after the handshake (docs/trace-format.md), so the log canplayer gets opens with the
  // host's Hello, as the run's connection did, and the recorded frames follow it.
  const std::vector<WireEvent> recorded_host_frames =
      in_direction(read_log(recorded), WireDirection::kHostToFirmware);
  ASSERT_GT(recorded_host_frames.size(), 50U);
  const std::vector<WireEvent> host_frames = after_a_hello(recorded_host_frames);
  trace::TraceHeader header;  // no CAN interface in the spec: the log names can0, as recorded
  const std::filesystem::path host_log = dir_ / "host.candump.log";
  std::ofstream(host_log) << trace::candump_codec().render(header, host_frames);

  // 3. hilemu on vcan0, candump listening, canplayer replaying the host's frames in real
  // time (from their recorded gaps), then hilemu stopped so the bus goes quiet.
  hilemu_client::HilemuOptions options;
  options.executable = HILEMU_EXE;
  options.arguments = {"--link", "can:vcan0", "--seed", "7", "--plant", plant_file()};
  auto hilemu = hilemu_client::HilemuProcess::start(options);
  ASSERT_TRUE(hilemu.ok()) << hilemu.error().message;
  const std::filesystem::path captured = dir_ / "bus.candump.log";
  start_candump(captured);
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  const CommandRun played = run_command("canplayer -I " + host_log.string() + " vcan0=can0");
  const hilemu_client::HilemuExit exit = hilemu->stop();
  ASSERT_EQ(played.exit_code, 0) << played.output;
  EXPECT_TRUE(exit.clean()) << exit.describe() << "\n" << hilemu->stderr_tail();
  ASSERT_TRUE(wait_for_candump(captured));

  // 4. The bus as candump saw it, read back by the bench.
  const std::vector<WireEvent> bus = read_log(captured);
  const std::vector<WireEvent> replayed = in_direction(bus, WireDirection::kHostToFirmware);
  ASSERT_EQ(replayed.size(), host_frames.size()) << "canplayer put every host frame on vcan0";
  for (std::size_t i = 0; i < replayed.size(); ++i) {
    ASSERT_EQ(replayed[i].payload, host_frames[i].payload) << "frame " << i;
  }
  const FirmwareReplies replies = decode_replies(in_direction(bus, WireDirection::kFirmwareToHost));
  EXPECT_TRUE(replies.hello_reply) << "hilemu answered the replayed Hello";
  EXPECT_TRUE(replies.hello_acknowledged);
  EXPECT_EQ(replies.rejected, 0U);
  for (std::size_t port = 0; port < 4; ++port) {
    RecordProperty("port" + std::to_string(port) + "_forward_samples",
                   replies.forward_samples[port]);
    // Forward on every port, as the recorded run commanded (its expectation: port0..3
    // positive), and never clearly backward. 20 samples is 0.1 s of 200 Hz telemetry, a
    // small part of the ~3.5 s drive even when hilemu slips behind real time in UML.
    EXPECT_GE(replies.forward_samples[port], 20) << "port " << port;
    EXPECT_EQ(replies.backward_samples[port], 0) << "port " << port;
  }
}

}  // namespace
}  // namespace hil::bench::test
