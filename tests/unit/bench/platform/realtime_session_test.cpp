// The real-time session's own logic, over an in-memory link with a scripted (here: silent)
// firmware: how it paces ticks and how it reports a board that never answers.
#include <gtest/gtest.h>

#include <algorithm>

#include "hil/bench/session/realtime_session.hpp"
#include "hil/stack/robot_file.hpp"
#include "hil/stack/dsl.hpp"
#include "hil/transport/inproc.hpp"

namespace hil::bench::session {
namespace {

RealtimeSessionConfig config() {
  RealtimeSessionConfig out;
  out.robot = stack::load_robot_file(std::string(HIL_SOURCE_DIR) + "/fixtures/robots/mecanum.yaml").config;
  out.link_spec = transport::PtyPathLink{"/dev/test-link"};
  out.connect_timeout_us = 200'000;
  return out;
}

TEST(RealtimeSessionUnit, ASilentBoardFailsToConnectInTimeNamingTheLink) {
  transport::InprocPair pair = transport::make_inproc_pair(transport::Medium::kByteStream);
  RealtimeSession session(std::move(pair.a), config());
  const std::uint64_t start_us = session.now_us();
  const ConnectResult result = session.connect();
  EXPECT_FALSE(result.ok);
  EXPECT_NE(result.error.find("test-link"), std::string::npos) << result.error;
  EXPECT_NE(result.error.find("no HelloReply"), std::string::npos) << result.error;
  // It gives up at its 200 ms timeout, not earlier; 100 ms more allows for a loaded machine.
  EXPECT_GE(session.now_us() - start_us, 200'000U);
  EXPECT_LT(session.now_us() - start_us, 300'000U);
  EXPECT_FALSE(session.truth().has_value());
  EXPECT_EQ(session.fault_applier(1.0), nullptr);
}

TEST(RealtimeSessionUnit, TicksAreNeverCloserThanTheControlPeriodAndAreMeasured) {
  transport::InprocPair pair = transport::make_inproc_pair(transport::Medium::kByteStream);
  RealtimeSession session(std::move(pair.a), config());
  session.start(stack::dsl::drive_forward({.cm = 10.0, .speed = 0.5}));
  for (int i = 0; i < 21; ++i) session.tick();
  const std::vector<std::uint32_t>& periods = session.tick_periods_us();
  ASSERT_EQ(periods.size(), 20U);
  // The session sleeps until a period after the last tick: exact lower bound (steady clock).
  EXPECT_GE(*std::min_element(periods.begin(), periods.end()), session.control_period_us());
  std::vector<std::uint32_t> sorted = periods;
  std::nth_element(sorted.begin(), sorted.begin() + 10, sorted.end());
  // Median within 1.5 ms above the period: a loaded machine wakes late now and then.
  EXPECT_LT(sorted[10], session.control_period_us() + 1'500U);
}

// The steady clock, but a stall can be injected: from then on the clock reads that much later,
// as if the process had not run meanwhile. No load needed to make a tick late.
class StallingClock final : public LinkClock {
 public:
  explicit StallingClock(transport::Endpoint& endpoint) : steady_(endpoint) {}
  [[nodiscard]] std::uint64_t now_us() const override { return steady_.now_us() + stalled_us_; }
  void wait_until(std::uint64_t deadline_us) override {
    steady_.wait_until(deadline_us > stalled_us_ ? deadline_us - stalled_us_ : 0);
  }
  void stall(std::uint64_t us) { stalled_us_ += us; }

 private:
  SteadyLinkClock steady_;
  std::uint64_t stalled_us_ = 0;
};

std::string inconclusive_after_stall(std::uint64_t stall_us) {
  transport::InprocPair pair = transport::make_inproc_pair(transport::Medium::kByteStream);
  StallingClock* clock = nullptr;
  RealtimeSessionConfig with_clock = config();
  with_clock.clock = [&clock](transport::Endpoint& endpoint) {
    auto made = std::make_unique<StallingClock>(endpoint);
    clock = made.get();
    return made;
  };
  RealtimeSession session(std::move(pair.a), with_clock);
  session.start(stack::dsl::drive_forward({.cm = 10.0, .speed = 0.5}));
  for (int i = 0; i < 10; ++i) session.tick();
  clock->stall(stall_us);
  for (int i = 0; i < 10; ++i) session.tick();
  return session.inconclusive();
}

TEST(RealtimeSessionUnit, ATickLaterThanThreeControlPeriodsMakesTheRunInconclusive) {
  // 100 ms: ten periods late, far past the 30 ms bound. Real load can only add late ticks, so
  // the count is not pinned; TickLateness's own tests pin the arithmetic.
  const std::string why = inconclusive_after_stall(100'000);
  EXPECT_EQ(why.rfind("machine too loaded: ", 0), 0U) << why;
  EXPECT_NE(why.find(" of 19 control ticks started more than 30 ms (3 control periods) late"),
            std::string::npos)
      << why;
}

}  // namespace
}  // namespace hil::bench::session
