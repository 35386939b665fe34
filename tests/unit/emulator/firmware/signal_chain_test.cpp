// The BEMF signal chain and the velocity PID in isolation: the numbers of
// docs/firmware-reference.md.
#include <gtest/gtest.h>

#include "hil/emulator/firmware/bemf_filter.hpp"
#include "hil/emulator/firmware/velocity_pid.hpp"

namespace hil::emulator::firmware {
namespace {

TEST(BemfFilter, MedianOfThreeThenIirWithAlphaPointTwo) {
  BemfFilter filter;
  ASSERT_TRUE(filter.accept({1000, -3000, 1010}));  // median 1000, the outlier is ignored
  EXPECT_FLOAT_EQ(filter.filtered_counts(), 200.0F);  // 0.8 * 0 + 0.2 * 1000
  ASSERT_TRUE(filter.accept({990, 1000, 1020}));
  EXPECT_FLOAT_EQ(filter.filtered_counts(), 360.0F);  // 0.8 * 200 + 0.2 * 1000
}

TEST(BemfFilter, GuardKeepsThePreviousValue) {
  BemfFilter filter;
  for (int i = 0; i < 60; ++i) {
    ASSERT_TRUE(filter.accept({1900, 1900, 1900}));
  }
  const float before = filter.filtered_counts();
  EXPECT_FALSE(filter.accept({4000, 4000, 4000}));  // 0.8 * ~1900 + 800 > 2000
  EXPECT_FLOAT_EQ(filter.filtered_counts(), before);
}

TEST(BemfFilter, OffsetThenDeadZone) {
  BemfFilter filter;
  for (int i = 0; i < 100; ++i) {
    ASSERT_TRUE(filter.accept({80, 80, 80}));
  }
  EXPECT_EQ(filter.corrected_counts(30), 50);
  EXPECT_EQ(filter.corrected_counts(55), 0);   // 25 left: inside the dead-zone
  EXPECT_EQ(filter.corrected_counts(54), 26);  // 26 left: outside
}

TEST(VelocityPid, DefaultGainsAndDtFallback) {
  VelocityPid pid;
  const PidGains gains;
  const PidLimits limits;
  EXPECT_FLOAT_EQ(gains.kp, 1.22F);
  EXPECT_FLOAT_EQ(gains.ki_per_s, 9.0F);
  EXPECT_FLOAT_EQ(gains.kd_s, 0.0F);
  // dt 0 (first call) and dt above 0.1 s fall back to 5 ms: integral grows by 9 * 100 * 0.005.
  EXPECT_FLOAT_EQ(pid.update(100.0F, 0.0F, gains, limits), 122.0F);
  EXPECT_FLOAT_EQ(pid.integral_counts(), 4.5F);
  pid.update(100.0F, 0.5F, gains, limits);
  EXPECT_FLOAT_EQ(pid.integral_counts(), 9.0F);
  pid.update(100.0F, 0.00125F, gains, limits);  // a measured dt inside (0, 0.1] is used
  EXPECT_FLOAT_EQ(pid.integral_counts(), 10.125F);
}

TEST(VelocityPid, BackCalculationBleedsTheIntegralWhileSaturated) {
  VelocityPid pid;
  const PidGains gains;
  const PidLimits limits{399.0F, 399.0F};
  // A 1000-count error saturates P alone (1220 > 399). With Tt = Kp / (2 Ki) the integral
  // settles where Ki e = (u - 399) / Tt: I = 399 - Kp e / 2 = -211, instead of winding up to
  // +399. One second is 15 tracking time constants: converged to well under one count.
  for (int i = 0; i < 800; ++i) {
    EXPECT_FLOAT_EQ(pid.update(1000.0F, 0.00125F, gains, limits), 399.0F);
  }
  EXPECT_NEAR(pid.integral_counts(), 399.0F - 1.22F * 1000.0F / 2.0F, 1.0F);
}

}  // namespace
}  // namespace hil::emulator::firmware
