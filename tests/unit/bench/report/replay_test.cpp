// Replaying a recording's command stream onto the emulator without the stack.
#include "hil/bench/scenario/replay.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "hil/bench/scenario/recording_check.hpp"
#include "recording_fixture.hpp"
#include "temp_dir.hpp"

namespace hil::bench::trace {
namespace {

using ::testing::HasSubstr;

const scenario::SignalDeviation& deviation_of(const std::vector<scenario::SignalDeviation>& all,
                                    const std::string& column) {
  for (const scenario::SignalDeviation& deviation : all) {
    if (deviation.column == column) return deviation;
  }
  ADD_FAILURE() << "no deviation for " << column;
  return all.front();
}

void expect_reproduced(const std::string& name) {
  const scenario::Scenario scenario = test::bundled_scenario(name);
  const Trace recording = test::run_trace(scenario);
  auto replay = scenario::replay_commands(scenario, recording);
  ASSERT_TRUE(replay.ok()) << replay.error().message;
  ASSERT_EQ(replay->samples.size(), recording.samples.size());
  for (const scenario::SignalDeviation& deviation :
       scenario::replay_deviations(*replay, recording)) {
    EXPECT_EQ(deviation.samples, recording.samples.size()) << deviation.column;
    // Same plant, firmware, seed and bytes at the same times: the same doubles, bit for bit.
    EXPECT_EQ(deviation.max_abs, 0.0)
        << name << ": " << deviation.column << " at " << deviation.at_us << " us";
  }
}

TEST(Replay, TheRecordingsOwnPlantAndSeedReproduceTheTruthBitForBit) {
  expect_reproduced("wheel_order/mecanum_forward");
  expect_reproduced("wheel_order/differential_turn_left");
}

TEST(Replay, PlantFaultsArePlayedAgainAtTheirTimes) {
  expect_reproduced("faults/mecanum_wheels_blocked");
}

TEST(Replay, ACanRecordingReplaysItsFrames) {
  expect_reproduced("link/mecanum_forward_can_frames");
}

TEST(Replay, AChangedPlantShowsInTheTruthAndFailsItsBands) {
  const scenario::Scenario scenario = test::bundled_scenario("wheel_order/mecanum_forward");
  const Trace recording = test::run_trace(scenario);
  scenario::ReplayOptions options;
  test::TempDir dir("replay-plant");
  options.plant_file = test::write_larger_wheel_plant(dir.path() / "plant.yaml").string();
  options.plant = emulator::load_plant_config(options.plant_file);
  auto replay = scenario::replay_commands(scenario, recording, options);
  ASSERT_TRUE(replay.ok()) << replay.error().message;
  EXPECT_EQ(replay->header.plant, options.plant_file);
  const auto deviations = scenario::replay_deviations(*replay, recording);
  // The commands of a 30 cm drive on wheels 6.7 % larger: about 2 cm further, not rounding.
  EXPECT_GT(deviation_of(deviations, "truth_x_m").max_abs, 0.01);
  const auto failures = scenario::band_failures(*replay, recording, {{{"truth_x_m", 0.001}}, 0});
  ASSERT_EQ(failures.size(), 1U);
  EXPECT_THAT(failures[0], HasSubstr("truth_x_m = "));
}

TEST(Replay, AnotherSeedDeviatesButStaysClose) {
  const scenario::Scenario scenario = test::bundled_scenario("wheel_order/mecanum_forward");
  const Trace recording = test::run_trace(scenario);
  scenario::ReplayOptions options;
  options.seed = recording.header.seed + 1;
  auto replay = scenario::replay_commands(scenario, recording, options);
  ASSERT_TRUE(replay.ok()) << replay.error().message;
  const double dx =
      deviation_of(scenario::replay_deviations(*replay, recording), "truth_x_m").max_abs;
  EXPECT_GT(dx, 0.0);   // sensor noise reaches the plant through the firmware's BEMF loop
  EXPECT_LT(dx, 0.02);  // but the same commands still drive the same 30 cm
}

TEST(Replay, APlantOfAnotherDrivetrainIsRefused) {
  const scenario::Scenario scenario = test::bundled_scenario("wheel_order/mecanum_forward");
  const Trace recording = test::run_trace(scenario);
  scenario::ReplayOptions options;
  options.plant =
      emulator::load_plant_config(test::source_path("fixtures/plants/differential.yaml"));
  auto replay = scenario::replay_commands(scenario, recording, options);
  ASSERT_FALSE(replay.ok());
  EXPECT_THAT(replay.error().message, HasSubstr("the plant has 2 wheels but the recording 4"));
}

}  // namespace
}  // namespace hil::bench::trace
