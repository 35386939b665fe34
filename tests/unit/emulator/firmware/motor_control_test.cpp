// The motor-control part of the firmware core against a fake board: BEMF round robin, each mode,
// transitions, MTP `done`, Speed Mode.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>

#include "fake_hardware.hpp"
#include "hil/emulator/firmware/motor_control.hpp"

namespace hil::emulator::firmware {
namespace {

using test::FakeHardware;

struct MotorControlTest : ::testing::Test {
  FakeHardware hw;
  MotorControl control{hw, false};
};

TEST_F(MotorControlTest, MeasuresEachMotorEveryFiveMillisecondsInACoastWindow) {
  ASSERT_EQ(control.set_pwm(2, 300), CommandResult::kOk);
  hw.writes.clear();
  hw.run(control, 20000);
  // Port 2 is coasted for its window once per 4 slots and driven again at the conversion.
  std::vector<std::uint32_t> coast_at;
  std::vector<std::uint32_t> restore_at;
  for (const auto& write : hw.writes) {
    if (write.port != 2) {
      continue;
    }
    (write.state == BridgeState::kCoast ? coast_at : restore_at).push_back(write.at_us);
  }
  ASSERT_GE(coast_at.size(), 3U);
  for (std::size_t i = 1; i < coast_at.size(); ++i) {
    EXPECT_EQ(coast_at[i] - coast_at[i - 1], kBemfMeasurePeriodUs);
  }
  // The window ends with the third conversion, 500 us settle + 2 x 22 us later.
  const auto restore = std::find_if(restore_at.begin(), restore_at.end(),
                                    [&](std::uint32_t t) { return t > coast_at[0]; });
  ASSERT_NE(restore, restore_at.end());
  EXPECT_EQ(*restore - coast_at[0], kBemfSettleUs + 2 * kBemfSampleSpacingUs);
  // Terminals are read only after the settle time, three times per window.
  EXPECT_EQ(hw.terminal_reads.size() % 3, 0U);
  EXPECT_EQ(hw.terminal_reads[1] - hw.terminal_reads[0], kBemfSampleSpacingUs);
}

TEST_F(MotorControlTest, PwmModeDrivesImmediatelyAndZeroDutyCoasts) {
  ASSERT_EQ(control.set_pwm(0, -200), CommandResult::kOk);
  EXPECT_EQ(hw.bridges[0].state, BridgeState::kDrive);
  EXPECT_EQ(hw.bridges[0].duty_counts, -200);
  ASSERT_EQ(control.set_pwm(0, 0), CommandResult::kOk);
  EXPECT_EQ(hw.bridges[0].state, BridgeState::kCoast);
  ASSERT_EQ(control.set_brake(0), CommandResult::kOk);
  EXPECT_EQ(hw.bridges[0].state, BridgeState::kShortBrake);
  ASSERT_EQ(control.set_off(0), CommandResult::kOk);
  EXPECT_EQ(hw.bridges[0].state, BridgeState::kCoast);
}

TEST_F(MotorControlTest, InvalidCommandsChangeNothing) {
  ASSERT_EQ(control.set_pwm(1, 150), CommandResult::kOk);
  EXPECT_EQ(control.set_pwm(1, 400), CommandResult::kOutOfRange);
  EXPECT_EQ(control.set_pwm(4, 100), CommandResult::kInvalidPort);
  EXPECT_EQ(control.set_velocity(1, 2001), CommandResult::kOutOfRange);
  EXPECT_EQ(control.set_gains(1, PidGains{-1.0F, 9.0F, 0.0F}), CommandResult::kOutOfRange);
  EXPECT_EQ(control.set_limits(PidLimits{0.0F, 100.0F}), CommandResult::kOutOfRange);
  EXPECT_EQ(control.channel(1).mode(), MotorMode::kPwm);
  EXPECT_EQ(hw.bridges[1].duty_counts, 150);
  EXPECT_FLOAT_EQ(control.channel(1).gains().kp, 1.22F);
  EXPECT_FLOAT_EQ(control.limits().output_counts, 399.0F);
}

TEST_F(MotorControlTest, PositionIntegratesCorrectedBemfOverTime) {
  ASSERT_EQ(control.set_pwm(0, 100), CommandResult::kOk);
  hw.run(control, 1000000);
  const std::int32_t bemf = control.channel(0).bemf_counts();
  // Fake motor: 100 duty -> 413 counts; coasting 11 % of the time against a 10x slower coast
  // decay settles at 408; +-10 covers the held value's ripple.
  EXPECT_NEAR(bemf, 408, 10);
  hw.run(control, 1000000);
  // v21 unit: ticks per second equal BEMF counts; the second second is at steady speed, so one
  // second adds one BEMF value (+-2 %: the held value moves a few counts between samples).
  const std::int32_t before = control.channel(0).position_ticks();
  hw.run(control, 1000000);
  EXPECT_NEAR(control.channel(0).position_ticks() - before, bemf, 0.02 * bemf);
}

TEST_F(MotorControlTest, OffsetAndDeadZoneHoldStandstillAtZero) {
  hw.offset_counts[3] = 30.0;  // what a real motor shows at standstill
  hw.run(control, 200000);
  EXPECT_EQ(control.channel(3).bemf_counts(), 30 > kBemfDeadZoneCounts ? 30 : 0);
  ASSERT_EQ(control.set_offset(3, 30), CommandResult::kOk);
  hw.offset_counts[3] = 50.0;  // 20 counts left after the offset: inside the dead-zone
  hw.run(control, 200000);
  EXPECT_EQ(control.channel(3).bemf_counts(), 0);
  const std::int32_t position = control.channel(3).position_ticks();
  hw.run(control, 200000);
  EXPECT_EQ(control.channel(3).position_ticks(), position);
}

TEST_F(MotorControlTest, GuardDiscardsImplausibleReadingsWithoutIntegrating) {
  // Three glitched conversions in one window survive the median; the IIR step then exceeds
  // 2000 counts (0.8 * 0 + 0.2 * 20000), so the window is discarded.
  hw.glitches = {20000.0, 20000.0, 20000.0};
  hw.run(control, 1250);
  EXPECT_EQ(control.discarded_samples(), 1U);
  EXPECT_EQ(control.channel(0).bemf_counts(), 0);
  EXPECT_EQ(control.channel(0).position_ticks(), 0);
  // A single glitch is removed by the median and does not count as discarded.
  hw.glitches = {20000.0};
  hw.run(control, kBemfMeasurePeriodUs);
  EXPECT_EQ(control.discarded_samples(), 1U);
}

TEST_F(MotorControlTest, LateCycleIsAbortedAndTheNextMotorMeasured) {
  hw.run(control, 100);  // window of port 0 open since t = 0
  hw.advance(kBemfCycleAbortUs + 100);
  control.service();
  EXPECT_EQ(control.aborted_cycles(), 1U);
  EXPECT_TRUE(hw.terminal_reads.empty());
}

TEST_F(MotorControlTest, VelocityModeSettlesOnTarget) {
  ASSERT_EQ(control.set_velocity(1, 800), CommandResult::kOk);
  hw.run(control, 2000000);
  // Integral action removes the steady-state error; the rest is the BEMF dead-zone and the
  // ripple of 200 Hz measurements on an 11 %-coasting motor: 3 % of the target.
  EXPECT_NEAR(control.channel(1).bemf_counts(), 800, 24);
  EXPECT_EQ(control.channel(1).mode(), MotorMode::kVelocity);
}

TEST_F(MotorControlTest, AntiWindupKeepsTheIntegralBoundedWhileSaturated) {
  // 2000 counts need more than full duty on the fake motor (~1650 max): the output saturates.
  ASSERT_EQ(control.set_velocity(0, 2000), CommandResult::kOk);
  hw.run(control, 3000000);
  EXPECT_EQ(std::abs(hw.bridges[0].duty_counts), kMaxDutyCounts);
  EXPECT_LE(control.channel(0).integral_counts(), 399.0F);
  // Back to a reachable target: without wind-up the output leaves saturation within 100 ms.
  ASSERT_EQ(control.set_velocity(0, 400), CommandResult::kOk);
  hw.run(control, 100000);
  EXPECT_LT(hw.bridges[0].duty_counts, kMaxDutyCounts);
}

TEST_F(MotorControlTest, ModeChangeResetsTheController) {
  ASSERT_EQ(control.set_velocity(0, 600), CommandResult::kOk);
  hw.run(control, 500000);
  EXPECT_GT(control.channel(0).integral_counts(), 0.0F);
  ASSERT_EQ(control.set_pwm(0, 50), CommandResult::kOk);
  ASSERT_EQ(control.set_velocity(0, 600), CommandResult::kOk);
  EXPECT_FLOAT_EQ(control.channel(0).integral_counts(), 0.0F);
}

TEST_F(MotorControlTest, MoveToPositionReachesGoalThenBrakesAndStaysDone) {
  // The braking curve v = sqrt(2 * 10 * e) needs 2 * sqrt(e / 20) s: about 8 s for 300 ticks.
  ASSERT_EQ(control.set_position_goal(0, 300, 0), CommandResult::kOk);
  EXPECT_FALSE(control.channel(0).done());
  hw.run(control, 12000000);
  ASSERT_TRUE(control.channel(0).done());
  EXPECT_NEAR(control.channel(0).position_ticks(), 300, kMtpDoneToleranceTicks);
  // The controller's output (the bridge itself also coasts in each measurement window).
  EXPECT_EQ(control.channel(0).output().state, BridgeState::kShortBrake);
  // Sticky: pushing the wheel away from the goal does not re-enable the motor.
  hw.speed_counts[0] = -300.0;
  hw.run(control, 500000);
  EXPECT_TRUE(control.channel(0).done());
  EXPECT_EQ(control.channel(0).output().state, BridgeState::kShortBrake);
  // Re-sending the same goal keeps it; a new goal clears it.
  ASSERT_EQ(control.set_position_goal(0, 300, 0), CommandResult::kOk);
  EXPECT_TRUE(control.channel(0).done());
  ASSERT_EQ(control.set_position_goal(0, 500, 0), CommandResult::kOk);
  EXPECT_FALSE(control.channel(0).done());
  // Any mode change clears it as well.
  hw.run(control, 12000000);
  ASSERT_TRUE(control.channel(0).done());
  ASSERT_EQ(control.set_brake(0), CommandResult::kOk);
  EXPECT_FALSE(control.channel(0).done());
}

TEST(MoveToPositionProfile, FollowsTheSquareRootCurveWithLimitedAcceleration) {
  MoveToPosition mtp;
  mtp.set_goal(100000, 250);
  // Far from the goal: acceleration-limited ramp, 150 counts per update, capped at the limit.
  EXPECT_FLOAT_EQ(mtp.step(0, 0).velocity_target_counts, 150.0F);
  EXPECT_FLOAT_EQ(mtp.step(0, 1250).velocity_target_counts, 250.0F);
  // Near the goal the curve sqrt(2 * 10 * |e|) takes over at once and drops the integral.
  const MtpStep near = mtp.step(100000 - 500, 2500);
  EXPECT_FLOAT_EQ(near.velocity_target_counts, 100.0F);
  EXPECT_TRUE(near.clear_integral);
  // Just outside the tolerance the curve still gives sqrt(20 * 41).
  EXPECT_FLOAT_EQ(mtp.step(100000 - 41, 3750).velocity_target_counts, 28.635642F);
  // Signed by the error; a limit <= 0 means 300, reached after two acceleration steps.
  MoveToPosition reverse;
  reverse.set_goal(-100000, -5);
  EXPECT_FLOAT_EQ(reverse.step(0, 0).velocity_target_counts, -150.0F);
  EXPECT_FLOAT_EQ(reverse.step(0, 1250).velocity_target_counts, -300.0F);
  EXPECT_FLOAT_EQ(reverse.step(0, 2500).velocity_target_counts, -300.0F);
  EXPECT_TRUE(reverse.step(-100000 + 40, 3750).brake);
}

TEST(MoveToPositionProfile, GivesUpOneSecondAfterItsLastProgress) {
  MoveToPosition mtp;
  mtp.set_goal(1000, 0);
  EXPECT_FALSE(mtp.step(0, 0).gave_up);
  // Creeping closer, one tick at a time, keeps it going however slowly.
  EXPECT_FALSE(mtp.step(1, kMtpNoProgressUs - 1).gave_up);
  EXPECT_FALSE(mtp.step(2, 2 * kMtpNoProgressUs - 2).gave_up);
  // Moving away is no progress; nor is standing still.
  EXPECT_FALSE(mtp.step(-50, 3 * kMtpNoProgressUs - 3).gave_up);
  const MtpStep stuck = mtp.step(2, 3 * kMtpNoProgressUs - 2);
  EXPECT_TRUE(stuck.gave_up);
  EXPECT_TRUE(stuck.brake);
  EXPECT_FLOAT_EQ(stuck.velocity_target_counts, 0.0F);
  // The clock wraps after 71.6 min: durations are differences, so a wrap changes nothing.
  MoveToPosition wrapped;
  wrapped.set_goal(1000, 0);
  EXPECT_FALSE(wrapped.step(0, 0xFFFFFF00U).gave_up);
  EXPECT_FALSE(wrapped.step(0, 0xFFFFFF00U + kMtpNoProgressUs - 1).gave_up);
  EXPECT_TRUE(wrapped.step(0, 0xFFFFFF00U + kMtpNoProgressUs).gave_up);
  // A new goal starts the record afresh.
  wrapped.set_goal(2000, 0);
  EXPECT_FALSE(wrapped.step(0, 0xFFFFFF00U + 2 * kMtpNoProgressUs).gave_up);
}

TEST_F(MotorControlTest, AStuckMoveBrakesTheMotorAndReportsOnce) {
  hw.stalled[1] = true;
  ASSERT_EQ(control.set_position_goal(1, 800, 0), CommandResult::kOk);
  hw.run(control, kMtpNoProgressUs - kBemfMeasurePeriodUs);
  EXPECT_EQ(control.channel(1).mode(), MotorMode::kMoveToPosition);
  EXPECT_FALSE(control.take_abandoned_move(1));
  hw.run(control, 2 * kBemfMeasurePeriodUs);
  EXPECT_EQ(control.channel(1).mode(), MotorMode::kBrake);
  EXPECT_EQ(control.channel(1).output().state, BridgeState::kShortBrake);
  EXPECT_TRUE(control.take_abandoned_move(1));
  EXPECT_FALSE(control.take_abandoned_move(1));
  EXPECT_FALSE(control.take_abandoned_move(0));
}

TEST_F(MotorControlTest, SpeedModeRefusesClosedLoopAndDropsTheWindows) {
  ASSERT_EQ(control.set_velocity(2, 500), CommandResult::kOk);
  hw.run(control, 200000);
  const std::int32_t position = control.channel(2).position_ticks();
  control.set_speed_mode(true);
  // Closed-loop modes are forced to coast on entry and refused while it lasts.
  EXPECT_EQ(control.channel(2).mode(), MotorMode::kOff);
  EXPECT_EQ(hw.bridges[2].state, BridgeState::kCoast);
  EXPECT_EQ(control.set_velocity(2, 500), CommandResult::kRefusedInSpeedMode);
  EXPECT_EQ(control.set_position_goal(2, 500, 0), CommandResult::kRefusedInSpeedMode);
  EXPECT_EQ(control.channel(2).mode(), MotorMode::kOff);

  ASSERT_EQ(control.set_pwm(2, 399), CommandResult::kOk);
  hw.writes.clear();
  hw.terminal_reads.clear();
  hw.run(control, 100000);
  EXPECT_TRUE(hw.terminal_reads.empty());
  for (const auto& write : hw.writes) {
    if (write.port == 2) {
      EXPECT_EQ(write.state, BridgeState::kDrive) << "coast window at " << write.at_us;
    }
  }
  // A plain refresh every slot: 80 slots in 100 ms, each writing all four bridges.
  EXPECT_NEAR(static_cast<double>(hw.writes.size()), 80.0 * kMotorPorts, kMotorPorts);
  EXPECT_EQ(control.channel(2).bemf_counts(), 0);
  EXPECT_EQ(control.channel(2).position_ticks(), position);

  control.set_speed_mode(false);
  EXPECT_EQ(control.set_velocity(2, 500), CommandResult::kOk);
}

TEST_F(MotorControlTest, CoastAllStopsEveryMotorAtOnce) {
  for (std::uint8_t port = 0; port < kMotorPorts; ++port) {
    ASSERT_EQ(control.set_pwm(port, 200), CommandResult::kOk);
  }
  hw.run(control, 3000);
  control.coast_all();
  for (std::uint8_t port = 0; port < kMotorPorts; ++port) {
    EXPECT_EQ(hw.bridges[port].state, BridgeState::kCoast);
    EXPECT_EQ(hw.bridges[port].at_us, hw.now_us);
    EXPECT_EQ(control.channel(port).mode(), MotorMode::kOff);
  }
}

}  // namespace
}  // namespace hil::emulator::firmware
