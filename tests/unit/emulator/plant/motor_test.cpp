// DC motor, battery and BEMF figures of the plant against docs/firmware-reference.md, on a
// stand (wheels lifted, no load) with the firmware's measurement windows.
#include <gtest/gtest.h>

#include "plant_test_support.hpp"

namespace hil::emulator {
namespace {

using firmware::BridgeState;
using plant_test::drive_all;
using plant_test::stand_config;

constexpr int kSettleSlots = 1600;   // 2 s: the wheel's mechanical time constant is ~31 ms
constexpr int kAverageSlots = 800;   // 1 s of averaging after that

double no_load_speed(double percent) {
  Plant plant(stand_config(), 7);
  const auto duty = static_cast<std::int16_t>(percent * 4.0);
  return drive_all(plant, duty, kSettleSlots + kAverageSlots, kSettleSlots).mean_wheel0_rad_s;
}

TEST(MotorNoLoad, WheelSpeedAgainstPwmMatchesRealFigures) {
  // firmware-reference.md: wheel 0.8-4.4 rad/s over 20-85 % PWM. 5 %: the real motors differ by
  // ~4 % from each other, so a fit inside that spread is as close as the data allows.
  EXPECT_NEAR(no_load_speed(20.0), 0.8, 0.8 * 0.05);
  EXPECT_NEAR(no_load_speed(85.0), 4.4, 4.4 * 0.05);
  // Speed is linear in PWM between those points (the real fit had R^2 0.999): 2 % of mid-speed.
  EXPECT_NEAR(no_load_speed(52.5), (0.8 + 4.4) / 2.0, 2.6 * 0.02);
}

TEST(MotorNoLoad, BelowBreakawayTheWheelStaysStill) {
  // 4 % PWM is under the ~5.6 % dead band implied by the real speed line's intercept.
  EXPECT_EQ(no_load_speed(4.0), 0.0);
}

TEST(BemfSensing, CountsPerWheelSpeedMatchRealCalibration) {
  PlantConfig config = stand_config();
  config.bemf.gain_spread = 0.0;  // the nominal board, so the check is on the model, not the draw
  Plant still(config, 3);
  const double offset_counts = drive_all(still, 0, 400, 0).mean_raw_counts;
  Plant slow(config, 3);
  const auto at_20 = drive_all(slow, 80, kSettleSlots + kAverageSlots, kSettleSlots);
  Plant fast(config, 3);
  const auto at_85 = drive_all(fast, 340, kSettleSlots + kAverageSlots, kSettleSlots);
  const double rad_s_per_count = (at_85.mean_wheel0_rad_s - at_20.mean_wheel0_rad_s) /
                                 (at_85.mean_raw_counts - at_20.mean_raw_counts);
  // firmware-reference.md: 0.0031-0.0032 rad/s per count; 3 % spans that range plus quantisation.
  EXPECT_NEAR(rad_s_per_count, 0.0031, 0.0031 * 0.03);
  // firmware-reference.md: ~1400 counts at 85 %; 5 % is the motor-to-motor spread.
  EXPECT_NEAR(at_85.mean_raw_counts - offset_counts, 1400.0, 70.0);
  // The standstill offset is drawn from the configured 20-40 counts.
  EXPECT_GE(offset_counts, 19.0);
  EXPECT_LE(offset_counts, 41.0);
}

TEST(MotorNoLoad, NoMeasurementWindowsGiveAboutTenPercentMoreTopSpeed) {
  // The plant half of the Speed Mode claim: the same full duty without the firmware's coast
  // windows. firmware-reference.md: "about 10 %"; the acceptance band is 8-12 %.
  Plant windows(stand_config(), 5);
  const double with_windows =
      drive_all(windows, firmware::kMaxDutyCounts, kSettleSlots + kAverageSlots, kSettleSlots).mean_wheel0_rad_s;
  Plant no_windows(stand_config(), 5);
  const double without_windows =
      drive_all(no_windows, firmware::kMaxDutyCounts, kSettleSlots + kAverageSlots, kSettleSlots, false)
          .mean_wheel0_rad_s;
  const double gain = without_windows / with_windows - 1.0;
  EXPECT_GE(gain, 0.08);
  EXPECT_LE(gain, 0.12);
}

// Spins port 0 up, switches it to `stop_state` and returns the time until the wheel is still.
double stop_time_s(BridgeState stop_state) {
  Plant plant(stand_config(), 1);
  plant.set_bridge(0, BridgeState::kDrive, 340);
  plant.advance(1'000'000);
  EXPECT_GT(plant.ground_truth().wheels[0].angular_speed_rad_s, 4.0);
  plant.set_bridge(0, stop_state, 0);
  for (int ms = 1; ms <= 2000; ++ms) {
    plant.advance(1000);
    if (plant.ground_truth().wheels[0].angular_speed_rad_s == 0.0) {
      return ms * 1e-3;
    }
  }
  return 2.0;
}

TEST(MotorStop, ShortBrakeStopsFasterThanCoast) {
  const double coast_s = stop_time_s(BridgeState::kCoast);
  const double brake_s = stop_time_s(BridgeState::kShortBrake);
  EXPECT_LT(coast_s, 2.0);  // friction alone stops a coasting wheel
  // The shorted winding adds its back-EMF damping (k^2/R is ~0.9x the gearbox's viscous term),
  // so a brake must cut the stopping time by a clear margin, not a rounding difference.
  EXPECT_LT(brake_s, 0.8 * coast_s);
}

TEST(Battery, VoltageSagsUnderLoad) {
  Plant plant(stand_config(), 1);
  plant.advance(10'000);
  const double idle_v = plant.ground_truth().battery_terminal_v;
  const std::uint16_t idle_adc = plant.read_battery_adc();
  for (std::uint8_t port = 0; port < 4; ++port) {
    plant.set_bridge(port, BridgeState::kDrive, firmware::kMaxDutyCounts);
  }
  plant.advance(2'000);  // spin-up: the current is near stall while the wheels are slow
  const GroundTruth loaded = plant.ground_truth();
  const PlantConfig& config = plant.config();
  // 2S LiPo class pack: the sag is the internal resistance times the extra current (1 %: the
  // model is exactly that, the margin is for the one-interval current lag).
  const double expected_drop_v =
      config.battery.internal_resistance_ohm * (loaded.battery_current_a - config.battery.quiescent_current_a);
  EXPECT_GT(expected_drop_v, 0.1);
  EXPECT_NEAR(idle_v - loaded.battery_terminal_v, expected_drop_v, expected_drop_v * 0.01);
  EXPECT_LT(plant.read_battery_adc(), idle_adc);
  // The aged-pack fault deepens the sag.
  plant.faults().battery_extra_resistance_ohm = 0.3;
  plant.advance(1000);
  EXPECT_LT(plant.ground_truth().battery_terminal_v, loaded.battery_terminal_v - 0.2);
}

TEST(MotorFaults, BlockedWheelStallsAndDrawsStallCurrent) {
  Plant plant(stand_config(), 1);
  plant.faults().wheel_blocked[0] = true;
  plant.set_bridge(0, BridgeState::kDrive, firmware::kMaxDutyCounts);
  plant.advance(50'000);
  const GroundTruth truth = plant.ground_truth();
  EXPECT_EQ(truth.wheels[0].angular_speed_rad_s, 0.0);
  // Stall current is V / R; 3 % allows for the sag the stall itself causes.
  const double stall_a = truth.battery_terminal_v * 0.9975 / plant.config().motor.resistance_ohm;
  EXPECT_NEAR(truth.wheels[0].motor_current_a, stall_a, stall_a * 0.03);
}

TEST(MotorFaults, DeadMotorDrawsNothingAndReadsNothing) {
  Plant plant(stand_config(), 1);
  plant.faults().motor_dead[0] = true;
  plant.faults().noise_scale = 0.0;
  plant.set_bridge(0, BridgeState::kDrive, firmware::kMaxDutyCounts);
  plant.advance(200'000);
  const GroundTruth truth = plant.ground_truth();
  EXPECT_EQ(truth.wheels[0].motor_current_a, 0.0);
  EXPECT_EQ(truth.wheels[0].angular_speed_rad_s, 0.0);
  plant.set_bridge(0, BridgeState::kCoast, 0);
  const firmware::TerminalSample sample = plant.read_terminals(0);
  EXPECT_EQ(sample.low_counts, 0);
  EXPECT_LE(sample.high_counts, 41);  // only the standstill offset remains
}

}  // namespace
}  // namespace hil::emulator
