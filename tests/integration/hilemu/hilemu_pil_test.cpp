// The processor-in-the-loop variant end to end: hilemu serves its plant over the plant channel
// to the STM32 image running in qemu-system-arm, and a host talks to the image's USART1 over
// QEMU's pty, as to a board: handshake, telemetry at the protocol's rates in wall-clock time
// (the plant paces the image's simulated time), the link watchdog, and every process gone at
// the end with the firmware's cost reported.
#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <optional>
#include <regex>
#include <string>

#include "hilemu_process.hpp"
#include "link_session.hpp"
#include "pty_client.hpp"

namespace hil::test {
namespace {

// QEMU's pty backend checks for a connected host once a second and drops what passes before,
// so the first Hello may be lost: the handshake is retried for up to three seconds.
constexpr int kHandshakeAttempts = 10;

class HilemuPilTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(std::filesystem::exists(HIL_STM32_PIL_IMAGE))
        << HIL_STM32_PIL_IMAGE << " is missing: build the firmware images first (ci/firmware-images)";
    char pattern[] = "/tmp/hilemu-pil-XXXXXX";
    ASSERT_NE(::mkdtemp(pattern), nullptr);
    directory_ = pattern;
    hilemu_.emplace(std::vector<std::string>{
        "--pil-channel", directory_, "--seed", "7", "--plant",
        std::string(HIL_SOURCE_DIR) + "/fixtures/plants/mecanum.yaml"});
    ASSERT_TRUE(hilemu_->started());
    const auto ready = hilemu_->first_line(milliseconds(5000));
    ASSERT_EQ(ready, directory_) << hilemu_->stderr_text();
    qemu_.emplace("qemu-system-arm",
                  std::vector<std::string>{"-M", "netduinoplus2", "-kernel", HIL_STM32_PIL_IMAGE,
                                           "-nographic", "-monitor", "none", "-serial", "pty",
                                           "-icount", "shift=0,sleep=on", "-semihosting-config",
                                           "enable=on,target=native,arg=" + directory_});
    ASSERT_TRUE(qemu_->started()) << "qemu-system-arm did not start; install qemu-system-arm";
    const auto announced = qemu_->first_line(milliseconds(5000));
    ASSERT_TRUE(announced.has_value()) << qemu_->stderr_text();
    std::smatch device;
    ASSERT_TRUE(std::regex_search(*announced, device, std::regex("/dev/pts/[0-9]+"))) << *announced;
    client_.emplace(device.str());
    ASSERT_TRUE(client_->open()) << device.str();
  }

  void TearDown() override {
    if (hilemu_) {
      const auto status = hilemu_->stop(SIGTERM, milliseconds(3000));
      EXPECT_EQ(status, 0) << hilemu_->stderr_text();
    }
    if (qemu_) {
      EXPECT_EQ(wait_for_qemu(), 0) << qemu_->stderr_text();
    }
    client_.reset();
    std::filesystem::remove_all(directory_);
  }

  // The image ends QEMU itself once the plant channel closes. Until then the host keeps
  // reading: QEMU writes the USART's bytes to the pty with its lock held, so a pty nobody
  // reads would stall it (a bench must do the same; docs/firmware-board.md).
  std::optional<int> wait_for_qemu() {
    for (int turn = 0; turn < 30; ++turn) {
      if (client_) client_->pump(milliseconds(100));
      if (const auto status = qemu_->wait_exit(milliseconds(10))) return status;
    }
    return std::nullopt;
  }

  void handshake() {
    for (int attempt = 0; attempt < kHandshakeAttempts; ++attempt) {
      client_->log.clear();
      client_->send(proto::Hello{proto::kProtocolVersion});
      client_->pump(milliseconds(300));
      if (!client_->log.all<proto::HelloReply>().empty()) {
        return;
      }
    }
    FAIL() << "no HelloReply from the image; hilemu: " << hilemu_->stderr_text();
  }

  std::string directory_;
  std::optional<HilemuProcess> hilemu_;
  std::optional<HilemuProcess> qemu_;
  std::optional<PtyClient> client_;
};

// Rates are counted against the image's own clock (FirmwareStatus uptime: the plant's simulated
// time), so they check the firmware on the chip whatever the machine's load; the wall clock
// checks the pacing: never ahead of real time, and behind it only with hilemu saying so.
TEST_F(HilemuPilTest, TheImageHandshakesAndSendsTelemetryAtTheProtocolRatesPacedToTheWallClock) {
  handshake();
  const auto replies = client_->log.all<proto::HelloReply>();
  ASSERT_EQ(replies.size(), 1U);
  EXPECT_EQ(replies[0].first.protocol_version, proto::kProtocolVersion);
  EXPECT_EQ(replies[0].first.motor_count, 4);
  client_->log.clear();
  const auto start = Clock::now();
  keep_alive(*client_, milliseconds(3000));
  const double wall_s = std::chrono::duration<double>(Clock::now() - start).count();
  const auto statuses = client_->log.all<proto::FirmwareStatus>();
  ASSERT_GE(statuses.size(), 5U) << hilemu_->stderr_text();
  const double simulated_s =
      (statuses.back().first.uptime_ms - statuses.front().first.uptime_ms) / 1000.0;
  std::size_t motor0 = 0;
  std::size_t imu = 0;
  for (const auto& [telemetry, at] : client_->log.all<proto::MotorTelemetry>()) {
    motor0 += telemetry.motor == 0 && at >= statuses.front().second && at <= statuses.back().second;
  }
  for (const auto& [attitude, at] : client_->log.all<proto::ImuAttitude>()) {
    imu += at >= statuses.front().second && at <= statuses.back().second;
  }
  RecordProperty("simulated_per_wall_second", std::to_string(simulated_s / wall_s));
  // Counted between two status records: one record more or less at either end, 2 % at 200 Hz
  // over the window of at least 0.4 s.
  EXPECT_NEAR(static_cast<double>(motor0) / simulated_s, 200.0, 10.0);
  EXPECT_NEAR(static_cast<double>(imu) / simulated_s, 200.0, 10.0);
  EXPECT_NEAR(static_cast<double>(statuses.size() - 1) / simulated_s, 10.0, 0.5);
  // The window between the first and the last status is shorter than the wall-clock window by
  // up to two status periods; it can never be longer unless the plant ran ahead of real time.
  EXPECT_LE(simulated_s, wall_s);
  if (simulated_s < 0.8 * wall_s) {
    EXPECT_NE(hilemu_->stderr_text().find("cannot run the firmware image in real time"),
              std::string::npos)
        << "the image ran at " << simulated_s / wall_s << " of real time and hilemu did not say so";
  }
  EXPECT_EQ(client_->rejected(), 0U);
}

TEST_F(HilemuPilTest, TheWatchdogOnTheChipTripsAfterTheHostGoesSilent) {
  handshake();
  // The watchdog counts the image's simulated time; three wall seconds leave room for a loaded
  // machine, where the image runs slower than real time.
  const WatchdogTrip trip = measure_watchdog_trip(*client_, milliseconds(3000));
  EXPECT_TRUE(trip.drove) << hilemu_->stderr_text();
  EXPECT_TRUE(trip.trip_ms.has_value());
  EXPECT_TRUE(trip.fault_reported);
}

TEST_F(HilemuPilTest, StoppingThePlantEndsQemuAndReportsTheFirmwareCost) {
  handshake();
  client_->pump(milliseconds(500));
  ASSERT_EQ(hilemu_->stop(SIGTERM, milliseconds(3000)), 0);
  const std::string log = hilemu_->stderr_text();
  EXPECT_NE(log.find("firmware cost on the chip"), std::string::npos) << log;
  EXPECT_EQ(wait_for_qemu(), 0) << qemu_->stderr_text();
  hilemu_.reset();
  qemu_.reset();
}

}  // namespace
}  // namespace hil::test
