// Median and p99 as the perf report states them: nearest rank, so a figure is always a value
// that was measured.
#include <gtest/gtest.h>

#include "hil/bench/perf/spread.hpp"

namespace {

using hil::bench::perf::spread_of;

TEST(Spread, NearestRankOfAHundredSamples) {
  std::vector<double> samples;
  for (int i = 100; i >= 1; --i) samples.push_back(i);  // unsorted on purpose
  const auto spread = spread_of(samples);
  EXPECT_EQ(spread.count, 100U);
  EXPECT_EQ(spread.median, 50.0);
  EXPECT_EQ(spread.p99, 99.0);
  EXPECT_EQ(spread.max, 100.0);
}

TEST(Spread, OneOutlierInAHundredDoesNotMoveP99ButTwoDo) {
  std::vector<double> samples(98, 1.0);
  samples.push_back(1.0);
  samples.push_back(50.0);
  EXPECT_EQ(spread_of(samples).p99, 1.0);
  samples[0] = 50.0;
  EXPECT_EQ(spread_of(samples).p99, 50.0);
}

TEST(Spread, NothingMeasuredIsCountZero) {
  const auto spread = spread_of({});
  EXPECT_EQ(spread.count, 0U);
  EXPECT_EQ(spread.median, 0.0);
}

}  // namespace
