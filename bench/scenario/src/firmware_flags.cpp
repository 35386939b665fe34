#include "firmware_flags.hpp"

#include "hil/protocol/messages.hpp"

namespace hil::bench::scenario::detail {
namespace {

namespace flag = protocol::status_flag;
constexpr FirmwareFlag kFlags[] = {
    {"link_watchdog_tripped", flag::kLinkWatchdogTripped},
    {"version_not_agreed", flag::kVersionNotAgreed},
    {"invalid_command", flag::kInvalidCommand},
    {"bemf_cycle_overrun", flag::kBemfCycleOverrun},
    {"emergency_stop_active", flag::kEmergencyStopActive},
    {"speed_mode_active", flag::kSpeedModeActive},
};

}  // namespace

std::optional<FirmwareFlag> firmware_flag(std::string_view name) {
  for (const FirmwareFlag& entry : kFlags) {
    if (name == entry.name) return entry;
  }
  return std::nullopt;
}

std::string firmware_flag_names_text() {
  std::string out;
  for (const FirmwareFlag& entry : kFlags) out += (out.empty() ? "" : ", ") + std::string(entry.name);
  return out;
}

std::vector<std::string> firmware_flag_names(std::uint8_t flags) {
  std::vector<std::string> out;
  for (const FirmwareFlag& entry : kFlags) {
    if ((flags & entry.bit) != 0) out.emplace_back(entry.name);
  }
  return out;
}

}  // namespace hil::bench::scenario::detail
