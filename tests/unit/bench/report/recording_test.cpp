#include "hil/bench/trace/recording.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace hil::bench::trace {
namespace {

constexpr std::uint64_t kPeriodUs = 10'000;

// A recording of a robot standing 0.5 s, then driving at 0.2 m/s, over 2 s sampled every 10 ms.
Trace ramp(double offset_m = 0.0, std::int64_t shift_us = 0, std::size_t count = 201) {
  Trace trace;
  trace.header.scenario = "recordings/ramp";
  trace.header.sample_period_us = kPeriodUs;
  trace.header.wheel_names = {"left", "right"};
  for (std::size_t i = 0; i < count; ++i) {
    Sample sample;
    sample.time_us = i * kPeriodUs;
    const double t_s = (static_cast<double>(sample.time_us) + static_cast<double>(shift_us)) * 1e-6;
    sample.truth_world.x_m = 0.2 * std::max(0.0, t_s - 0.5) + offset_m;
    sample.wheel_speed_rad_s = {5.0, 5.0};
    trace.samples.push_back(sample);
  }
  return trace;
}

ComparisonSpec band_on_x(double tolerance_m, std::uint64_t shift_us = 0) {
  return {{{"truth_x_m", tolerance_m}}, shift_us};
}

TEST(Recording, IdenticalRunPasses) {
  const auto outcome = compare_to_recording(ramp(), ramp(), band_on_x(0.0));
  ASSERT_TRUE(outcome.ok()) << outcome.error().message;
  EXPECT_FALSE(outcome->first_violation.has_value());
  EXPECT_EQ(outcome->samples_compared, 201U);
}

// A 1 cm band; runs offset by 0.99 cm and 1.01 cm sit 0.1 mm inside and outside it, far more
// than the rounding of the doubles involved (about 1e-16 m).
TEST(Recording, InsideTheBandPassesOnBothSides) {
  for (const double offset : {0.0099, -0.0099}) {
    const auto outcome = compare_to_recording(ramp(offset), ramp(), band_on_x(0.01));
    ASSERT_TRUE(outcome.ok());
    EXPECT_FALSE(outcome->first_violation.has_value()) << offset;
  }
}

TEST(Recording, JustOutsideTheBandFailsOnBothSides) {
  const auto above = compare_to_recording(ramp(0.0101), ramp(), band_on_x(0.01));
  ASSERT_TRUE(above.ok());
  ASSERT_TRUE(above->first_violation.has_value());
  const BandViolation& violation = *above->first_violation;
  EXPECT_EQ(violation.time_us, 0U);
  EXPECT_EQ(violation.signal, "truth_x_m");
  EXPECT_DOUBLE_EQ(violation.value, 0.0101);
  EXPECT_DOUBLE_EQ(violation.lower, -0.01);
  EXPECT_DOUBLE_EQ(violation.upper, 0.01);
  EXPECT_EQ(describe(violation),
            "at t=0.000000 s truth_x_m = 0.0101 is above the band [-0.01, 0.01] of the recording");

  const auto below = compare_to_recording(ramp(-0.0101), ramp(), band_on_x(0.01));
  ASSERT_TRUE(below.ok());
  ASSERT_TRUE(below->first_violation.has_value());
  EXPECT_NE(describe(*below->first_violation).find("is below the band"), std::string::npos);
}

TEST(Recording, ReportsTheFirstViolationInTime) {
  Trace run = ramp();
  run.samples.at(150).truth_world.x_m += 0.05;
  run.samples.at(120).wheel_speed_rad_s.at(1) = 5.2;
  ComparisonSpec spec{{{"truth_x_m", 0.01}, {"wheel_right_speed_rad_s", 0.1}}, 0};
  const auto outcome = compare_to_recording(run, ramp(), spec);
  ASSERT_TRUE(outcome.ok());
  ASSERT_TRUE(outcome->first_violation.has_value());
  EXPECT_EQ(outcome->first_violation->time_us, 1'200'000U);
  EXPECT_EQ(outcome->first_violation->signal, "wheel_right_speed_rad_s");
  EXPECT_EQ(outcome->samples_compared, 121U);
}

// The run is 30 ms late: on the 0.2 m/s ramp that is 6 mm, outside a 1 mm band unless the
// time shift tolerance covers the 30 ms.
TEST(Recording, TimeShiftToleranceAcceptsALateRunOnlyWithinIt) {
  const Trace late = ramp(0.0, -30'000);
  const auto covered = compare_to_recording(late, ramp(), band_on_x(0.001, 35'000));
  ASSERT_TRUE(covered.ok());
  EXPECT_FALSE(covered->first_violation.has_value());
  const auto too_small = compare_to_recording(late, ramp(), band_on_x(0.001, 20'000));
  ASSERT_TRUE(too_small.ok());
  EXPECT_TRUE(too_small->first_violation.has_value());
}

TEST(Recording, ARunOfTheWrongLengthFailsOnDuration) {
  const auto short_run = compare_to_recording(ramp(0.0, 0, 150), ramp(), band_on_x(0.01, 20'000));
  ASSERT_TRUE(short_run.ok());
  ASSERT_TRUE(short_run->first_violation.has_value());
  EXPECT_EQ(short_run->first_violation->signal, kDurationSignal);
  EXPECT_DOUBLE_EQ(short_run->first_violation->value, 1.49);
  EXPECT_DOUBLE_EQ(short_run->first_violation->lower, 2.0 - 0.03);

  const auto long_run = compare_to_recording(ramp(0.0, 0, 260), ramp(), band_on_x(0.01, 20'000));
  ASSERT_TRUE(long_run.ok());
  ASSERT_TRUE(long_run->first_violation.has_value());
  EXPECT_EQ(long_run->first_violation->signal, kDurationSignal);
  // Within the time shift tolerance plus one period the length matches.
  const auto close = compare_to_recording(ramp(0.0, 0, 199), ramp(), band_on_x(0.01, 20'000));
  ASSERT_TRUE(close.ok());
  EXPECT_FALSE(close->first_violation.has_value());
  // Exactly on the band's edge is inside (0.84 s against 0.87 s with 20 ms + one 10 ms period:
  // 0.87 - 0.84 exceeds 0.03 in floating point, so the rule is judged in microseconds).
  const auto on_edge = compare_to_recording(ramp(0.0, 0, 85), ramp(0.0, 0, 88), band_on_x(0.01, 20'000));
  ASSERT_TRUE(on_edge.ok());
  EXPECT_FALSE(on_edge->first_violation.has_value());
}

TEST(Recording, BadSpecsAreErrorsThatSayWhy) {
  const auto unknown = compare_to_recording(ramp(), ramp(), {{{"truth_z_m", 0.1}}, 0});
  ASSERT_FALSE(unknown.ok());
  EXPECT_EQ(unknown.error().code, ErrorCode::kBadComparison);
  EXPECT_NE(unknown.error().message.find("'truth_z_m': no such column"), std::string::npos);
  EXPECT_FALSE(compare_to_recording(ramp(), ramp(), band_on_x(-0.1)).ok());
  EXPECT_FALSE(compare_to_recording(ramp(), ramp(), band_on_x(std::nan(""))).ok());
  EXPECT_FALSE(compare_to_recording(ramp(), ramp(), {{{"t_s", 0.1}}, 0}).ok());
  EXPECT_FALSE(compare_to_recording(ramp(), ramp(0.0, 0, 0), band_on_x(0.1)).ok());
}

}  // namespace
}  // namespace hil::bench::trace
