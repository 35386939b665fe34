#include "hil/bench/session/tick_lateness.hpp"

#include <algorithm>

namespace hil::bench::session {

namespace {
std::string ms_text(std::uint64_t us) { return std::to_string((us + 500U) / 1000U) + " ms"; }
}  // namespace

void TickLateness::tick(std::uint64_t due_us, std::uint64_t started_us) {
  ++ticks_;
  const std::uint64_t late_us = started_us > due_us ? started_us - due_us : 0;
  worst_us_ = std::max(worst_us_, late_us);
  if (late_us <= bound_us_) return;
  if (late_ticks_ == 0) first_late_at_us_ = started_us;
  ++late_ticks_;
}

std::string TickLateness::verdict() const {
  if (late_ticks_ == 0) return {};
  return "machine too loaded: " + std::to_string(late_ticks_) + " of " + std::to_string(ticks_) +
         " control ticks started more than " + ms_text(bound_us_) + " (" +
         std::to_string(kLateTickPeriods) + " control periods) late, the worst " +
         ms_text(worst_us_) + ", the first at " + ms_text(first_late_at_us_) +
         " of the session's clock; the run says nothing about the robot: rerun it with free cores "
         "(fewer -j, no other load)";
}

}  // namespace hil::bench::session
