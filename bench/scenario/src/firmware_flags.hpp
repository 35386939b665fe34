#pragma once
// FirmwareStatus flag bits by the names scenario files and traces use.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "hil/bench/scenario/scenario.hpp"

namespace hil::bench::scenario::detail {

[[nodiscard]] std::optional<FirmwareFlag> firmware_flag(std::string_view name);
// "link_watchdog_tripped, version_not_agreed, ..." for messages.
[[nodiscard]] std::string firmware_flag_names_text();
// The names of the bits set in `flags`, in bit order.
[[nodiscard]] std::vector<std::string> firmware_flag_names(std::uint8_t flags);

}  // namespace hil::bench::scenario::detail
