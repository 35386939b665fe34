// The feedback blocks: the motion PID (clamps, dead-band, filtered derivative) and the drive
// layer's axis controllers with the feed-forward + PID structure of docs/motion-stack.md.

#include <gtest/gtest.h>

#include "hil/stack/drive.hpp"
#include "hil/stack/pid.hpp"

namespace hil::stack {
namespace {

constexpr double kExact = 1e-12;

TEST(Pid, ProportionalIntegralAndClamps) {
  Pid pid({1.0, 2.0, 0.0, 0.05, 0.0, 0.3, 10.0});
  EXPECT_NEAR(pid.update(1.0, 0.01), 1.0 + 2.0 * 0.01, kExact);
  for (int i = 0; i < 100; ++i) (void)pid.update(1.0, 0.01);
  EXPECT_NEAR(pid.update(1.0, 0.01), 1.0 + 2.0 * 0.05, kExact);  // integral clamped at 0.05
  Pid limited({100.0, 0.0, 0.0, 10.0, 0.0, 0.3, 10.0});
  EXPECT_EQ(limited.update(1.0, 0.01), 10.0);
  EXPECT_EQ(limited.update(-1.0, 0.01), -10.0);
}

TEST(Pid, IntegralDeadBandIgnoresTinyErrors) {
  Pid pid({0.0, 1.0, 0.0, 10.0, 0.01, 0.3, 10.0});
  for (int i = 0; i < 100; ++i) EXPECT_EQ(pid.update(0.005, 0.01), 0.0);
  EXPECT_GT(pid.update(0.02, 0.01), 0.0);
}

TEST(Pid, DerivativeIsLowPassFiltered) {
  Pid pid({0.0, 0.0, 1.0, 10.0, 0.01, 0.3, 100.0});
  (void)pid.update(0.0, 0.01);
  // Error steps by 0.1 in 10 ms: raw derivative 10, filtered 0.3 * 10 on the first sample.
  EXPECT_NEAR(pid.update(0.1, 0.01), 3.0, 1e-9);
  EXPECT_NEAR(pid.update(0.1, 0.01), 3.0 * 0.7, 1e-9);
}

TEST(AxisController, DefaultsPassTheReferenceThrough) {
  AxisController axis(AxisGains{});
  EXPECT_EQ(axis.update(0.15, 0.0, 0.01), 0.15);
  EXPECT_EQ(axis.update(0.15, 0.4, 0.01), 0.15);
}

TEST(AxisController, FeedForwardPlusProportionalPlusIntegral) {
  AxisGains gains;
  gains.ks = 0.02;
  gains.kv = 1.1;
  gains.kp = 0.5;
  gains.ki = 2.0;
  AxisController axis(gains);
  // u = kS sign(ref) + kV ref + kp e + ki e dt, with e = 0.1.
  EXPECT_NEAR(axis.update(0.2, 0.1, 0.01), 0.02 + 0.22 + 0.05 + 2.0 * 0.001, kExact);
  AxisController reverse(gains);
  EXPECT_NEAR(reverse.update(-0.2, -0.2, 0.01), -0.02 - 0.22, kExact);
}

TEST(AxisController, DerivativeActsOnTheMeasurementNotTheSetpoint) {
  AxisGains gains;
  gains.kv = 0.0;
  gains.kd = 1.0;
  gains.derivative_alpha = 1.0;
  AxisController axis(gains);
  (void)axis.update(0.0, 0.0, 0.01);
  EXPECT_EQ(axis.update(1.0, 0.0, 0.01), 0.0);  // setpoint step: no derivative kick
  EXPECT_NEAR(axis.update(1.0, 0.01, 0.01), -1.0, 1e-9);  // measurement rising 1 m/s^2
}

TEST(Drive, AxesAreIndependent) {
  std::array<AxisGains, 3> gains{};
  gains[2].kp = 1.0;  // only wz corrects
  Drive drive(gains);
  const ChassisVelocity out = drive.update({0.1, 0.2, 0.5}, {0.0, 0.0, 0.3}, 0.01);
  EXPECT_NEAR(out.vx_m_s, 0.1, kExact);
  EXPECT_NEAR(out.vy_m_s, 0.2, kExact);
  EXPECT_NEAR(out.wz_rad_s, 0.5 + 0.2, kExact);
}

}  // namespace
}  // namespace hil::stack
