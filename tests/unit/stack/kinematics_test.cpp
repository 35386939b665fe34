// The inverse and forward formulas of docs/motion-stack.md as numeric tables, for both
// drivetrains, plus the wheel sign patterns and its debugging heuristics.

#include "hil/stack/kinematics.hpp"

#include <gtest/gtest.h>

#include <array>
#include <stdexcept>

namespace hil::stack {
namespace {

// Closed-form arithmetic on small numbers: only double rounding separates expected and actual.
constexpr double kExact = 1e-12;

Geometry mecanum_geometry() { return {Drivetrain::mecanum, 0.05, 0.2, 0.3}; }  // L = 0.25 m
Geometry differential_geometry() { return {Drivetrain::differential, 0.05, 0.3, 0.0}; }

struct InverseRow {
  ChassisVelocity chassis;
  std::array<double, 4> wheels_rad_s;
};

void expect_wheels(const WheelVector& actual, const std::array<double, 4>& expected,
                   Eigen::Index count) {
  ASSERT_EQ(actual.size(), count);
  for (Eigen::Index i = 0; i < count; ++i) {
    EXPECT_NEAR(actual(i), expected[static_cast<std::size_t>(i)], kExact) << "wheel " << i;
  }
}

void expect_chassis(const ChassisVelocity& actual, const ChassisVelocity& expected) {
  EXPECT_NEAR(actual.vx_m_s, expected.vx_m_s, kExact);
  EXPECT_NEAR(actual.vy_m_s, expected.vy_m_s, kExact);
  EXPECT_NEAR(actual.wz_rad_s, expected.wz_rad_s, kExact);
}

// Wheel order front-left, front-right, back-left, back-right; r = 0.05 m, L = 0.25 m.
const std::array<InverseRow, 5> kMecanumTable{{
    {{0.1, 0.0, 0.0}, {2.0, 2.0, 2.0, 2.0}},
    {{0.0, 0.1, 0.0}, {2.0, -2.0, -2.0, 2.0}},
    {{0.0, 0.0, 1.0}, {-5.0, 5.0, -5.0, 5.0}},
    {{0.1, 0.05, 0.2}, {2.0, 2.0, 0.0, 4.0}},
    {{-0.05, 0.1, -0.4}, {3.0, -5.0, -1.0, -1.0}},
}};

// Wheel order left, right; r = 0.05 m, wheelbase 0.3 m.
const std::array<InverseRow, 4> kDifferentialTable{{
    {{0.1, 0.0, 0.0}, {2.0, 2.0}},
    {{0.0, 0.0, 1.0}, {-3.0, 3.0}},
    {{0.2, 0.0, 0.5}, {2.5, 5.5}},
    {{-0.1, 0.0, -2.0}, {4.0, -8.0}},
}};

TEST(MecanumKinematics, InverseMatchesSeedTable) {
  const Kinematics k(mecanum_geometry());
  for (const InverseRow& row : kMecanumTable) expect_wheels(k.inverse(row.chassis), row.wheels_rad_s, 4);
}

TEST(MecanumKinematics, ForwardMatchesSeedTable) {
  const Kinematics k(mecanum_geometry());
  for (const InverseRow& row : kMecanumTable) {
    WheelVector w(4);
    w << row.wheels_rad_s[0], row.wheels_rad_s[1], row.wheels_rad_s[2], row.wheels_rad_s[3];
    expect_chassis(k.forward(w), row.chassis);
  }
}

TEST(DifferentialKinematics, InverseMatchesSeedTable) {
  const Kinematics k(differential_geometry());
  for (const InverseRow& row : kDifferentialTable) {
    expect_wheels(k.inverse(row.chassis), row.wheels_rad_s, 2);
  }
}

TEST(DifferentialKinematics, ForwardMatchesSeedTableAndHasNoLateralMotion) {
  const Kinematics k(differential_geometry());
  for (const InverseRow& row : kDifferentialTable) {
    WheelVector w(2);
    w << row.wheels_rad_s[0], row.wheels_rad_s[1];
    expect_chassis(k.forward(w), row.chassis);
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
  std::array<int, 4> signs;  // front-left, front-right, back-left, back-right
};

int sign_of(double value) {
  constexpr double kZero = 1e-12;  // exact cancellation in the formulas, up to rounding
  return value > kZero ? 1 : (value < -kZero ? -1 : 0);
}

TEST(MecanumKinematics, WheelSignPatterns) {
  const std::array<SignRow, 8> rows{{
      {"forward", {0.1, 0, 0}, {1, 1, 1, 1}},
      {"backward", {-0.1, 0, 0}, {-1, -1, -1, -1}},
      {"strafe right", {0, 0.1, 0}, {1, -1, -1, 1}},
      {"strafe left", {0, -0.1, 0}, {-1, 1, 1, -1}},
      {"turn left (CCW)", {0, 0, 1.0}, {-1, 1, -1, 1}},
      {"turn right (CW)", {0, 0, -1.0}, {1, -1, 1, -1}},
      {"diagonal forward-right", {0.1, 0.1, 0}, {1, 0, 0, 1}},
      {"diagonal forward-left", {0.1, -0.1, 0}, {0, 1, 1, 0}},
  }};
  const Kinematics k(mecanum_geometry());
  for (const SignRow& row : rows) {
    const WheelVector w = k.inverse(row.chassis);
    for (Eigen::Index i = 0; i < 4; ++i) {
      EXPECT_EQ(sign_of(w(i)), row.signs[static_cast<std::size_t>(i)])
          << row.motion << ", wheel " << i;
    }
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
  const WheelVector raw = k.inverse({0.2, 0.1, 0.4});  // {4, 4, 0, 8}: 8 rad/s is too fast
  const WheelVector limited = desaturate(raw, 4.0);
  EXPECT_NEAR(limited.cwiseAbs().maxCoeff(), 4.0, kExact);
  for (Eigen::Index i = 0; i < 4; ++i) EXPECT_NEAR(limited(i), raw(i) * 0.5, kExact);
  // The chassis direction is kept: same motion at half the speed.
  const ChassisVelocity slowed = k.forward(limited);
  expect_chassis(slowed, {0.1, 0.05, 0.2});
  // Already within limits: untouched.
  EXPECT_EQ(desaturate(raw, 8.0), raw);
}

TEST(Kinematics, SpeedModeDrivesDominantWheelAtFullPwm) {
  WheelVector w(4);
  w << 2.0, -1.0, 0.5, 4.0;
  const WheelVector pwm = speed_mode_pwm_percent(w);
  EXPECT_DOUBLE_EQ(pwm(3), 100.0);
  EXPECT_DOUBLE_EQ(pwm(0), 50.0);
  EXPECT_DOUBLE_EQ(pwm(1), -25.0);
  EXPECT_DOUBLE_EQ(pwm(2), 13.0);  // 12.5 rounds away from zero
  WheelVector reverse(2);
  reverse << -3.0, -1.5;
  EXPECT_DOUBLE_EQ(speed_mode_pwm_percent(reverse)(0), -100.0);
  EXPECT_DOUBLE_EQ(speed_mode_pwm_percent(reverse)(1), -50.0);
  EXPECT_EQ(speed_mode_pwm_percent(WheelVector::Zero(4)), WheelVector::Zero(4));
}

TEST(Kinematics, RejectsNonPositiveGeometry) {
  EXPECT_THROW(Kinematics({Drivetrain::mecanum, 0.0, 0.2, 0.3}), std::invalid_argument);
  EXPECT_THROW(Kinematics({Drivetrain::mecanum, 0.05, 0.2, 0.0}), std::invalid_argument);
  EXPECT_THROW(Kinematics({Drivetrain::differential, 0.05, -0.1, 0.0}), std::invalid_argument);
}

}  // namespace
}  // namespace hil::stack
