// Speed Mode in the stack: the acknowledged toggle, rejection of cm=/degrees= steps before
// anything moves, and until= steps that still hold their heading (from the IMU).

#include <gtest/gtest.h>

#include <cmath>

#include "hil/stack/dsl.hpp"
#include "mission_fixture.hpp"

namespace hil::stack {
namespace {

using namespace dsl;
using testing::mecanum_inverted_right_robot;
using testing::mecanum_robot;
using testing::MissionFixture;

void enter_speed_mode(MissionFixture& f) {
  f.platform.request_speed_mode(true);
  for (int i = 0; i < 10; ++i) f.platform.advance(0.01);
  ASSERT_TRUE(f.platform.speed_mode_active());
}

TEST(SpeedMode, DistanceStepIsRejectedBeforeAnythingMoves) {
  MissionFixture f(mecanum_robot());
  enter_speed_mode(f);
  const StepResult r = f.run(seq({wait_seconds(0.5), drive_forward({.cm = 50})}));
  EXPECT_EQ(r.reason, TerminationReason::rejected);
  EXPECT_NE(r.message.find("drive_forward(cm=50) rejected: Speed Mode is active"),
            std::string::npos)
      << r.message;
  EXPECT_NE(r.message.find("give an until= condition instead of cm="), std::string::npos);
  EXPECT_EQ(r.duration_s, 0.0);  // rejected at start: not even the wait ran
  EXPECT_EQ(f.platform.pose().x_m, 0.0);
}

TEST(SpeedMode, RejectionIsFoundThroughTheToggleInTheSameMission) {
  MissionFixture f(mecanum_robot());
  const StepResult r = f.run(seq({set_speed_mode(true), turn_left({.degrees = 90})}));
  EXPECT_EQ(r.reason, TerminationReason::rejected);
  EXPECT_NE(r.message.find("turn_left(degrees=90) rejected"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("instead of degrees="), std::string::npos) << r.message;
  EXPECT_EQ(f.platform.speed_mode_requests(), 0);  // nothing was sent to the firmware
}

TEST(SpeedMode, UntilConditionsThatNeedTheWheelsAreRejected) {
  MissionFixture f(mecanum_robot());
  enter_speed_mode(f);
  const StepResult r = f.run(drive_forward({.until = any({after_cm(50), after_cm(60)})}));
  EXPECT_EQ(r.reason, TerminationReason::rejected);
  EXPECT_NE(r.message.find("needs wheel feedback (BEMF), which Speed Mode turns off"),
            std::string::npos)
      << r.message;
  // A wheel-blind condition combined with one that works in Speed Mode is accepted.
  MissionFixture g(mecanum_robot());
  enter_speed_mode(g);
  const StepResult ok = g.run(drive_forward({.until = any({after_cm(50), after_seconds(0.5)})}));
  EXPECT_EQ(ok.reason, TerminationReason::condition_met) << ok.message;
  EXPECT_EQ(ok.message, "any(after_cm(50), after_seconds(0.5))");
}

TEST(SpeedMode, UntilStepsRunOnPwmAndHoldHeadingFromTheImu) {
  MissionFixture f(mecanum_robot());
  at(f.platform.wheel_gain, MecanumWheel::front_left) = 0.8;  // a weak front-left wheel would turn the robot
  const StepResult r = f.run(seq({set_speed_mode(true), drive_forward({.until = after_seconds(2)}),
                                  set_speed_mode(false), drive_forward({.cm = 10})}));
  EXPECT_EQ(r.reason, TerminationReason::completed) << r.message;
  const std::vector<StepResult>& all = f.runner.state().finished_steps;
  ASSERT_EQ(all.size(), 5U);
  EXPECT_EQ(all[1].reason, TerminationReason::condition_met);
  // 2 s near the 5.5 rad/s PWM top speed of 37.5 mm wheels (~0.2 m/s).
  EXPECT_GT(f.platform.pose().x_m, 0.3);
  // Heading held by the IMU-driven heading PID: a few degrees at most despite the weak wheel.
  EXPECT_LT(std::abs(f.platform.pose().heading_rad), 0.05);
}

TEST(SpeedMode, CommandsAreOpenLoopPwmWithTheDominantWheelAtFullScale) {
  MissionFixture f(mecanum_inverted_right_robot());
  enter_speed_mode(f);
  f.runner.start(strafe_right({.until = after_seconds(5)}));
  for (int i = 0; i < 50; ++i) {
    f.platform.advance(0.01);
    (void)f.runner.tick();
  }
  double peak = 0.0;
  const Wheels<MotorState>& motors = f.runner.state().motors;
  for_each_wheel(motors, [&](auto, const MotorState& m) {
    EXPECT_EQ(m.command.mode, MotorMode::pwm);
    peak = std::max(peak, std::abs(m.command.pwm_percent));
  });
  EXPECT_EQ(peak, 100.0);
  // Strafe right: front-left +, front-right - (inverted wiring: + on the wire).
  EXPECT_GT(at(motors, MecanumWheel::front_left).command.pwm_percent, 0.0);
  EXPECT_GT(at(motors, MecanumWheel::front_right).command.pwm_percent, 0.0);
  EXPECT_LT(f.platform.pose().y_m, -0.02);
}

TEST(SpeedMode, ToggleWaitsForTheAcknowledgement) {
  MissionFixture f(mecanum_robot());
  f.platform.speed_mode_ack_delay_s = 0.2;
  const StepResult r = f.run(set_speed_mode(true));
  EXPECT_EQ(r.reason, TerminationReason::completed);
  EXPECT_NEAR(r.duration_s, 0.2, 0.011);  // the ack becomes visible on the next tick
  EXPECT_TRUE(f.runner.state().speed_mode_active);
}

TEST(SpeedMode, ToggleWithoutAcknowledgementFailsLoudly) {
  MissionFixture f(mecanum_robot());
  f.platform.speed_mode_ack_delay_s.reset();
  const StepResult r = f.run(seq({set_speed_mode(true), drive_forward({.until = after_seconds(1)})}));
  EXPECT_EQ(r.reason, TerminationReason::timeout);
  EXPECT_NE(r.message.find("SPEED MODE TOGGLE FAILED: set_speed_mode(on) was not acknowledged "
                           "by the firmware within 0.5 s"),
            std::string::npos)
      << r.message;
  EXPECT_EQ(f.runner.state().run, RunState::failed);
  EXPECT_NEAR(f.runner.state().finished_steps.front().duration_s, 0.5, 0.011);
  EXPECT_EQ(f.platform.pose().x_m, 0.0);  // the drive never started
}

}  // namespace
}  // namespace hil::stack
