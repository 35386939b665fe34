// The emulator's firmware fault hooks, as the bench's fault engine uses them: an MCU held in
// reset is silent, lets the motors coast and boots fresh when released; a forced link-watchdog
// trip coasts the motors and raises the flag at once, keeps the host silent while it lasts and
// ends with the next heartbeat after it.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "../host_serial.hpp"
#include "sim_time.hpp"
#include "hil/emulator/emulator.hpp"
#include "hil/protocol/serial.hpp"

namespace hil::emulator {
namespace {

namespace proto = hil::protocol;
using firmware::MotorMode;

using test::kMs;

class DrivenEmulator : public ::testing::Test {
 protected:
  DrivenEmulator()
      : emulator_(load_plant_config(std::string(HIL_SOURCE_DIR) + "/fixtures/plants/mecanum.yaml"),
                  firmware::FirmwareConfig{}, 1) {}

  template <class Message>
  void send(const Message& message) {
    std::vector<std::uint8_t> wire;
    framer_.frame(message, wire);
    emulator_.host_write_serial(wire);
  }

  // Handshake, then every motor in closed-loop velocity for 1 s (heartbeats every 100 ms).
  void drive() {
    send(proto::Hello{proto::kProtocolVersion});
    emulator_.advance_by(5 * kMs);
    for (std::uint8_t port = 0; port < firmware::kMotorPorts; ++port) {
      send(proto::MotorVelocity{port, 600});
    }
    heartbeats_for(1000 * kMs);
  }

  void heartbeats_for(std::uint64_t duration_us) {
    for (std::uint64_t t = 0; t < duration_us; t += 100 * kMs) {
      send(proto::Heartbeat{250});
      emulator_.advance_by(100 * kMs);
    }
  }

  std::vector<std::uint8_t> take_sent() {
    std::vector<std::uint8_t> out;
    emulator_.host_read_serial(out);
    return out;
  }

  double slowest_wheel_rad_s() const {
    const GroundTruth truth = emulator_.plant().ground_truth();
    double slowest = INFINITY;
    for (std::size_t i = 0; i < truth.wheel_count; ++i) {
      slowest = std::min(slowest, std::abs(truth.wheels[i].angular_speed_rad_s));
    }
    return slowest;
  }

  double fastest_wheel_rad_s() const {
    const GroundTruth truth = emulator_.plant().ground_truth();
    double fastest = 0.0;
    for (std::size_t i = 0; i < truth.wheel_count; ++i) {
      fastest = std::max(fastest, std::abs(truth.wheels[i].angular_speed_rad_s));
    }
    return fastest;
  }

  Emulator emulator_;
  test::SerialFramer framer_;
};

TEST_F(DrivenEmulator, HeldInResetIsSilentLetsTheMotorsCoastAndBootsFreshWhenReleased) {
  drive();
  // 600 counts/s is about 1.9 rad/s at the wheel (0.0031 rad/s per count,
  // docs/firmware-reference.md).
  ASSERT_GT(slowest_wheel_rad_s(), 1.0);
  (void)take_sent();

  emulator_.set_held_in_reset(true);
  EXPECT_TRUE(emulator_.held_in_reset());
  // Commands sent to a held MCU are lost, not queued for after the boot.
  heartbeats_for(300 * kMs);
  EXPECT_TRUE(take_sent().empty());
  // Unpowered, the wheels run down (measured: from 1.8 rad/s they stand still after 110 ms);
  // 0.05 rad/s is 3 % of the driven speed, while a motor still driven would keep its 1.8.
  EXPECT_LT(fastest_wheel_rad_s(), 0.05);

  emulator_.set_held_in_reset(false);
  emulator_.advance_by(10 * kMs);
  // Booted: talking again, uptime restarted, versions not agreed, every motor off although
  // velocity commands were sent during the hold.
  EXPECT_FALSE(take_sent().empty());
  EXPECT_LE(emulator_.firmware().uptime_us(), 10 * kMs);
  EXPECT_NE(emulator_.firmware().status_flags() & proto::status_flag::kVersionNotAgreed, 0);
  for (std::uint8_t port = 0; port < firmware::kMotorPorts; ++port) {
    EXPECT_EQ(emulator_.firmware().motors().channel(port).mode(), MotorMode::kOff) << int(port);
  }
}

TEST_F(DrivenEmulator, ForcedWatchdogTripCoastsAtOnceAndEndsWithTheNextHeartbeatAfterIt) {
  drive();
  ASSERT_FALSE(emulator_.firmware().watchdog().tripped());

  emulator_.set_link_watchdog_tripped(true);
  // At once, not after the 250 ms timeout.
  EXPECT_TRUE(emulator_.firmware().watchdog().tripped());
  EXPECT_NE(emulator_.firmware().status_flags() & proto::status_flag::kLinkWatchdogTripped, 0);
  for (std::uint8_t port = 0; port < firmware::kMotorPorts; ++port) {
    EXPECT_EQ(emulator_.firmware().motors().channel(port).mode(), MotorMode::kOff) << int(port);
  }
  (void)take_sent();
  // The host is silent while it lasts: heartbeats do not end the trip. Telemetry goes on.
  heartbeats_for(300 * kMs);
  EXPECT_TRUE(emulator_.firmware().watchdog().tripped());
  EXPECT_FALSE(take_sent().empty());

  emulator_.set_link_watchdog_tripped(false);
  send(proto::Heartbeat{250});
  send(proto::MotorVelocity{0, 600});
  // The firmware reads its link at every event, at most one BEMF slot (1.25 ms) apart.
  emulator_.advance_by(2 * kMs);
  EXPECT_FALSE(emulator_.firmware().watchdog().tripped());
  EXPECT_EQ(emulator_.firmware().motors().channel(0).mode(), MotorMode::kVelocity);
}

}  // namespace
}  // namespace hil::emulator
