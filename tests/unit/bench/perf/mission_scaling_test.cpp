// The cost-growth figure runs the reference mission at several lengths: the longer mission is
// the same steps again, so simulated time grows with the step count and the run still passes.
#include <gtest/gtest.h>

#include <string>

#include "hil/bench/perf/lockstep_rate.hpp"
#include "hil/bench/scenario/scenario_file.hpp"

namespace {

using namespace hil::bench;

TEST(MissionScaling, TwiceTheStepsIsTwiceTheSimulatedTime) {
  const scenario::Scenario reference =
      scenario::load_scenario_file(
          std::string(HIL_SOURCE_DIR) + "/fixtures/perf/differential_10s.yaml", "differential_10s")
          .scenario;
  const scenario::Scenario shorter = perf::with_mission_steps(reference, 2);
  const scenario::Scenario longer = perf::with_mission_steps(reference, 8);
  ASSERT_EQ(longer.mission.size(), 8U);
  EXPECT_EQ(longer.mission[5].kind, reference.mission[1].kind);
  EXPECT_GE(longer.max_duration_s, 2.0 * reference.max_duration_s);
  const perf::LockstepRate short_run = perf::measure_scenario(shorter, 1, 0.0);
  const perf::LockstepRate long_run = perf::measure_scenario(longer, 1, 0.0);
  EXPECT_EQ(short_run.failed, 0U) << short_run.first_failure;
  EXPECT_EQ(long_run.failed, 0U) << long_run.first_failure;
  // The connect and the stack's 0.2 s accelerometer calibration add the same to both runs, so
  // the difference is the six extra steps of 2.5 s, each to one control period (10 ms).
  EXPECT_NEAR(long_run.simulated_s - short_run.simulated_s, 6 * 2.5, 6 * 0.01);
}

}  // namespace
