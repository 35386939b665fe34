// Move-to-position on the real plant through the protocol, as a host sees it: with the BEMF
// offsets set every move ends `done`; without them a wheel turning below the +-25-count dead zone
// reads zero, its position stands still, and the move gives up with Ack{MoveCannotFinish}
// (protocol/SPEC.md, section 4) instead of leaving the host waiting.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "../host_serial.hpp"
#include "sim_time.hpp"
#include "hil/emulator/emulator.hpp"
#include "hil/protocol/codec.hpp"
#include "hil/protocol/serial.hpp"

namespace hil::emulator {
namespace {

namespace proto = hil::protocol;

using test::kMs;

class PlantMove : public ::testing::Test {
 protected:
  void boot(std::uint64_t seed) {
    emulator_.emplace(
        load_plant_config(std::string(HIL_SOURCE_DIR) + "/fixtures/plants/mecanum.yaml"),
        firmware::FirmwareConfig{}, seed);
    send(proto::Hello{proto::kProtocolVersion});
    send(proto::Heartbeat{500});
    run_for(300 * kMs);
  }

  template <class Message>
  void send(const Message& message) {
    std::vector<std::uint8_t> wire;
    framer_.frame(message, wire);
    emulator_->host_write_serial(wire);
  }

  // Advances in 10 ms host ticks with a heartbeat every 100 ms, decoding what the firmware sent.
  void run_for(std::uint64_t duration_us) {
    for (std::uint64_t t = 0; t < duration_us; t += 10 * kMs) {
      if ((emulator_->now_us() / kMs) % 100 < 10) send(proto::Heartbeat{500});
      emulator_->advance_by(10 * kMs);
      std::vector<std::uint8_t> bytes;
      emulator_->host_read_serial(bytes);
      for (const std::uint8_t byte : bytes) {
        if (deframer_.push(byte).status != proto::RxStatus::Frame) continue;
        for (const auto record : deframer_.frame().records) on_record(record.id, record.payload);
      }
    }
  }

  void on_record(std::uint8_t id, std::span<const std::uint8_t> payload) {
    (void)proto::dispatch(id, payload, proto::Direction::FirmwareToHost, [&](const auto& m) {
      using Message = std::decay_t<decltype(m)>;
      if constexpr (std::is_same_v<Message, proto::MotorTelemetry>) {
        telemetry_[m.motor] = m;
        const std::int64_t distance = std::llabs(std::int64_t{goal_} - m.position_ticks);
        if (m.motor == port_ && distance < closest_) {
          closest_ = distance;
          closest_at_us_ = emulator_->now_us();
        }
      } else if constexpr (std::is_same_v<Message, proto::Ack>) {
        if (m.result == proto::Error::MoveCannotFinish) gave_up_at_us_ = emulator_->now_us();
      }
    });
  }

  // The standstill reading of every port as its offset, as a host calibrates before moving.
  void send_offsets() {
    for (std::uint8_t port = 0; port < firmware::kMotorPorts; ++port) {
      const float rest = emulator_->firmware().motors().channel(port).filtered_counts();
      send(proto::BemfOffset{port, static_cast<std::int16_t>(std::lround(rest))});
    }
    run_for(100 * kMs);
  }

  // Moves one port and waits for `done` or the give-up, at most `limit_us`.
  void move(std::uint8_t port, std::int32_t goal, std::uint64_t limit_us) {
    send(proto::PositionReset{static_cast<std::uint8_t>(1U << port)});
    run_for(20 * kMs);
    port_ = port;
    goal_ = goal;
    closest_ = INT64_MAX;
    gave_up_at_us_.reset();
    send(proto::MotorPosition{port, goal, 0});
    const std::uint64_t start_us = emulator_->now_us();
    run_for(20 * kMs);
    while (emulator_->now_us() - start_us < limit_us && !telemetry_[port].done && !gave_up_at_us_) {
      run_for(10 * kMs);
    }
  }

  std::optional<Emulator> emulator_;
  test::SerialFramer framer_;
  proto::Deframer deframer_;
  proto::MotorTelemetry telemetry_[firmware::kMotorPorts] = {};
  std::uint8_t port_ = 0;
  std::int32_t goal_ = 0;
  std::int64_t closest_ = INT64_MAX;
  std::uint64_t closest_at_us_ = 0;
  std::optional<std::uint64_t> gave_up_at_us_;
};

TEST_F(PlantMove, WithTheOffsetsSetEveryMoveEndsDone) {
  // The slowest of these needed 12 s (250 ticks at the curve's low speeds through the dead
  // zone); 20 s leaves room without letting a hanging move pass.
  boot(2);
  send_offsets();
  for (const std::int32_t goal : {100, -250}) {
    for (std::uint8_t port = 0; port < firmware::kMotorPorts; ++port) {
      move(port, goal, 20000 * kMs);
      EXPECT_TRUE(telemetry_[port].done) << "port " << int(port) << " goal " << goal;
      EXPECT_FALSE(gave_up_at_us_) << "port " << int(port) << " goal " << goal;
    }
  }
}

TEST_F(PlantMove, WithoutTheOffsetAMoveStuckInTheDeadZoneGivesUpWithinOneSecond) {
  // Seed 2 draws a standstill offset of 21 counts for port 0, inside the dead zone, so the
  // motor reads 0 at rest; going backwards at the curve's last 30 counts it reads about
  // 30 - 21 = 9, inside the dead zone too: the wheel turns, its position stands still.
  boot(2);
  move(0, -100, 30000 * kMs);
  ASSERT_TRUE(gave_up_at_us_) << "neither done nor MoveCannotFinish within 30 s";
  EXPECT_FALSE(telemetry_[0].done);
  EXPECT_EQ(telemetry_[0].mode, proto::MotorMode::Brake);
  EXPECT_GT(closest_, firmware::kMtpDoneToleranceTicks);
  // The bound: the firmware's 1 s after the last position change toward the goal, plus this
  // host's 10 ms polling and one 5 ms telemetry period for that change to be seen.
  EXPECT_LE(*gave_up_at_us_ - closest_at_us_, firmware::kMtpNoProgressUs + 15 * kMs);
  EXPECT_GE(*gave_up_at_us_ - closest_at_us_, firmware::kMtpNoProgressUs - 15 * kMs);
}

}  // namespace
}  // namespace hil::emulator
