// The real-time clock's waits: they end at the deadline, not at the next whole millisecond,
// which the 100 Hz control loop's jitter budget (p99 < 2 ms) needs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <vector>

#include "hil/bench/session/clock.hpp"
#include "hil/transport/pty_pair.hpp"

namespace hil::bench::session {
namespace {

TEST(SteadyLinkClock, AWaitOnAQuietLinkEndsAtItsDeadlineNotAtTheNextWholeMillisecond) {
  transport::Result<transport::PtyPair> pty = transport::create_pty_pair();
  ASSERT_TRUE(pty) << pty.error().message;
  SteadyLinkClock clock(*pty->master);  // nobody writes: every wait runs to its deadline
  std::vector<std::uint64_t> overshoot_us;
  for (int i = 0; i < 10; ++i) {
    // 1.3 ms: a whole millisecond plus a remainder a millisecond wait cannot end on.
    const std::uint64_t deadline_us = clock.now_us() + 1'300;
    clock.wait_until(deadline_us);
    const std::uint64_t woke_us = clock.now_us();
    ASSERT_GE(woke_us, deadline_us) << "wait " << i << " returned early on a quiet link";
    overshoot_us.push_back(woke_us - deadline_us);
  }
  // Rounding the remainder up to whole milliseconds overshot every such wait by 700 us; the
  // best of ten waits is scheduler latency only, which a loaded machine keeps far below 500 us.
  EXPECT_LT(*std::min_element(overshoot_us.begin(), overshoot_us.end()), 500U);
}

}  // namespace
}  // namespace hil::bench::session
