#pragma once
// Time as the bench's link users see it. The platform only reads the clock; the conformance
// suite also lets time pass. In-process, time is the emulator's simulated clock and letting it
// pass runs the emulator; over a real link it is steady_clock and letting it pass waits on the
// endpoint, so the same code drives both.
#include <chrono>
#include <cstdint>

#include "hil/transport/endpoint.hpp"

namespace hil::emulator {
class Emulator;
}

namespace hil::bench::session {

class Clock {
 public:
  virtual ~Clock() = default;
  [[nodiscard]] virtual std::uint64_t now_us() const = 0;
};

class LinkClock : public Clock {
 public:
  // Returns at deadline_us at the latest, earlier when the link may have data to read; callers
  // loop until their own deadline.
  virtual void wait_until(std::uint64_t deadline_us) = 0;
};

// Real time: microseconds of steady_clock since construction; waiting blocks on the endpoint.
class SteadyLinkClock final : public LinkClock {
 public:
  explicit SteadyLinkClock(transport::Endpoint& endpoint);
  [[nodiscard]] std::uint64_t now_us() const override;
  void wait_until(std::uint64_t deadline_us) override;

 private:
  transport::Endpoint& endpoint_;
  std::chrono::steady_clock::time_point start_;
};

// Simulated time: the emulator's clock; waiting advances the emulator to the deadline.
class EmulatorLinkClock final : public LinkClock {
 public:
  explicit EmulatorLinkClock(emulator::Emulator& emulator) : emulator_(emulator) {}
  [[nodiscard]] std::uint64_t now_us() const override;
  void wait_until(std::uint64_t deadline_us) override;

 private:
  emulator::Emulator& emulator_;
};

}  // namespace hil::bench::session
