#include "hil/bench/trace/trace_hash.hpp"

#include <charconv>
#include <cstddef>

namespace hil::bench::trace {

namespace {
constexpr std::string_view kPrefix = "0x";
constexpr std::size_t kHexDigits = 16;
constexpr int kHexBase = 16;
}  // namespace

std::string format_hash(std::uint64_t hash) {
  std::string digits(kHexDigits, '0');
  // Cannot fail: 16 hex digits hold every 64-bit value.
  const char* const end = std::to_chars(digits.data(), digits.data() + kHexDigits, hash, kHexBase).ptr;
  const auto used = static_cast<std::size_t>(end - digits.data());
  return std::string(kPrefix) + std::string(kHexDigits - used, '0') + digits.substr(0, used);
}

std::optional<std::uint64_t> parse_hash(std::string_view text) {
  if (text.size() != kPrefix.size() + kHexDigits || text.substr(0, kPrefix.size()) != kPrefix) {
    return std::nullopt;
  }
  std::uint64_t hash = 0;
  const char* const last = text.data() + text.size();
  const auto [end, ec] = std::from_chars(text.data() + kPrefix.size(), last, hash, kHexBase);
  if (ec != std::errc{} || end != last) {
    return std::nullopt;
  }
  return hash;
}

}  // namespace hil::bench::trace
