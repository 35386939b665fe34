// Every golden vector, written to a pcapng by the transport's writer (serial frame and CAN frame),
// decoded by Debian's tshark with the generated dissector, must give the same fields and values
// as the bench's own decoder (`hilbench frame decode`); a frame with a flipped bit must show its
// CRC error. Without tshark these tests fail, saying how to install it: they never skip.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "hil/protocol/candump.hpp"
#include "hil/protocol/cobs.hpp"
#include "hil/protocol/golden.hpp"
#include "hil/protocol/serial.hpp"
#include "hil/transport/pcapng_writer.hpp"
#include "tshark.hpp"

namespace hil::test {
namespace {

namespace fs = std::filesystem;
namespace text = protocol::text;
using std::chrono::microseconds;

struct Capture {
  std::string path;
  std::vector<BenchPacket> packets;  // in capture order
};

std::vector<text::GoldenVector> golden_vectors() {
  const auto vectors = text::load_vector_dir(std::string(HIL_SOURCE_DIR) + "/" + std::string(text::kVectorDir));
  EXPECT_TRUE(vectors.ok()) << vectors.error();
  return vectors.ok() ? vectors.value() : std::vector<text::GoldenVector>{};
}

// The first vector of a message going that way.
text::GoldenVector first_vector(protocol::Direction direction) {
  for (const text::GoldenVector& vector : golden_vectors()) {
    const auto logical = text::parse_logical(vector.logical);
    if (logical.ok() && logical.value().message->direction == direction) {
      return vector;
    }
  }
  ADD_FAILURE() << "no golden vector goes " << (direction == protocol::Direction::HostToFirmware ? "H>F" : "F>H");
  return {};
}

std::string capture_path(const std::string& name) {
  return (fs::path(::testing::TempDir()) / ("hil_wireshark_" + name + ".pcapng")).string();
}

// Each vector as a serial packet, then as a CAN packet, 1 ms apart, with what the bench's decoder
// makes of each.
Capture write_vector_capture() {
  Capture capture{capture_path("vectors"), {}};
  std::ofstream out(capture.path, std::ios::binary);
  transport::PcapngWriter writer(out, transport::CaptureSide::kHost);
  microseconds time{1};
  for (const text::GoldenVector& vector : golden_vectors()) {
    const auto bytes = text::parse_hex(vector.serial_hex);
    const auto frame = text::parse_candump_line(vector.candump);
    EXPECT_TRUE(bytes.ok() && frame.ok()) << vector.origin;
    if (!bytes.ok() || !frame.ok()) {
      continue;
    }
    const auto serial = text::decode_serial(bytes.value());
    const auto can = text::decode_can_frame(frame.value().frame);
    EXPECT_TRUE(serial.ok() && can.ok()) << vector.origin << ": the bench cannot decode its own vector";
    if (!serial.ok() || !can.ok()) {
      continue;
    }
    const protocol::Direction direction = serial.value().messages.front().message->direction;
    writer.write_serial(time, direction, bytes.value());
    capture.packets.push_back({vector.origin + " serial", serial.value().sequence, {}, {}, serial.value().messages});
    time += microseconds{1000};
    writer.write_can(time, direction, frame.value().frame);
    capture.packets.push_back({vector.origin + " CAN", {}, can.value().node, can.value().counter, {can.value().message}});
    time += microseconds{1000};
  }
  return capture;
}

// What compare_packet compares: per packet the record count, direction, sequence, node, counter
// and expert info; per message its id, every field and the Info column.
int comparisons_of(const std::vector<BenchPacket>& packets) {
  std::size_t count = 0;
  for (const BenchPacket& packet : packets) {
    count += 6 + 2 * packet.messages.size();
    for (const text::LogicalMessage& message : packet.messages) {
      count += message.message->fields.size();
    }
  }
  return static_cast<int>(count);
}

TEST(Wireshark, TsharkLoadsTheGeneratedDissector) { EXPECT_EQ(tshark_problem(), ""); }

TEST(Wireshark, EveryGoldenVectorDecodesAsTheBenchDecodesIt) {
  ASSERT_EQ(tshark_problem(), "");
  const Capture capture = write_vector_capture();
  ASSERT_FALSE(capture.packets.empty());
  const TsharkRows decoded = tshark_fields(capture.path, comparison_fields());
  ASSERT_EQ(decoded.problem, "");
  const FieldComparison comparison = compare_capture(decoded.rows, capture.packets);
  std::printf("%zu packets (every golden vector as a serial and a CAN frame); %s\n", capture.packets.size(),
              comparison.summary().c_str());
  EXPECT_TRUE(comparison.differences.empty()) << comparison.details();
  EXPECT_EQ(comparison.equal, comparison.compared);
  EXPECT_EQ(comparison.compared, comparisons_of(capture.packets));
}

// One frame per 5 ms tick with several records is how the firmware talks (protocol/SPEC.md
// section 7); two such frames arriving in one chunk become two packets.
TEST(Wireshark, FramesOfSeveralRecordsDecodeRecordByRecord) {
  ASSERT_EQ(tshark_problem(), "");
  protocol::FrameEncoder encoder(254);
  std::vector<std::vector<std::uint8_t>> frames;
  const auto finish = [&] {
    std::vector<std::uint8_t> frame(protocol::kMaxWireFrameBytes);
    const auto size = encoder.finish(frame);
    EXPECT_EQ(size.error, protocol::Error::Ok);
    frame.resize(size.size);
    frames.push_back(frame);
  };
  for (std::uint8_t motor = 0; motor < 4; ++motor) {
    const protocol::MotorTelemetry telemetry{motor, protocol::MotorMode::Velocity, motor == 2, 0,
                                             static_cast<std::int16_t>(400 * motor - 1700),
                                             -1'000'000 * motor + 17};
    ASSERT_EQ(encoder.add(telemetry), protocol::Error::Ok);
  }
  ASSERT_EQ(encoder.add(protocol::ImuAttitude{-12.5F, 359.99F}), protocol::Error::Ok);
  ASSERT_EQ(encoder.add(protocol::Battery{7.25F}), protocol::Error::Ok);
  finish();
  ASSERT_EQ(encoder.add(protocol::FirmwareStatus{36, 4'000'000'000U}), protocol::Error::Ok);
  ASSERT_EQ(encoder.add(protocol::Ack{0x14, 7, protocol::Error::OutOfRange}), protocol::Error::Ok);
  finish();

  const std::string path = capture_path("records");
  std::vector<std::uint8_t> chunk;
  std::vector<BenchPacket> packets;
  for (const std::vector<std::uint8_t>& frame : frames) {
    chunk.insert(chunk.end(), frame.begin(), frame.end());
    const auto decoded = text::decode_serial(frame);
    ASSERT_TRUE(decoded.ok()) << decoded.error();
    packets.push_back({"frame " + std::to_string(packets.size()), decoded.value().sequence, {}, {},
                       decoded.value().messages});
  }
  {
    std::ofstream out(path, std::ios::binary);
    transport::PcapngWriter writer(out, transport::CaptureSide::kHost);
    writer.write_serial(microseconds{5000}, protocol::Direction::FirmwareToHost, chunk);
  }
  const TsharkRows decoded = tshark_fields(path, comparison_fields());
  ASSERT_EQ(decoded.problem, "");
  const FieldComparison comparison = compare_capture(decoded.rows, packets);
  std::printf("2 frames, 8 records; %s\n", comparison.summary().c_str());
  EXPECT_TRUE(comparison.differences.empty()) << comparison.details();
  EXPECT_EQ(comparison.equal, comparison.compared);
  EXPECT_EQ(comparison.compared, comparisons_of(packets));
}

TEST(Wireshark, AFlippedBitShowsItsCrcErrorInTheExpertInfo) {
  ASSERT_EQ(tshark_problem(), "");
  const text::GoldenVector vector = first_vector(protocol::Direction::HostToFirmware);
  const auto wire = text::parse_hex(vector.serial_hex);
  ASSERT_TRUE(wire.ok()) << vector.origin;
  // Flip one payload bit of the raw frame and COBS-encode it again, so the frame stays well formed
  // and only its CRC disagrees.
  std::vector<std::uint8_t> raw(protocol::kMaxFrameBytes);
  const auto decoded = protocol::cobs_decode(std::span(wire.value()).first(wire.value().size() - 1), raw);
  ASSERT_EQ(decoded.error, protocol::Error::Ok);
  raw.resize(decoded.size);
  raw[protocol::kFrameHeaderBytes + protocol::kRecordHeaderBytes] ^= 0x01U;  // motor 0 -> 1, in range
  std::vector<std::uint8_t> flipped(protocol::kMaxWireFrameBytes);
  const auto encoded = protocol::cobs_encode(raw, flipped);
  ASSERT_EQ(encoded.error, protocol::Error::Ok);
  flipped.resize(encoded.size);
  flipped.push_back(protocol::kFrameDelimiter);

  const std::string path = capture_path("flipped");
  {
    std::ofstream out(path, std::ios::binary);
    transport::PcapngWriter writer(out, transport::CaptureSide::kHost);
    writer.write_serial(microseconds{0}, protocol::Direction::HostToFirmware, wire.value());
    writer.write_serial(microseconds{1000}, protocol::Direction::HostToFirmware, flipped);
  }
  const TsharkRows rows = tshark_fields(path, {"hilbench.crc", "_ws.expert.severity", "_ws.expert.group",
                                               "_ws.expert.message", "hilbench.error.bad_crc", "_ws.col.Info"});
  ASSERT_EQ(rows.problem, "");
  ASSERT_EQ(rows.rows.size(), 2U);
  EXPECT_EQ(rows.rows[0][3], "") << "the intact frame has no expert info";
  EXPECT_EQ(rows.rows[1][1], "8388608") << "severity PI_ERROR";
  EXPECT_EQ(rows.rows[1][2], "16777216") << "group PI_CHECKSUM";
  EXPECT_NE(rows.rows[1][3].find("on the wire"), std::string::npos) << rows.rows[1][3];
  EXPECT_NE(rows.rows[1][4], "") << "the filter hilbench.error.bad_crc selects the frame";
  EXPECT_NE(rows.rows[1][5].find("[BadCrc]"), std::string::npos) << rows.rows[1][5];
  std::printf("flipped bit: Info \"%s\", expert info \"%s\"\n", rows.rows[1][5].c_str(), rows.rows[1][3].c_str());
  // The bench's decoder rejects the same frame for the same reason.
  const auto bench = text::decode_serial(flipped);
  ASSERT_FALSE(bench.ok());
  EXPECT_NE(bench.error().find("BadCrc"), std::string::npos) << bench.error();
}

TEST(Wireshark, CaptureTimestampsDirectionsAndLinkTypesReadBack) {
  ASSERT_EQ(tshark_problem(), "");
  const std::string path = capture_path("facts");
  const auto serial = text::parse_hex(first_vector(protocol::Direction::FirmwareToHost).serial_hex);
  const auto can = text::parse_candump_line(first_vector(protocol::Direction::HostToFirmware).candump);
  ASSERT_TRUE(serial.ok() && can.ok());
  {
    std::ofstream out(path, std::ios::binary);
    transport::PcapngWriter writer(out, transport::CaptureSide::kFirmware);
    // A frame split over two chunks becomes one packet at the time of the chunk that ends it.
    const std::span<const std::uint8_t> bytes(serial.value());
    writer.write_serial(microseconds{1'500'000}, protocol::Direction::FirmwareToHost, bytes.first(3));
    writer.write_serial(microseconds{1'500'125}, protocol::Direction::FirmwareToHost, bytes.subspan(3));
    writer.write_can(microseconds{4'294'967'296'123}, protocol::Direction::HostToFirmware, can.value().frame);
  }
  const TsharkRows rows = tshark_fields(path, {"frame.time_epoch", "frame.packet_flags_direction",
                                               "frame.interface_name", "frame.protocols", "hilbench.direction"});
  ASSERT_EQ(rows.problem, "");
  ASSERT_EQ(rows.rows.size(), 2U);
  EXPECT_EQ(rows.rows[0][0], "1.500125000");
  EXPECT_EQ(rows.rows[0][1], "0x00000002") << "firmware to host is outbound at the firmware";
  EXPECT_EQ(rows.rows[0][2], "serial");
  EXPECT_EQ(rows.rows[0][3], "hilbench") << "link type 147 goes to the dissector";
  EXPECT_EQ(rows.rows[0][4], "1");
  // 2^32 us + 123 us: the timestamp's high word is used and the resolution is 1 us.
  EXPECT_EQ(rows.rows[1][0], "4294967.296123000");
  EXPECT_EQ(rows.rows[1][1], "0x00000001") << "host to firmware is inbound at the firmware";
  EXPECT_EQ(rows.rows[1][2], "can");
  EXPECT_EQ(rows.rows[1][3], "can:hilbench") << "link type 227 is SocketCAN, its id one of ours";
  EXPECT_EQ(rows.rows[1][4], "0");
}

}  // namespace
}  // namespace hil::test
