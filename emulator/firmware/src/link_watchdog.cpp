#include "hil/emulator/firmware/link_watchdog.hpp"

#include "hil/emulator/firmware/timing.hpp"

namespace hil::emulator::firmware {

void LinkWatchdog::feed(std::uint32_t now_us) {
  last_feed_us_ = now_us;
  armed_ = true;
  tripped_ = false;
}

void LinkWatchdog::disarm() {
  armed_ = false;
  tripped_ = false;
}

bool LinkWatchdog::check_trip(std::uint32_t now_us) {
  if (!pending() || !time_reached(now_us, deadline_us())) {
    return false;
  }
  tripped_ = true;
  return true;
}

}  // namespace hil::emulator::firmware
