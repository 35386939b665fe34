#include "hil/bench/session/clock.hpp"

#include "hil/emulator/emulator.hpp"

namespace hil::bench::session {

SteadyLinkClock::SteadyLinkClock(transport::Endpoint& endpoint)
    : endpoint_(endpoint), start_(std::chrono::steady_clock::now()) {}

std::uint64_t SteadyLinkClock::now_us() const {
  const auto elapsed = std::chrono::steady_clock::now() - start_;
  return static_cast<std::uint64_t>(
      std::chrono::duration_cast<std::chrono::microseconds>(elapsed).count());
}

void SteadyLinkClock::wait_until(std::uint64_t deadline_us) {
  const std::uint64_t now = now_us();
  if (now >= deadline_us) {
    return;
  }
  // To the microsecond: a wait rounded up to whole milliseconds overshot every deadline by up to
  // 1 ms, which was the control loop's jitter. A failed wait (peer closed) shows up at the next
  // read, where it is reported with context.
  (void)endpoint_.wait_readable(
      std::chrono::microseconds(static_cast<std::chrono::microseconds::rep>(deadline_us - now)));
}

std::uint64_t EmulatorLinkClock::now_us() const { return emulator_.now_us(); }

void EmulatorLinkClock::wait_until(std::uint64_t deadline_us) {
  if (deadline_us > emulator_.now_us()) {
    emulator_.advance_to(deadline_us);
  }
}

}  // namespace hil::bench::session
