#include "hil/cli/whole_number.hpp"

#include <charconv>
#include <string>
#include <system_error>

namespace hil::cli {

CLI::Validator whole_number(std::uint64_t min, std::uint64_t max) {
  const std::string range = std::to_string(min) + ".." + std::to_string(max);
  return CLI::Validator(
      [min, max, range](std::string& text) -> std::string {
        std::uint64_t value = 0;
        const char* end = text.data() + text.size();
        const auto [stop, error] = std::from_chars(text.data(), end, value);
        if (text.empty() || stop != end || error != std::errc{} || value < min || value > max) {
          return "'" + text + "' is out of range: give a whole number in " + range;
        }
        text = std::to_string(value);
        return {};
      },
      "[" + range + "]", "WHOLE_NUMBER");
}

}  // namespace hil::cli
