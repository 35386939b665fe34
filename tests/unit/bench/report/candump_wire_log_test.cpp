// Reading candump -L logs back into wire events: the direction recovered from the identifier,
// the bench's own CAN traces round-tripping with the directions the recorder saw, a log that
// can-utils' candump wrote on vcan0 against hilemu, and malformed lines named by file:line.
#include "hil/bench/trace/candump_wire_log.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "hil/bench/trace/candump_codec.hpp"
#include "hil/bench/scenario/runner.hpp"
#include "hil/bench/scenario/scenario_file.hpp"
#include "hil/bench/trace/trace_files.hpp"
#include "hil/protocol/can.hpp"
#include "hil/protocol/descriptor.hpp"
#include "hil/protocol/protocol.hpp"
#include "temp_dir.hpp"

namespace hil::bench::trace {
namespace {

using ::testing::HasSubstr;
namespace proto = hil::protocol;

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(CanFrameDirection, EveryMessageOfTheTableOnEveryNodeHasItsTableDirection) {
  for (const proto::MessageDescriptor& message : proto::messages()) {
    const WireDirection expected = message.direction == proto::Direction::HostToFirmware
                                       ? WireDirection::kHostToFirmware
                                       : WireDirection::kFirmwareToHost;
    for (std::uint8_t node = 0; node <= proto::kMaxNodeId; ++node) {
      EXPECT_EQ(can_frame_direction(proto::can_identifier(message.id, node)), expected)
          << message.name << " node " << int{node};
    }
  }
}

TEST(CanFrameDirection, IdentifiersOfUndefinedMessagesHaveNone) {
  EXPECT_FALSE(proto::find_message(0x7F));
  EXPECT_EQ(can_frame_direction(proto::can_identifier(0x7F, 1)), std::nullopt);
  EXPECT_EQ(can_frame_direction(0x800), std::nullopt) << "past 11 bits";
}

TEST(CandumpWireLog, ReadsLinesWithTimestampsAndRecoveredDirections) {
  const auto events = parse_candump_wire_log(
      "(0.000000) can0 111#0100\n"
      "\n"
      "(0.001250) can0 201#010203040500\r\n"
      "(1.500000) can0 301#0000000000000000\n"
      "(1.500000) can0 301#\n",
      "log");
  ASSERT_TRUE(events.ok()) << events.error().message;
  ASSERT_EQ(events->size(), 4U);
  EXPECT_EQ((*events)[0],
            (WireEvent{0, WireDirection::kHostToFirmware, CanFrameRecord{0x111, 2, {1, 0}}}));
  EXPECT_EQ((*events)[1].time_us, 1250U);
  EXPECT_EQ((*events)[1].direction, WireDirection::kFirmwareToHost);
  EXPECT_EQ(std::get<CanFrameRecord>((*events)[1].payload).len, 6U);
  EXPECT_EQ((*events)[2].time_us, 1'500'000U);
  EXPECT_EQ(std::get<CanFrameRecord>((*events)[3].payload).len, 0U)
      << "the reader reads what was on the bus; the protocol's length check is the receiver's";
}

TEST(CandumpWireLog, AMalformedLineIsNamedByFileAndLine) {
  const auto events = parse_candump_wire_log(
      "(0.000000) can0 111#0100\n\n(0.001000) can0 1234#00\n", "wire.candump.log");
  ASSERT_FALSE(events.ok());
  EXPECT_EQ(events.error().code, ErrorCode::kBadFile);
  EXPECT_THAT(events.error().message, HasSubstr("wire.candump.log:3: "));
  EXPECT_THAT(events.error().message, HasSubstr("'1234'"));
  EXPECT_THAT(events.error().message, HasSubstr("expected a candump -L line like"));
}

TEST(CandumpWireLog, AFrameOfAnotherProtocolIsNamedWithItsIdentifier) {
  const auto events =
      parse_candump_wire_log("(0.000000) can0 111#0100\n(0.000100) can0 7F3#00\n", "bus.log");
  ASSERT_FALSE(events.ok());
  EXPECT_THAT(events.error().message, HasSubstr("bus.log:2: CAN id 7F3 carries message id 0x7F"));
  EXPECT_THAT(events.error().message, HasSubstr("direction is unknown"));
}

// The bench's own candump log of an in-process CAN run, through the trace directory: every
// event comes back with the direction the recorder saw it go, at the same microsecond.
TEST(CandumpWireLog, TheBenchsCanTraceReadsBackWithTheRecordedDirections) {
  const std::string scenario_file =
      std::string(HIL_SOURCE_DIR) + "/fixtures/scenarios/link/mecanum_forward_can_frames.yaml";
  const auto run = scenario::run_scenario(
      scenario::load_scenario_file(scenario_file, "link/mecanum_forward_can_frames").scenario);
  ASSERT_TRUE(run.ok()) << run.error().message;
  const Trace& recorded = run.trace();
  ASSERT_EQ(recorded.header.wire_medium, WireMedium::kCan);

  test::TempDir dir("candump-wire-log");
  const auto written = write_trace_directory(dir.path(), recorded, trace::candump_codec());
  ASSERT_TRUE(written.ok()) << written.error().message;
  const auto read = read_trace_directory(dir.path(), trace::candump_codec());
  ASSERT_TRUE(read.ok()) << read.error().message;
  EXPECT_EQ(read->wire_events, recorded.wire_events);
  std::size_t host_frames = 0;
  for (const WireEvent& event : read->wire_events) {
    host_frames += event.direction == WireDirection::kHostToFirmware ? 1U : 0U;
  }
  EXPECT_GT(host_frames, 0U);
  EXPECT_LT(host_frames, read->wire_events.size());
}

// fixtures/candump/hilemu_vcan_hello.candump.log: can-utils' candump -L on vcan0 while a host
// said Hello and sent one PWM command to hilemu (fixtures/candump/record-hilemu-vcan.sh).
TEST(CandumpWireLog, ReadsALogCanUtilsCandumpWrote) {
  const std::string path =
      std::string(HIL_SOURCE_DIR) + "/fixtures/candump/hilemu_vcan_hello.candump.log";
  const auto events = parse_candump_wire_log(slurp(path), path);
  ASSERT_TRUE(events.ok()) << events.error().message;
  ASSERT_GT(events->size(), 20U);
  // candump stamps with the wall clock: microseconds since the epoch, after 2020.
  EXPECT_GT(events->front().time_us, 1'577'836'800'000'000U);

  proto::CanReceiver firmware_side(proto::kDefaultNodeId);
  proto::CanReceiver host_side(proto::kDefaultNodeId);
  bool hello = false;
  bool hello_reply = false;
  bool pwm_seen_in_telemetry = false;
  for (const WireEvent& event : *events) {
    const auto& record = std::get<CanFrameRecord>(event.payload);
    proto::CanFrame frame{record.id, record.len, {}};
    std::copy(record.data.begin(), record.data.end(), frame.data);
    proto::CanRecord decoded;
    auto& receiver =
        event.direction == WireDirection::kHostToFirmware ? firmware_side : host_side;
    ASSERT_EQ(receiver.accept(frame, decoded).status, proto::CanRxStatus::Accepted)
        << "CAN id " << record.id << " at " << event.time_us;
    if (event.direction == WireDirection::kHostToFirmware) {
      hello |= decoded.id == static_cast<std::uint8_t>(proto::MessageId::Hello);
      continue;
    }
    hello_reply |= decoded.id == static_cast<std::uint8_t>(proto::MessageId::HelloReply);
    proto::MotorTelemetry telemetry;
    if (decoded.id == static_cast<std::uint8_t>(proto::MessageId::MotorTelemetry) &&
        proto::decode_payload(decoded.payload, telemetry) == proto::Error::Ok) {
      pwm_seen_in_telemetry |= telemetry.motor == 0 && telemetry.mode == proto::MotorMode::Pwm;
    }
  }
  EXPECT_TRUE(hello) << "the host's Hello is read as host to firmware";
  EXPECT_TRUE(hello_reply) << "hilemu's HelloReply is read as firmware to host";
  EXPECT_TRUE(pwm_seen_in_telemetry);
  EXPECT_EQ(host_side.counters().rejected(), 0U);
}

}  // namespace
}  // namespace hil::bench::trace
