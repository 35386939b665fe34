// The inverse and forward formulas of docs/motion-stack.md as numeric tables, for both
// drivetrains, plus the wheel sign patterns and its debugging heuristics.

#include "hil/stack/kinematics.hpp"

#include <gtest/gtest.h>

#include <array>
#include <stdexcept>
#include <variant>

namespace hil::stack {
namespace {

// Closed-form arithmetic on small numbers: only double rounding separates expected and actual.
constexpr double kExact = 1e-12;

Geometry mecanum_geometry() { return {Drivetrain::mecanum, 0.05, 0.2, 0.3}; }  // L = 0.25 m
Geometry differential_geometry() { return {Drivetrain::differential, 0.05, 0.3, 0.0}; }

MecanumWheels<double> mecanum_wheels(double front_left, double front_right, double back_left,
                                     double back_right) {
  MecanumWheels<double> w;
  w[MecanumWheel::front_left] = front_left;
  w[MecanumWheel::front_right] = front_right;
  w[MecanumWheel::back_left] = back_left;
  w[MecanumWheel::back_right] = back_right;
  return w;
}

DifferentialWheels<double> differential_wheels(double left, double right) {
  DifferentialWheels<double> w;
  w[DifferentialWheel::left] = left;
  w[DifferentialWheel::right] = right;
  return w;
}

struct InverseRow {
  ChassisVelocity chassis;
  Wheels<double> wheels_rad_s;
};

void expect_wheels(const Wheels<double>& actual, const Wheels<double>& expected) {
  ASSERT_EQ(drivetrain_of(actual), drivetrain_of(expected));
  for_each_wheel(expected, [&](auto wheel, double expected_rad_s) {
    EXPECT_NEAR(at(actual, wheel), expected_rad_s, kExact) << "wheel " << to_string(wheel);
  });
}

void expect_chassis(const ChassisVelocity& actual, const ChassisVelocity& expected) {
  EXPECT_NEAR(actual.vx_m_s, expected.vx_m_s, kExact);
  EXPECT_NEAR(actual.vy_m_s, expected.vy_m_s, kExact);
  EXPECT_NEAR(actual.wz_rad_s, expected.wz_rad_s, kExact);
}

// mecanum_wheels(front-left, front-right, back-left, back-right); r = 0.05 m, L = 0.25 m.
const std::array<InverseRow, 5> kMecanumTable{{
    {{0.1, 0.0, 0.0}, mecanum_wheels(2.0, 2.0, 2.0, 2.0)},
    {{0.0, 0.1, 0.0}, mecanum_wheels(2.0, -2.0, -2.0, 2.0)},
    {{0.0, 0.0, 1.0}, mecanum_wheels(-5.0, 5.0, -5.0, 5.0)},
    {{0.1, 0.05, 0.2}, mecanum_wheels(2.0, 2.0, 0.0, 4.0)},
    {{-0.05, 0.1, -0.4}, mecanum_wheels(3.0, -5.0, -1.0, -1.0)},
}};

// differential_wheels(left, right); r = 0.05 m, wheelbase 0.3 m.
const std::array<InverseRow, 4> kDifferentialTable{{
    {{0.1, 0.0, 0.0}, differential_wheels(2.0, 2.0)},
    {{0.0, 0.0, 1.0}, differential_wheels(-3.0, 3.0)},
    {{0.2, 0.0, 0.5}, differential_wheels(2.5, 5.5)},
    {{-0.1, 0.0, -2.0}, differential_wheels(4.0, -8.0)},
}};

TEST(MecanumKinematics, InverseMatchesSeedTable) {
  const Kinematics k(mecanum_geometry());
  for (const InverseRow& row : kMecanumTable) expect_wheels(k.inverse(row.chassis), row.wheels_rad_s);
}

TEST(MecanumKinematics, ForwardMatchesSeedTable) {
  const Kinematics k(mecanum_geometry());
  for (const InverseRow& row : kMecanumTable) expect_chassis(k.forward(row.wheels_rad_s), row.chassis);
}

TEST(DifferentialKinematics, InverseMatchesSeedTable) {
  const Kinematics k(differential_geometry());
  for (const InverseRow& row : kDifferentialTable) {
    expect_wheels(k.inverse(row.chassis), row.wheels_rad_s);
  }
}

TEST(DifferentialKinematics, ForwardMatchesSeedTableAndHasNoLateralMotion) {
  const Kinematics k(differential_geometry());
  for (const InverseRow& row : kDifferentialTable) {
    expect_chassis(k.forward(row.wheels_rad_s), row.chassis);
  }
}

TEST(Kinematics, InverseThenForwardIsIdentity) {
  const Kinematics mecanum(mecanum_geometry());
  const Kinematics differential(differential_geometry());
  for (double vx : {-0.3, 0.0, 0.17}) {
    for (double vy : {-0.2, 0.0, 0.11}) {
      for (double wz : {-1.5, 0.0, 0.7}) {
        expect_chassis(mecanum.forward(mecanum.inverse({vx, vy, wz})), {vx, vy, wz});
        // No lateral degree of freedom: vy is dropped, vx and wz survive.
        expect_chassis(differential.forward(differential.inverse({vx, vy, wz})), {vx, 0.0, wz});
      }
    }
  }
}

struct SignRow {
  const char* motion;
  ChassisVelocity chassis;
  MecanumWheels<double> signs;
};

int sign_of(double value) {
  constexpr double kZero = 1e-12;  // exact cancellation in the formulas, up to rounding
  return value > kZero ? 1 : (value < -kZero ? -1 : 0);
}

TEST(MecanumKinematics, WheelSignPatterns) {
  const std::array<SignRow, 8> rows{{
      {"forward", {0.1, 0, 0}, mecanum_wheels(1, 1, 1, 1)},
      {"backward", {-0.1, 0, 0}, mecanum_wheels(-1, -1, -1, -1)},
      {"strafe right", {0, 0.1, 0}, mecanum_wheels(1, -1, -1, 1)},
      {"strafe left", {0, -0.1, 0}, mecanum_wheels(-1, 1, 1, -1)},
      {"turn left (CCW)", {0, 0, 1.0}, mecanum_wheels(-1, 1, -1, 1)},
      {"turn right (CW)", {0, 0, -1.0}, mecanum_wheels(1, -1, 1, -1)},
      {"diagonal forward-right", {0.1, 0.1, 0}, mecanum_wheels(1, 0, 0, 1)},
      {"diagonal forward-left", {0.1, -0.1, 0}, mecanum_wheels(0, 1, 1, 0)},
  }};
  const Kinematics k(mecanum_geometry());
  for (const SignRow& row : rows) {
    const Wheels<double> w = k.inverse(row.chassis);
    row.signs.for_each([&](MecanumWheel wheel, double sign) {
      EXPECT_EQ(sign_of(at(w, wheel)), sign) << row.motion << ", wheel " << to_string(wheel);
    });
  }
}

// What the robot really does when the stack's geometry differs from the robot's.
ChassisVelocity actual_motion(const Geometry& configured, const Geometry& real,
                              const ChassisVelocity& command) {
  return Kinematics(real).forward(Kinematics(configured).inverse(command));
}

TEST(KinematicsHeuristics, WrongWheelRadiusScalesDistanceAndAngle) {
  for (Geometry real : {mecanum_geometry(), differential_geometry()}) {
    Geometry configured = real;
    configured.wheel_radius_m *= 1.1;  // 10 % too large in the robot file
    const double ratio = 1.0 / 1.1;
    EXPECT_NEAR(actual_motion(configured, real, {0.2, 0, 0}).vx_m_s, 0.2 * ratio, kExact);
    EXPECT_NEAR(actual_motion(configured, real, {0, 0, 1.0}).wz_rad_s, 1.0 * ratio, kExact);
  }
}

TEST(KinematicsHeuristics, WrongWheelbaseOrTrackWidthScalesOnlyTurns) {
  Geometry real_diff = differential_geometry();
  Geometry wrong_diff = real_diff;
  wrong_diff.wheelbase_m *= 1.2;
  EXPECT_NEAR(actual_motion(wrong_diff, real_diff, {0.2, 0, 0}).vx_m_s, 0.2, kExact);
  EXPECT_NEAR(actual_motion(wrong_diff, real_diff, {0, 0, 1.0}).wz_rad_s, 1.2, kExact);

  const Geometry real_mec = mecanum_geometry();
  Geometry wrong_mec = real_mec;
  wrong_mec.track_width_m = 0.4;  // L 0.25 -> 0.30
  const ChassisVelocity straight = actual_motion(wrong_mec, real_mec, {0.2, 0.1, 0});
  EXPECT_NEAR(straight.vx_m_s, 0.2, kExact);
  EXPECT_NEAR(straight.vy_m_s, 0.1, kExact);
  EXPECT_NEAR(straight.wz_rad_s, 0.0, kExact);
  EXPECT_NEAR(actual_motion(wrong_mec, real_mec, {0, 0, 1.0}).wz_rad_s, 0.30 / 0.25, kExact);
}

TEST(Kinematics, DesaturationScalesAllWheelsByOneFactor) {
  const Kinematics k(mecanum_geometry());
  const Wheels<double> raw = k.inverse({0.2, 0.1, 0.4});  // {4, 4, 0, 8}: 8 rad/s is too fast
  const Wheels<double> limited = desaturate(raw, 4.0);
  // back-right, the fastest, at the limit, and every wheel by the same factor
  expect_wheels(limited, mecanum_wheels(2.0, 2.0, 0.0, 4.0));
  // The chassis direction is kept: same motion at half the speed.
  const ChassisVelocity slowed = k.forward(limited);
  expect_chassis(slowed, {0.1, 0.05, 0.2});
  // Already within limits: untouched.
  EXPECT_EQ(desaturate(raw, 8.0), raw);
}

TEST(Kinematics, SpeedModeDrivesDominantWheelAtFullPwm) {
  // 12.5 % on back-left rounds away from zero
  expect_wheels(speed_mode_pwm_percent(mecanum_wheels(2.0, -1.0, 0.5, 4.0)),
                mecanum_wheels(50.0, -25.0, 13.0, 100.0));
  expect_wheels(speed_mode_pwm_percent(differential_wheels(-3.0, -1.5)),
                differential_wheels(-100.0, -50.0));
  const Wheels<double> stopped = mecanum_wheels(0.0, 0.0, 0.0, 0.0);
  EXPECT_EQ(speed_mode_pwm_percent(stopped), stopped);
}

TEST(Kinematics, ForwardRefusesTheOtherDrivetrainsWheels) {
  EXPECT_THROW((void)Kinematics(mecanum_geometry()).forward(differential_wheels(1.0, 1.0)),
               std::invalid_argument);
  EXPECT_THROW(
      (void)Kinematics(differential_geometry()).forward(mecanum_wheels(1.0, 1.0, 1.0, 1.0)),
      std::invalid_argument);
}

TEST(Kinematics, RejectsNonPositiveGeometry) {
  EXPECT_THROW(Kinematics({Drivetrain::mecanum, 0.0, 0.2, 0.3}), std::invalid_argument);
  EXPECT_THROW(Kinematics({Drivetrain::mecanum, 0.05, 0.2, 0.0}), std::invalid_argument);
  EXPECT_THROW(Kinematics({Drivetrain::differential, 0.05, -0.1, 0.0}), std::invalid_argument);
}

}  // namespace
}  // namespace hil::stack
