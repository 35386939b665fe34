// When a real-time run is inconclusive: a tick that started more than three control periods
// after it was due; the verdict names how many, the worst and the first.
#include "hil/bench/session/tick_lateness.hpp"

#include <gtest/gtest.h>

namespace hil::bench::session {
namespace {

constexpr std::uint64_t kPeriodUs = 10'000;

TEST(TickLateness, TheBoundIsThreeControlPeriods) {
  EXPECT_EQ(TickLateness(kPeriodUs).bound_us(), 30'000U);
  EXPECT_EQ(TickLateness(20'000).bound_us(), 60'000U);
}

TEST(TickLateness, TicksUpToTheBoundAreOnTime) {
  TickLateness lateness(kPeriodUs);
  lateness.tick(10'000, 10'000);
  lateness.tick(20'000, 50'000);  // exactly 30 ms late: still within
  lateness.tick(60'000, 59'000);  // early (cannot happen, counts as on time)
  EXPECT_EQ(lateness.verdict(), "");
}

TEST(TickLateness, ALateTickNamesCountWorstAndFirst) {
  TickLateness lateness(kPeriodUs);
  lateness.tick(10'000, 10'500);
  lateness.tick(20'500, 51'000);   // 30.5 ms late, first
  lateness.tick(61'000, 61'000);
  lateness.tick(71'000, 155'000);  // 84 ms late, worst
  EXPECT_EQ(lateness.verdict(),
            "machine too loaded: 2 of 4 control ticks started more than 30 ms (3 control periods) "
            "late, the worst 84 ms, the first at 51 ms of the session's clock; the run says "
            "nothing about the robot: rerun it with free cores (fewer -j, no other load)");
}

}  // namespace
}  // namespace hil::bench::session
