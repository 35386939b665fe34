#pragma once
// Link watchdog: the real firmware keeps the last command forever when the host goes silent; this
// one trips when no valid command or heartbeat arrived for the configured time. It is armed by
// the version handshake (before it no motor can move) and its deadline is a timer event, so it
// trips at the timeout itself, not at the next control slot.
#include <cstdint>

namespace hil::emulator::firmware {

// Until a Heartbeat states a timeout (protocol/SPEC.md, section 3).
inline constexpr std::uint32_t kDefaultWatchdogTimeoutMs = 500;
inline constexpr std::uint32_t kMaxWatchdogTimeoutMs = 60000;

class LinkWatchdog {
 public:
  explicit LinkWatchdog(std::uint32_t timeout_ms = kDefaultWatchdogTimeoutMs)
      : timeout_us_(timeout_ms * 1000U) {}

  void set_timeout_ms(std::uint32_t timeout_ms) { timeout_us_ = timeout_ms * 1000U; }
  std::uint32_t timeout_ms() const { return timeout_us_ / 1000U; }

  // A valid command or heartbeat: arms the watchdog and ends a trip (the link is back).
  void feed(std::uint32_t now_us);
  void disarm();
  // True exactly once per silence: when the deadline has passed on an armed, untripped watchdog.
  bool check_trip(std::uint32_t now_us);
  // Trips at once, armed or not (fault injection); the next feed ends it.
  void trip() { tripped_ = true; }

  bool armed() const { return armed_; }
  bool tripped() const { return tripped_; }
  std::uint32_t deadline_us() const { return last_feed_us_ + timeout_us_; }
  // Whether the deadline is a pending event the scheduler must wake up for.
  bool pending() const { return armed_ && !tripped_; }

 private:
  std::uint32_t timeout_us_;
  std::uint32_t last_feed_us_ = 0;
  bool armed_ = false;
  bool tripped_ = false;
};

}  // namespace hil::emulator::firmware
