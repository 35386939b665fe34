// Conditions (alone and combined) and step composition: seq, parallel, timeout, wait, link loss,
// and the typed result every step ends with.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "hil/stack/dsl.hpp"
#include "mission_fixture.hpp"

namespace hil::stack {
namespace {

using namespace dsl;
using testing::KinematicPlatform;
using testing::mecanum_robot;
using testing::MissionFixture;

constexpr double kTick = 0.01;
// Time-based results resolve to one control tick; plus rounding of the tick sum.
constexpr double kOneTick = kTick + 1e-9;

// Evaluates a condition on hand-made feedback, one tick at a time.
class ConditionBench {
 public:
  ConditionBench() : robot_(mecanum_robot()), platform_(robot_) {}
  void start(Condition& c) { c.start(context()); }
  bool at(Condition& c, double now_s, double path_m = 0.0, double rotation_rad = 0.0) {
    feedback_.now_s = now_s;
    feedback_.motion.dt_s = kTick;
    feedback_.path_length_m = path_m;
    feedback_.rotation_rad = rotation_rad;
    return c.update(context());
  }
  KinematicPlatform& platform() { return platform_; }
  TickFeedback& feedback() { return feedback_; }

 private:
  StepContext context() { return StepContext(feedback_, robot_, platform_); }
  RobotConfig robot_;
  KinematicPlatform platform_;
  TickFeedback feedback_;
};

TEST(Conditions, AfterSecondsCmAndDegreesCountFromTheirStart) {
  ConditionBench bench;
  Condition seconds = after_seconds(1.0);
  Condition cm = after_cm(20);
  Condition degrees = after_degrees(90);
  bench.feedback().now_s = 5.0;
  bench.feedback().path_length_m = 1.0;
  bench.feedback().rotation_rad = 1.0;
  bench.start(seconds);
  bench.start(cm);
  bench.start(degrees);
  EXPECT_FALSE(bench.at(seconds, 5.99));
  EXPECT_TRUE(bench.at(seconds, 6.0));
  EXPECT_FALSE(bench.at(cm, 6.0, 1.19));
  EXPECT_TRUE(bench.at(cm, 6.0, 1.2));
  EXPECT_FALSE(bench.at(degrees, 6.0, 0.0, 1.0 + std::numbers::pi / 2.0 - 0.001));
  EXPECT_TRUE(bench.at(degrees, 6.0, 0.0, 1.0 + std::numbers::pi / 2.0));
}

TEST(Conditions, SensorThresholds) {
  ConditionBench bench;
  Condition high = digital_is(2, true);
  Condition above = analog_above(1, 2000);
  Condition below = analog_below(1, 500);
  bench.start(high);
  EXPECT_FALSE(bench.at(high, 0.0));
  bench.platform().digital[2] = true;
  EXPECT_TRUE(bench.at(high, 0.0));
  bench.platform().analog[1] = 2000;
  EXPECT_FALSE(bench.at(above, 0.0));  // strictly above
  bench.platform().analog[1] = 2001;
  EXPECT_TRUE(bench.at(above, 0.0));
  EXPECT_FALSE(bench.at(below, 0.0));
  bench.platform().analog[1] = 499;
  EXPECT_TRUE(bench.at(below, 0.0));
}

TEST(Conditions, AnyAllThen) {
  ConditionBench bench;
  Condition either = any({after_seconds(2.0), digital_is(0, true)});
  Condition both = all({after_seconds(1.0), digital_is(0, true)});
  Condition sequence = then(digital_is(0, true), after_seconds(0.5));
  bench.start(either);
  bench.start(both);
  bench.start(sequence);
  EXPECT_FALSE(bench.at(either, 1.0));
  EXPECT_FALSE(bench.at(both, 1.0));  // time has passed but the input is low
  EXPECT_FALSE(bench.at(sequence, 1.0));
  bench.platform().digital[0] = true;
  EXPECT_TRUE(bench.at(either, 1.5));
  EXPECT_TRUE(bench.at(both, 1.5));
  EXPECT_FALSE(bench.at(sequence, 1.5));  // its timer starts now
  bench.platform().digital[0] = false;     // then() does not need the first to stay true
  EXPECT_FALSE(bench.at(sequence, 1.9));
  EXPECT_TRUE(bench.at(sequence, 2.0));
  EXPECT_EQ(sequence.describe(), "then(digital_is(port 0, high), after_seconds(0.5))");
}

TEST(Conditions, CustomPredicateSeesTheContext) {
  ConditionBench bench;
  Condition far = custom("x beyond 10 cm", [](const StepContext& c) {
    return c.feedback().motion.pose_world.x_m > 0.1;
  });
  bench.start(far);
  EXPECT_FALSE(bench.at(far, 0.0));
  bench.feedback().motion.pose_world.x_m = 0.11;
  EXPECT_TRUE(bench.at(far, 0.0));
  EXPECT_EQ(far.describe(), "x beyond 10 cm");
}

TEST(Conditions, InvalidArgumentsFailWhileBuilding) {
  EXPECT_THROW((void)after_seconds(-1.0), std::invalid_argument);
  EXPECT_THROW((void)after_cm(std::nan("")), std::invalid_argument);
  EXPECT_THROW((void)any({}), std::invalid_argument);
  EXPECT_THROW((void)custom("empty", nullptr), std::invalid_argument);
}

TEST(Steps, UntilAfterCmStopsTheDrive) {
  MissionFixture f(mecanum_robot());
  const StepResult r = f.run(drive_forward({.until = after_cm(20)}));
  EXPECT_EQ(r.reason, TerminationReason::condition_met);
  EXPECT_EQ(r.message, "after_cm(20)");
  // Ends on the first tick past 20 cm; at 0.18 m/s a tick is 1.8 mm.
  EXPECT_GE(r.distance_m, 0.2);
  EXPECT_LE(r.distance_m, 0.2 + 0.002);
}

TEST(Steps, UntilAfterDegreesStopsTheTurn) {
  MissionFixture f(mecanum_robot());
  const StepResult r = f.run(turn_right({.until = after_degrees(45)}));
  EXPECT_EQ(r.reason, TerminationReason::condition_met);
  // 1.2 rad/s for one tick is 0.7 deg.
  EXPECT_LE(r.angle_rad, -std::numbers::pi / 4.0);
  EXPECT_GE(r.angle_rad, -std::numbers::pi / 4.0 - 0.013);
}

TEST(Steps, StallDetectedConditionOnOneMotor) {
  MissionFixture f(mecanum_robot());
  f.runner.start(drive_forward({.until = stall_detected(2, 1.0, 0.1)}));
  for (int i = 0; i < 100; ++i) {
    f.platform.advance(kTick);
    (void)f.runner.tick();
  }
  EXPECT_EQ(f.runner.state().run, RunState::running);
  at(f.platform.wheel_gain, MecanumWheel::back_left) = 0.0;  // back-left (port 2) seizes
  (void)testing::run_mission(f.runner, f.platform, 2.0);
  const StepResult& r = f.runner.state().finished_steps.back();
  EXPECT_EQ(r.reason, TerminationReason::condition_met);
  EXPECT_NE(r.message.find("stall_detected(port 2"), std::string::npos) << r.message;
}

TEST(Steps, DigitalInputEndsAnUntilStep) {
  MissionFixture f(mecanum_robot());
  f.runner.start(strafe_left({.until = digital_is(5, true)}));
  while (f.runner.state().calibrating) {  // the step starts after the accelerometer calibration
    f.platform.advance(kTick);
    (void)f.runner.tick();
  }
  for (int i = 0; i < 100; ++i) {
    f.platform.advance(kTick);
    (void)f.runner.tick();
  }
  f.platform.digital[5] = true;
  f.platform.advance(kTick);
  EXPECT_EQ(f.runner.tick(), RunState::succeeded);
  const StepResult& r = f.runner.state().finished_steps.back();
  EXPECT_EQ(r.reason, TerminationReason::condition_met);
  EXPECT_NEAR(r.duration_s, 1.0, kOneTick);
}

TEST(Steps, WaitSecondsStandsStill) {
  MissionFixture f(mecanum_robot());
  const StepResult r = f.run(wait_seconds(1.5));
  EXPECT_EQ(r.reason, TerminationReason::condition_met);
  EXPECT_NEAR(r.duration_s, 1.5, kOneTick);
  EXPECT_EQ(f.platform.pose().x_m, 0.0);
}

TEST(Steps, SeqRunsInOrderAndRecordsEveryResult) {
  MissionFixture f(mecanum_robot());
  const Step forward = drive_forward({.cm = 20});
  const StepResult r = f.run(seq({forward, turn_left({.degrees = 90}), forward}, "square corner"));
  EXPECT_EQ(r.reason, TerminationReason::completed);
  EXPECT_EQ(r.name, "square corner");
  const std::vector<StepResult>& all = f.runner.state().finished_steps;
  ASSERT_EQ(all.size(), 4U);
  EXPECT_EQ(all[0].name, "drive_forward(cm=20)");
  EXPECT_EQ(all[1].reason, TerminationReason::angle_reached);
  EXPECT_EQ(all[2].reason, TerminationReason::distance_reached);
  // The same Step value used twice ran twice, independently: 20 cm +x, then 20 cm +y.
  EXPECT_NEAR(f.platform.pose().x_m, 0.2, 0.008);  // + the 2 deg turn tolerance over 20 cm
  EXPECT_NEAR(f.platform.pose().y_m, 0.2, 0.003);
  EXPECT_NEAR(r.duration_s, all[0].duration_s + all[1].duration_s + all[2].duration_s, 1e-9);
}

TEST(Steps, SeqStopsAtTheFirstFailure) {
  RobotConfig robot = mecanum_robot();
  MissionFixture f(robot);
  f.platform.chassis_blocked = true;
  const StepResult r = f.run(seq({wait_seconds(0.2), drive_forward({.cm = 20}), wait_seconds(5)}));
  EXPECT_EQ(r.reason, TerminationReason::stalled);
  EXPECT_NE(r.message.find("step 2 of 3 (drive_forward(cm=20)) ended: stalled"), std::string::npos)
      << r.message;
  EXPECT_EQ(f.runner.state().finished_steps.size(), 3U);  // wait, drive, seq: never the last wait
  EXPECT_EQ(f.runner.state().run, RunState::failed);
}

TEST(Steps, ParallelRunsAConditionBesideAMotion) {
  MissionFixture f(mecanum_robot());
  const StepResult r =
      f.run(parallel({drive_forward({.cm = 30}), wait_seconds(0.5)}));
  EXPECT_EQ(r.reason, TerminationReason::completed);
  EXPECT_NEAR(f.platform.pose().x_m, 0.3, 0.003);
}

TEST(Steps, ParallelWithTwoMotionsIsRejectedBeforeMoving) {
  MissionFixture f(mecanum_robot());
  const StepResult r = f.run(parallel({drive_forward({.cm = 30}), turn_left({.degrees = 30})}));
  EXPECT_EQ(r.reason, TerminationReason::rejected);
  EXPECT_NE(r.message.find("2 of its steps drive the chassis"), std::string::npos) << r.message;
  EXPECT_EQ(f.platform.pose().x_m, 0.0);
}

TEST(Steps, ParallelFailureCancelsTheOthers) {
  MissionFixture f(mecanum_robot());
  f.platform.chassis_blocked = true;
  const StepResult r = f.run(parallel({drive_forward({.cm = 30}), wait_seconds(10)}));
  EXPECT_EQ(r.reason, TerminationReason::stalled);
  const std::vector<StepResult>& all = f.runner.state().finished_steps;
  ASSERT_EQ(all.size(), 3U);
  EXPECT_EQ(all[0].reason, TerminationReason::stalled);
  EXPECT_EQ(all[1].reason, TerminationReason::cancelled);
  EXPECT_NE(all[1].message.find("cancelled because drive_forward(cm=30) ended: stalled"),
            std::string::npos);
}

TEST(Steps, TimeoutStopsAStepStillRunning) {
  MissionFixture f(mecanum_robot());
  const StepResult r = f.run(timeout(drive_forward({.cm = 100}), 1.0));
  EXPECT_EQ(r.reason, TerminationReason::timeout);
  EXPECT_EQ(r.name, "timeout(drive_forward(cm=100), 1 s)");
  EXPECT_NEAR(r.duration_s, 1.0, kOneTick);
  const StepResult& inner = f.runner.state().finished_steps.front();
  EXPECT_EQ(inner.reason, TerminationReason::timeout);
  EXPECT_GT(inner.final_error, 0.7);  // about 15 cm done of 100
  for_each_wheel(f.runner.state().motors, [](auto, const MotorState& m) { EXPECT_EQ(m.target_rad_s, 0.0); });
}

TEST(Steps, TimeoutPassesThroughAFinishedStep) {
  MissionFixture f(mecanum_robot());
  const StepResult r = f.run(timeout(drive_forward({.cm = 10}), 5.0));
  EXPECT_EQ(r.reason, TerminationReason::distance_reached);
}

TEST(Steps, LinkLossEndsTheMissionAndCoastsTheMotors) {
  MissionFixture f(mecanum_robot());
  f.runner.start(seq({drive_forward({.cm = 50}), turn_left({.degrees = 90})}));
  for (int i = 0; i < 80; ++i) {
    f.platform.advance(kTick);
    (void)f.runner.tick();
  }
  f.platform.link_up = false;
  f.platform.advance(kTick);
  EXPECT_EQ(f.runner.tick(), RunState::failed);
  const std::vector<StepResult>& all = f.runner.state().finished_steps;
  ASSERT_EQ(all.size(), 2U);
  EXPECT_EQ(all[0].reason, TerminationReason::link_lost);
  EXPECT_EQ(all[1].reason, TerminationReason::link_lost);
  EXPECT_NE(all[1].message.find("link to the firmware lost"), std::string::npos);
  for (const MecanumWheel wheel : WheelsOf<MecanumWheel>::kAll) {
    EXPECT_EQ(f.platform.last_command(wheel), MotorCommand::coast()) << to_string(wheel);
  }
}

TEST(Steps, AbortEndsTheMissionCancelledAndBrakesEveryMotor) {
  MissionFixture f(mecanum_robot());
  f.runner.start(seq({drive_forward({.cm = 50}), turn_left({.degrees = 90})}));
  for (int i = 0; i < 30; ++i) {
    f.platform.advance(kTick);
    (void)f.runner.tick();
  }
  f.runner.abort("stopped by the user");
  f.platform.advance(kTick);
  EXPECT_EQ(f.runner.tick(), RunState::failed);
  const std::vector<StepResult>& all = f.runner.state().finished_steps;
  ASSERT_EQ(all.size(), 2U);
  EXPECT_EQ(all[0].reason, TerminationReason::cancelled);
  EXPECT_EQ(all[1].message, "stopped by the user");
  // The brake holds on the ticks after, where a finished mission would command zero speed.
  f.platform.advance(kTick);
  (void)f.runner.tick();
  for (const MecanumWheel wheel : WheelsOf<MecanumWheel>::kAll) {
    EXPECT_EQ(f.platform.last_command(wheel), MotorCommand::brake()) << to_string(wheel);
  }
}

TEST(Steps, MotionStepsNeedAGoalOrACondition) {
  EXPECT_THROW((void)drive_forward({}), std::invalid_argument);
  EXPECT_THROW((void)turn_left({.degrees = -10}), std::invalid_argument);
  EXPECT_THROW((void)strafe_left({.cm = 10, .speed = 1.5}), std::invalid_argument);
  EXPECT_THROW((void)timeout(wait_seconds(1), 0.0), std::invalid_argument);
  EXPECT_THROW((void)seq({}), std::invalid_argument);
}

TEST(Steps, GeneratedNamesDescribeTheStep) {
  EXPECT_EQ(drive_forward({.cm = 50, .speed = 0.5}).name(), "drive_forward(cm=50, speed=0.5)");
  EXPECT_EQ(turn_left({.degrees = 90}).name(), "turn_left(degrees=90)");
  EXPECT_EQ(drive_angle(45, {.until = after_seconds(2)}).name(),
            "drive_angle(45 deg, until=after_seconds(2))");
  EXPECT_EQ(drive_angle(-30, {.cm = 20}).name(), "drive_angle(-30 deg, cm=20)");
  EXPECT_EQ(strafe_right({.cm = 10, .name = "to the wall"}).name(), "to the wall");
}

}  // namespace
}  // namespace hil::stack
