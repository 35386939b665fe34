// The plant under the real firmware core (through the emulator assembly): the BEMF velocity
// loop's step response and the Speed Mode top speed, both emerging from firmware timing on the
// plant's physics rather than from constants.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <span>
#include <vector>

#include "../host_serial.hpp"
#include "hil/emulator/emulator.hpp"
#include "hil/protocol/serial.hpp"
#include "plant_test_support.hpp"

namespace hil::emulator {
namespace {

namespace proto = hil::protocol;

class Host {
 public:
  explicit Host(Emulator& emulator) : emulator_(emulator) {}

  template <class Message>
  void send(const Message& message) {
    std::vector<std::uint8_t> wire;
    framer_.frame(message, wire);
    emulator_.host_write_serial(wire);
  }

  // Runs for duration_us with a heartbeat every 100 ms, sampling wheel 0 and the robot's
  // forward speed every 5 ms.
  void run(std::uint32_t duration_us, std::vector<double>& wheel_rad_s, std::vector<double>& forward_m_s) {
    for (std::uint32_t t = 0; t < duration_us; t += 5000) {
      if (t % 100'000 == 0) {
        send(proto::Heartbeat{250});
      }
      emulator_.advance_by(5000);
      const GroundTruth truth = emulator_.plant().ground_truth();
      wheel_rad_s.push_back(truth.wheels[0].angular_speed_rad_s);
      forward_m_s.push_back(truth.velocity_body.forward_m_s);
    }
  }

 private:
  Emulator& emulator_;
  test::SerialFramer framer_;
};

PlantConfig nominal_board() {
  PlantConfig config = plant_test::floor_config("mecanum.yaml");
  // No standstill offset and no gain spread: the host would calibrate those away (BemfOffset),
  // and the check here is on the plant's nominal calibration.
  config.bemf.offset_counts_min = 0.0;
  config.bemf.offset_counts_max = 0.0;
  config.bemf.gain_spread = 0.0;
  return config;
}

double mean_of(const std::vector<double>& values, std::size_t from) {
  double sum = 0.0;
  for (std::size_t i = from; i < values.size(); ++i) {
    sum += values[i];
  }
  return sum / static_cast<double>(values.size() - from);
}

TEST(ClosedLoop, VelocityStepSettlesOnTheTargetSpeed) {
  Emulator emulator(nominal_board(), firmware::FirmwareConfig{}, 17);
  Host host(emulator);
  host.send(proto::Hello{proto::kProtocolVersion});
  emulator.advance_by(5000);
  constexpr std::int16_t kTargetCounts = 800;
  for (std::uint8_t port = 0; port < firmware::kMotorPorts; ++port) {
    host.send(proto::MotorVelocity{port, kTargetCounts});
  }
  std::vector<double> wheel;
  std::vector<double> forward;
  host.run(1'500'000, wheel, forward);

  // Steady state: the BEMF loop holds 800 counts = 800 x 0.0031 rad/s (3 %: the calibration's
  // own 0.0031-0.0032 range).
  const double target_rad_s = kTargetCounts * 0.0031;
  const double final_rad_s = mean_of(wheel, wheel.size() - 100);
  EXPECT_NEAR(final_rad_s, target_rad_s, target_rad_s * 0.03);
  // docs/firmware-reference.md gives the PID (Kp 1.22, Ki 9/s on BEMF counts, 200 Hz
  // sample-and-hold, median of 3, IIR 0.2) but no measured step, so these bands pin the
  // model's response as a regression check: the saturated start reaches 90 % within 40 ms;
  // the measurement lag costs phase, so the first peak overshoots (by under 35 %) and
  // undershoots; the integral (9/s, slow next to the 31 ms motor) then brings it within 5 %
  // by 300 ms to stay.
  const auto first_90 = std::find_if(wheel.begin(), wheel.end(), [&](double w) { return w > 0.9 * final_rad_s; });
  EXPECT_LT((first_90 - wheel.begin() + 1) * 5, 40);
  const double peak_rad_s = *std::max_element(wheel.begin(), wheel.end());
  EXPECT_LT(peak_rad_s, final_rad_s * 1.35);
  for (std::size_t i = 59; i < wheel.size(); ++i) {
    ASSERT_NEAR(wheel[i], final_rad_s, final_rad_s * 0.05) << "at " << (i + 1) * 5 << " ms";
  }
}

double top_speed_m_s(bool speed_mode) {
  firmware::FirmwareConfig firmware_config;
  firmware_config.speed_mode_at_boot = speed_mode;
  Emulator emulator(nominal_board(), firmware_config, 17);
  Host host(emulator);
  host.send(proto::Hello{proto::kProtocolVersion});
  emulator.advance_by(5000);
  for (std::uint8_t port = 0; port < firmware::kMotorPorts; ++port) {
    if (speed_mode) {
      host.send(proto::MotorPwm{port, firmware::kMaxDutyCounts});
    } else {
      host.send(proto::MotorVelocity{port, 2000});  // beyond reach: the loop saturates at 399
    }
  }
  std::vector<double> wheel;
  std::vector<double> forward;
  host.run(2'000'000, wheel, forward);
  return mean_of(forward, forward.size() - 200);  // the last second
}

TEST(SpeedMode, TopSpeedIsEightToTwelvePercentAboveTheClosedLoopMaximum) {
  const double closed_loop_m_s = top_speed_m_s(false);
  const double speed_mode_m_s = top_speed_m_s(true);
  // docs/firmware-reference.md: robot top speeds 0.21-0.24 m/s; the closed-loop maximum sits
  // just under.
  EXPECT_GT(closed_loop_m_s, 0.18);
  EXPECT_LT(speed_mode_m_s, 0.24);
  const double gain = speed_mode_m_s / closed_loop_m_s - 1.0;
  EXPECT_GE(gain, 0.08);  // the acceptance band around the reference's "about 10 %"
  EXPECT_LE(gain, 0.12);
}

}  // namespace
}  // namespace hil::emulator
