// What the firmware's ADC sees on the motor terminals and the battery, per bridge state.
#include <gtest/gtest.h>

#include <cmath>

#include "plant_test_support.hpp"

namespace hil::emulator {
namespace {

using firmware::BridgeState;
using plant_test::stand_config;

int raw(const firmware::TerminalSample& sample) {
  return static_cast<int>(sample.high_counts) - static_cast<int>(sample.low_counts);
}

Plant quiet_plant() {
  Plant plant(stand_config(), 11);
  plant.faults().noise_scale = 0.0;
  return plant;
}

TEST(TerminalSensing, DrivingShowsTheSupplyBrakingShowsGround) {
  Plant plant = quiet_plant();
  plant.set_bridge(0, BridgeState::kDrive, 200);
  plant.advance(5000);
  // 7.4 V through the 2.18 divider is above the 3.3 V reference: the lead reads full scale.
  EXPECT_EQ(plant.read_terminals(0).high_counts, firmware::kAdcFullScaleCounts);
  EXPECT_EQ(plant.read_terminals(0).low_counts, 0);
  plant.set_bridge(0, BridgeState::kDrive, -200);
  EXPECT_EQ(plant.read_terminals(0).low_counts, firmware::kAdcFullScaleCounts);
  plant.set_bridge(0, BridgeState::kShortBrake, 0);
  const firmware::TerminalSample braked = plant.read_terminals(0);
  EXPECT_EQ(braked.low_counts, 0);
  EXPECT_LE(braked.high_counts, 40);  // the standstill offset only
}

// The bench's fault timeline writes the plant's faults between any two calls, with no bridge
// command in between: a routing fault must show at the very next reading and step.
TEST(TerminalSensing, RoutingFaultsWrittenBetweenCallsTakeEffectAtOnce) {
  Plant plant = quiet_plant();
  plant.set_bridge(0, BridgeState::kDrive, 200);
  plant.set_bridge(1, BridgeState::kShortBrake, 0);
  plant.advance(5000);
  ASSERT_EQ(plant.read_terminals(0).high_counts, firmware::kAdcFullScaleCounts);
  plant.faults().motor_dead[0] = true;
  const firmware::TerminalSample dead = plant.read_terminals(0);
  EXPECT_EQ(dead.low_counts, 0);
  EXPECT_LE(dead.high_counts, 40);  // the standstill offset only
  plant.faults().motor_dead[0] = false;
  EXPECT_EQ(plant.read_terminals(0).high_counts, firmware::kAdcFullScaleCounts);
  plant.faults().motor_reversed[0] = true;
  plant.advance(1);
  EXPECT_EQ(plant.ground_truth().wheels[0].duty_counts, -200);
  plant.faults().port_permutation = {1, 0, 2, 3};
  plant.advance(1);
  // Ports 0 and 1 now reach each other's wheel.
  EXPECT_EQ(plant.ground_truth().wheels[1].duty_counts, -200);
  EXPECT_EQ(plant.ground_truth().wheels[0].bridge, BridgeState::kShortBrake);
}

TEST(TerminalSensing, CoastShowsFlybackFirstThenBackEmf) {
  Plant plant = quiet_plant();
  plant.set_bridge(0, BridgeState::kDrive, 300);
  plant.advance(1'000'000);
  const double emf_counts = plant.ground_truth().wheels[0].angular_speed_rad_s / 0.0031;
  plant.set_bridge(0, BridgeState::kCoast, 300);
  plant.advance(20);
  // The winding's current still flows through the diodes: a lead is clamped above the supply,
  // which is why the firmware waits 500 us before it samples.
  EXPECT_LT(raw(plant.read_terminals(0)), -3000);
  plant.advance(480);
  // 3 %: the divider gain is drawn per port with a 2 % sigma; the offset adds 20-40 counts.
  EXPECT_NEAR(raw(plant.read_terminals(0)), emf_counts + 30.0, emf_counts * 0.05 + 10.0);
}

TEST(TerminalSensing, PositiveDutyGivesPositiveBemfWhateverTheWiringPolarity) {
  PlantConfig config = stand_config();
  config.wiring[0].polarity = -1;
  Plant plant(config, 2);
  plant.faults().noise_scale = 0.0;
  plant.set_bridge(0, BridgeState::kDrive, 300);
  plant.advance(500'000);
  EXPECT_LT(plant.ground_truth().wheels[0].angular_speed_rad_s, -1.0);  // the wheel runs backwards
  plant.set_bridge(0, BridgeState::kCoast, 300);
  plant.advance(500);
  EXPECT_GT(raw(plant.read_terminals(0)), 300);  // but the port still sees positive BEMF
}

TEST(TerminalSensing, NoiseHasTheConfiguredSpread) {
  Plant plant(stand_config(), 4);
  plant.set_bridge(0, BridgeState::kDrive, 200);
  plant.advance(500'000);
  plant.set_bridge(0, BridgeState::kCoast, 200);
  plant.advance(500);
  double sum = 0.0;
  double sum_sq = 0.0;
  constexpr int kSamples = 4000;
  for (int i = 0; i < kSamples; ++i) {
    const double counts = plant.read_terminals(0).high_counts;
    sum += counts;
    sum_sq += counts * counts;
  }
  const double mean = sum / kSamples;
  const double sigma = std::sqrt(sum_sq / kSamples - mean * mean);
  // Configured sigma 2 counts, plus 1/sqrt(12) of rounding; 10 % is the sampling error of
  // 4000 samples with margin.
  EXPECT_NEAR(sigma, std::sqrt(4.0 + 1.0 / 12.0), 0.2);
}

TEST(TerminalSensing, GlitchFaultProducesOutliers) {
  Plant plant = quiet_plant();
  plant.faults().bemf_glitch_probability = 0.5;
  int outliers = 0;
  for (int i = 0; i < 400; ++i) {
    const firmware::TerminalSample sample = plant.read_terminals(1);
    outliers += (sample.high_counts > 100 || sample.low_counts > 100) ? 1 : 0;
  }
  // Half the samples glitch, and a glitch lands above 100 counts 97.5 % of the time.
  EXPECT_GT(outliers, 150);
  EXPECT_LT(outliers, 250);
}

TEST(BatterySensing, AdcReadsThePackThroughItsDivider) {
  Plant plant = quiet_plant();
  plant.advance(1000);
  const double expected = plant.ground_truth().battery_terminal_v / 4.0 / 3.3 * 4095.0;
  EXPECT_NEAR(plant.read_battery_adc(), expected, 0.5);  // one rounding step
}

}  // namespace
}  // namespace hil::emulator
