#pragma once
// The faults a bench injects into the microcontroller itself, applied to the core alike wherever
// it runs (the emulator assembly, the STM32 image in QEMU):
// - held in reset: the MCU runs nothing, sends nothing and loses what the host sends, and its
//   H-bridge pins float, so every motor coasts; released, it boots as after a power-on reset
//   (the host must handshake again);
// - a forced link-watchdog trip: the core trips now (motors coast, the flag is raised, telemetry
//   goes on) and what the host sends is lost until the trip is released; then the next heartbeat
//   or command ends the trip as after a real silence.
#include <cstdint>

#include "hil/emulator/firmware/firmware_core.hpp"
#include "hil/emulator/firmware/hardware.hpp"

namespace hil::emulator::firmware {

// While held in reset, time still advances in steps of one BEMF slot, the longest step the
// firmware takes while it runs.
inline constexpr std::uint32_t kHeldStepUs = 1250;

class McuFaults {
 public:
  McuFaults(FirmwareCore& core, Hardware& hardware) : core_(core), hardware_(hardware) {}

  // True when the MCU has just entered reset: the caller drops what its link peripherals held.
  bool set_held_in_reset(bool held);
  void set_link_watchdog_tripped(bool tripped);
  void reset_firmware() { core_.reset(); }

  bool held_in_reset() const { return held_in_reset_; }
  bool link_watchdog_forced() const { return watchdog_forced_; }
  bool host_input_lost() const { return held_in_reset_ || watchdog_forced_; }

  // Absolute time of the next thing the MCU does: the core's next event, or one held step on.
  std::uint32_t next_event_us() const;
  // Runs the core's due events, unless held in reset.
  void service();

 private:
  FirmwareCore& core_;
  Hardware& hardware_;
  bool held_in_reset_ = false;
  bool watchdog_forced_ = false;
};

}  // namespace hil::emulator::firmware
