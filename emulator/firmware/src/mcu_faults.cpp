#include "hil/emulator/firmware/mcu_faults.hpp"

namespace hil::emulator::firmware {

bool McuFaults::set_held_in_reset(bool held) {
  if (held == held_in_reset_) {
    return false;
  }
  held_in_reset_ = held;
  if (!held) {
    core_.reset();
    return false;
  }
  for (std::uint8_t port = 0; port < kMotorPorts; ++port) {
    hardware_.set_bridge(port, BridgeState::kCoast, 0);
  }
  return true;
}

void McuFaults::set_link_watchdog_tripped(bool tripped) {
  if (tripped == watchdog_forced_) {
    return;
  }
  watchdog_forced_ = tripped;
  if (tripped && !held_in_reset_) {
    core_.trip_link_watchdog();
  }
}

std::uint32_t McuFaults::next_event_us() const {
  return held_in_reset_ ? hardware_.micros() + kHeldStepUs : core_.next_event_us();
}

void McuFaults::service() {
  if (!held_in_reset_) {
    core_.service();
  }
}

}  // namespace hil::emulator::firmware
