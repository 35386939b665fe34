// hilemu as a separate real-time process, talked to over a pty (and over a pty standing in for
// a serial device) with the protocol codec: handshake, telemetry rates, watchdog trip after the
// client goes silent, clean shutdown, device errors.
#include <gtest/gtest.h>
#include <termios.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <sstream>
#include <thread>
#include <vector>

#include "hil/protocol/serial.hpp"
#include "hilemu_process.hpp"
#include "link_session.hpp"
#include "pty_client.hpp"
#include "tshark.hpp"

namespace hil::test {
namespace {

namespace proto = hil::protocol;
using std::chrono::milliseconds;

class HilemuPtyTest : public ::testing::Test {
 protected:
  void SetUp() override {
    symlink_ = std::filesystem::path(HIL_BINARY_DIR) /
               ("hilemu-test-" + std::to_string(::getpid()) + ".pty");
    process_.emplace(std::vector<std::string>{
        "--link", "pty", "--pty-link", symlink_.string(), "--seed", "7", "--plant",
        std::string(HIL_SOURCE_DIR) + "/fixtures/plants/mecanum.yaml"});
    ASSERT_TRUE(process_->started());
    // Start-up loads the plant file and builds the Box2D world: well under a second.
    const auto device = process_->first_line(milliseconds(5000));
    ASSERT_TRUE(device.has_value()) << process_->stderr_text();
    device_ = *device;
    client_.emplace(device_);
    ASSERT_TRUE(client_->open()) << device_;
  }

  void TearDown() override {
    if (!process_) {
      return;
    }
    client_.reset();
    const auto status = process_->stop(SIGTERM, milliseconds(3000));
    ASSERT_TRUE(status.has_value()) << "hilemu did not stop on SIGTERM";
    EXPECT_EQ(*status, 0) << process_->stderr_text();
    EXPECT_FALSE(std::filesystem::exists(std::filesystem::symlink_status(symlink_)))
        << "the --pty-link symlink must go with the process";
  }

  std::filesystem::path symlink_;
  std::optional<HilemuProcess> process_;
  std::string device_;
  std::optional<PtyClient> client_;
};

TEST_F(HilemuPtyTest, PrintsTheSlaveAndLinksItThenHandshakes) {
  EXPECT_EQ(device_.rfind("/dev/pts/", 0), 0U) << device_;
  EXPECT_EQ(std::filesystem::read_symlink(symlink_).string(), device_);
  expect_handshake(*client_, 4);
}

TEST_F(HilemuPtyTest, TelemetryArrivesAtTheSpecifiedRates) {
  expect_handshake(*client_, 4);
  expect_specified_rates(measure_telemetry_rates(*client_, milliseconds(2000)));
  EXPECT_EQ(client_->rejected(), 0U);
}

// A host that stops reading (held off the CPU, a debugger) fills the pty, and hilemu must drop
// output: in whole frames, which the host counts as lost by their sequence numbers, never as a
// cut frame the host would count as a CRC error the link does not have.
TEST_F(HilemuPtyTest, AHostThatStopsReadingLosesWholeFramesNeverCutOnes) {
  expect_handshake(*client_, 4);
  // About 13 kB/s of telemetry; Linux buffers up to 64 kB in a pty: 8 s overfill it.
  std::this_thread::sleep_for(milliseconds(8000));
  client_->pump(milliseconds(500));
  EXPECT_GT(client_->frames_lost(), 0U) << "the pty never filled, so nothing was dropped";
  EXPECT_EQ(client_->rejected(), 0U) << "a frame reached the host cut short";
}

TEST_F(HilemuPtyTest, WatchdogTripsAfterTheClientGoesSilent) {
  expect_handshake(*client_, 4);
  const WatchdogTrip trip = measure_watchdog_trip(*client_, milliseconds(600));
  ASSERT_TRUE(trip.drove) << "the PWM command never took effect";
  ASSERT_TRUE(trip.trip_ms.has_value()) << "the watchdog did not trip within 600 ms";
  // The firmware trips 250 ms after the last frame it received, to the control period; what
  // the client sees adds the 5 ms telemetry period, hilemu's output batching of up to 2 ms
  // and pty plus scheduling latency on a shared CI machine, hence 80 ms above. It can never
  // come before the timeout (less the few ms the frame took to arrive).
  RecordProperty("watchdog_trip_seen_after_ms", std::to_string(*trip.trip_ms));
  EXPECT_GE(*trip.trip_ms, 245.0);
  EXPECT_LE(*trip.trip_ms, 330.0);
  EXPECT_TRUE(trip.fault_reported);
}

TEST(HilemuSerial, ServesASerialDeviceGivenAsDeviceAtBaud) {
  // A pty pair stands in for a USB serial adapter: hilemu opens the slave as --link serial,
  // the test is the host on the master side.
  const int master = ::posix_openpt(O_RDWR | O_NOCTTY | O_NONBLOCK);
  ASSERT_GE(master, 0);
  ASSERT_EQ(::grantpt(master), 0);
  ASSERT_EQ(::unlockpt(master), 0);
  const std::string slave = ::ptsname(master);
  PtyClient host(master);
  // Keep the slave open here too, so the master does not see a hang-up while hilemu starts.
  const int slave_keep = ::open(slave.c_str(), O_RDWR | O_NOCTTY);
  ASSERT_GE(slave_keep, 0);
  HilemuProcess process({"--link", "serial:" + slave + "@115200", "--plant",
                         std::string(HIL_SOURCE_DIR) + "/fixtures/plants/differential.yaml"});
  ASSERT_TRUE(process.started());
  const auto device = process.first_line(milliseconds(5000));
  ASSERT_TRUE(device.has_value()) << process.stderr_text();
  EXPECT_EQ(*device, slave);
  host.send(proto::Hello{proto::kProtocolVersion});
  host.pump(milliseconds(300));
  EXPECT_EQ(host.log.all<proto::HelloReply>().size(), 1U);
  EXPECT_FALSE(host.log.all<proto::MotorTelemetry>().empty());
  const auto status = process.stop(SIGINT, milliseconds(3000));
  ASSERT_TRUE(status.has_value()) << "hilemu did not stop on SIGINT";
  EXPECT_EQ(*status, 0) << process.stderr_text();
  ::close(slave_keep);
}

TEST(HilemuErrors, UnopenableDeviceIsAClearErrorWithExitCode2) {
  HilemuProcess process({"--link", "serial:/dev/hil-no-such-device@115200", "--plant",
                         std::string(HIL_SOURCE_DIR) + "/fixtures/plants/mecanum.yaml"});
  ASSERT_TRUE(process.started());
  const auto status = process.wait_exit(milliseconds(5000));
  ASSERT_TRUE(status.has_value());
  EXPECT_EQ(*status, 2);
  const std::string message = process.stderr_text();
  EXPECT_NE(message.find("no device at /dev/hil-no-such-device"), std::string::npos) << message;
  EXPECT_NE(message.find("plugged in"), std::string::npos) << message;
}

TEST(HilemuErrors, UnopenableCanInterfaceIsAClearErrorWithExitCode2) {
  HilemuProcess process({"--link", "can:hilnosuch0", "--plant",
                         std::string(HIL_SOURCE_DIR) + "/fixtures/plants/mecanum.yaml"});
  ASSERT_TRUE(process.started());
  const auto status = process.wait_exit(milliseconds(5000));
  ASSERT_TRUE(status.has_value());
  EXPECT_EQ(*status, 2);
  // Without SocketCAN in the kernel the transport says so and names ci/vcan-uml; with it, the
  // interface is missing. Either way the message names the link and says what to do.
  const std::string message = process.stderr_text();
  EXPECT_NE(message.find("can:hilnosuch0"), std::string::npos) << message;
  EXPECT_TRUE(message.find("ci/vcan-uml") != std::string::npos ||
              message.find("ip link add dev hilnosuch0 type vcan") != std::string::npos)
      << message;
}

TEST(HilemuErrors, ClientSideLinksAreRefusedNamingTheServedOnes) {
  for (const char* link : {"inproc", "pty:/dev/pts/0"}) {
    HilemuProcess process({"--link", link, "--plant",
                           std::string(HIL_SOURCE_DIR) + "/fixtures/plants/mecanum.yaml"});
    ASSERT_TRUE(process.started());
    const auto status = process.wait_exit(milliseconds(5000));
    ASSERT_TRUE(status.has_value()) << link;
    EXPECT_EQ(*status, 2) << link;
    const std::string message = process.stderr_text();
    EXPECT_NE(message.find("hilemu serves one of: --link pty"), std::string::npos) << message;
  }
}

// One packet of a capture as tshark reads it: its time, its pcapng direction flag and the
// hilbench message ids it holds.
struct CapturedPacket {
  double time_s = 0.0;
  bool inbound = false;
  std::vector<unsigned> message_ids;
};

std::vector<CapturedPacket> captured_packets(const std::string& capture) {
  const TsharkRows rows =
      tshark_fields(capture, {"frame.time_epoch", "frame.packet_flags_direction", "hilbench.message_id"});
  EXPECT_EQ(rows.problem, "");
  std::vector<CapturedPacket> packets;
  for (const std::vector<std::string>& row : rows.rows) {
    CapturedPacket packet;
    packet.time_s = std::stod(row[0]);
    // epb_flags bits 0-1: 1 inbound, 2 outbound.
    packet.inbound = (std::stoul(row[1], nullptr, 16) & 3U) == 1U;
    std::istringstream ids(row[2]);
    for (std::string id; std::getline(ids, id, ',');) {
      packet.message_ids.push_back(static_cast<unsigned>(std::stoul(id, nullptr, 0)));
    }
    packets.push_back(std::move(packet));
  }
  return packets;
}

template <class Message>
constexpr unsigned id_of() {
  return static_cast<unsigned>(Message::kId);
}

// hilemu --pcap: the session's traffic, both directions, as a capture tshark decodes with the
// generated dissector exactly as the bench's decoder decodes the same packets, stamped with the
// real time since hilemu began serving and flagged inbound (host to firmware) or outbound.
TEST(HilemuPcap, CapturesBothDirectionsForTsharkAsTheBenchDecodesThem) {
  ASSERT_EQ(tshark_problem(), "");
  const std::filesystem::path capture =
      std::filesystem::path(HIL_BINARY_DIR) / ("hilemu-test-" + std::to_string(::getpid()) + ".pcapng");
  using Clock = std::chrono::steady_clock;
  const Clock::time_point launched = Clock::now();
  double hello_to_velocity_s = 0.0;
  double session_s = 0.0;
  {
    HilemuProcess process({"--link", "pty", "--seed", "7", "--plant",
                           std::string(HIL_SOURCE_DIR) + "/fixtures/plants/mecanum.yaml", "--pcap",
                           capture.string()});
    ASSERT_TRUE(process.started());
    const auto device = process.first_line(milliseconds(5000));
    ASSERT_TRUE(device.has_value()) << process.stderr_text();
    {
      PtyClient client(*device);
      ASSERT_TRUE(client.open()) << *device;
      const Clock::time_point hello_sent = Clock::now();
      expect_handshake(client, 4);
      hello_to_velocity_s = std::chrono::duration<double>(Clock::now() - hello_sent).count();
      client.send(proto::MotorVelocity{1, 300});
      keep_alive(client, milliseconds(300));
    }
    const auto status = process.stop(SIGTERM, milliseconds(3000));
    session_s = std::chrono::duration<double>(Clock::now() - launched).count();
    ASSERT_TRUE(status.has_value() && *status == 0) << process.stderr_text();
  }
  const BenchCapture bench = bench_decode(capture.string());
  ASSERT_EQ(bench.problem, "");
  const TsharkRows decoded = tshark_fields(capture.string(), comparison_fields());
  ASSERT_EQ(decoded.problem, "");
  const FieldComparison comparison = compare_capture(decoded.rows, bench.packets);
  std::printf("hilemu --pcap: %zu packets (%zu host to firmware, %zu firmware to host); %s\n", bench.packets.size(),
              bench.host_to_firmware, bench.firmware_to_host, comparison.summary().c_str());
  EXPECT_TRUE(comparison.differences.empty()) << comparison.details();
  EXPECT_EQ(comparison.equal, comparison.compared);
  // Hello, the Heartbeats and the velocity command; telemetry at 200 Hz for some 0.6 s.
  EXPECT_GE(bench.host_to_firmware, 5U);
  EXPECT_GE(bench.firmware_to_host, 50U);

  const std::vector<CapturedPacket> packets = captured_packets(capture.string());
  ASSERT_EQ(packets.size(), bench.packets.size());
  std::optional<double> hello_at;
  std::optional<double> velocity_at;
  std::optional<double> first_telemetry_at;
  double last_telemetry_at = 0.0;
  std::size_t motor_telemetry = 0;
  for (std::size_t i = 0; i < packets.size(); ++i) {
    const CapturedPacket& packet = packets[i];
    ASSERT_FALSE(packet.message_ids.empty()) << "packet " << i + 1 << " holds no message";
    const bool to_firmware =
        bench.packets[i].messages.front().message->direction == proto::Direction::HostToFirmware;
    EXPECT_EQ(packet.inbound, to_firmware) << "packet " << i + 1 << ": at the firmware, host to firmware is inbound";
    if (i > 0) {
      EXPECT_GE(packet.time_s, packets[i - 1].time_s) << "packet " << i + 1 << " is older than the one before";
    }
    for (const unsigned id : packet.message_ids) {
      if (id == id_of<proto::Hello>() && !hello_at) hello_at = packet.time_s;
      if (id == id_of<proto::MotorVelocity>() && !velocity_at) velocity_at = packet.time_s;
      if (id == id_of<proto::MotorTelemetry>()) {
        ++motor_telemetry;
        if (!first_telemetry_at) first_telemetry_at = packet.time_s;
        last_telemetry_at = packet.time_s;
      }
    }
  }
  ASSERT_TRUE(hello_at && velocity_at && first_telemetry_at);
  // Real time: the stamps count wall-clock seconds since hilemu began serving, so none is later
  // than the session lasted, and the gap between the Hello and the velocity command is the one
  // the host measured. 30 ms covers the pty's delivery and hilemu's read loop waking on a loaded
  // 2-core machine; a simulated or mis-scaled clock is off by far more.
  EXPECT_LE(packets.back().time_s, session_s);
  EXPECT_NEAR(*velocity_at - *hello_at, hello_to_velocity_s, 0.030);
  // Four motors' telemetry at the protocol's 200 Hz each, counted over the capture's own stamps:
  // 10 %, as for the rates the host measures (link_session.hpp).
  const double telemetry_span_s = last_telemetry_at - *first_telemetry_at;
  ASSERT_GT(telemetry_span_s, 0.3);
  const double motor_rate_hz = static_cast<double>(motor_telemetry) / 4.0 / telemetry_span_s;
  std::printf("hilemu --pcap: Hello to MotorVelocity %.3f s in the capture, %.3f s at the host; motor telemetry "
              "%.1f Hz per motor over %.3f s of capture time\n",
              *velocity_at - *hello_at, hello_to_velocity_s, motor_rate_hz, telemetry_span_s);
  EXPECT_NEAR(motor_rate_hz, 200.0, 20.0);
  std::filesystem::remove(capture);
}

TEST(HilemuErrors, AnUnwritablePcapFileIsAClearErrorWithExitCode2) {
  HilemuProcess process({"--link", "pty", "--plant", std::string(HIL_SOURCE_DIR) + "/fixtures/plants/mecanum.yaml",
                         "--pcap", "/nonexistent-dir/wire.pcapng"});
  ASSERT_TRUE(process.started());
  const auto status = process.wait_exit(milliseconds(5000));
  ASSERT_TRUE(status.has_value());
  EXPECT_EQ(*status, 2);
  const std::string message = process.stderr_text();
  EXPECT_NE(message.find("--pcap /nonexistent-dir/wire.pcapng: cannot write the capture file"), std::string::npos)
      << message;
}

}  // namespace
}  // namespace hil::test
