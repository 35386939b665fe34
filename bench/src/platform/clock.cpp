#include "hil/bench/platform/clock.hpp"

#include <thread>

#include "hil/emulator/emulator.hpp"

namespace hil::bench::platform {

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
  // The endpoint waits in whole milliseconds: it gets the whole ones (rounding up overshot every
  // deadline by up to 1 ms, the control loop's jitter), and a sleep ends the sub-millisecond
  // rest on time. Data arriving in that rest waits for the deadline, under 1 ms later.
  const auto whole_ms = static_cast<std::chrono::milliseconds::rep>((deadline_us - now) / 1000);
  if (whole_ms > 0) {
    const transport::Result<bool> readable =
        endpoint_.wait_readable(std::chrono::milliseconds(whole_ms));
    // A failed wait (peer closed) shows up at the next read, where it is reported with context.
    if (!readable || *readable) {
      return;
    }
  }
  std::this_thread::sleep_until(start_ + std::chrono::microseconds(deadline_us));
}

std::uint64_t EmulatorLinkClock::now_us() const { return emulator_.now_us(); }

void EmulatorLinkClock::wait_until(std::uint64_t deadline_us) {
  if (deadline_us > emulator_.now_us()) {
    emulator_.advance_to(deadline_us);
  }
}

}  // namespace hil::bench::platform
