#pragma once
// Build- and boot-time settings of the firmware core (what a real board fixes in flash).
#include <cstdint>

#include "hil/emulator/firmware/link_watchdog.hpp"

namespace hil::emulator::firmware {

enum class LinkKind : std::uint8_t { kSerial, kCan };

struct FirmwareConfig {
  LinkKind link = LinkKind::kSerial;
  std::uint32_t watchdog_timeout_ms = kDefaultWatchdogTimeoutMs;  // until a Heartbeat sets one
  bool speed_mode_at_boot = false;
  std::uint8_t firmware_major = 0;
  std::uint8_t firmware_minor = 1;
};

}  // namespace hil::emulator::firmware
