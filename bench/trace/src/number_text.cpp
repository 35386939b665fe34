#include "hil/bench/trace/number_text.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <system_error>

namespace hil::bench::trace {

std::string format_number(double value) {
  if (std::isnan(value)) {
    return "nan";
  }
  std::array<char, 32> buffer{};
  const auto [end, ec] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  // 32 characters hold the longest shortest-round-trip double (24 characters).
  return ec == std::errc{} ? std::string(buffer.data(), end) : std::string("nan");
}

std::string format_fixed(double value, int decimals) {
  if (!std::isfinite(value)) {
    return format_number(value);
  }
  std::array<char, 352> buffer{};  // the longest fixed double (1e308 with decimals) fits
  const auto [end, ec] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value,
                                       std::chars_format::fixed, decimals);
  return ec == std::errc{} ? std::string(buffer.data(), end) : format_number(value);
}

std::optional<double> parse_number(std::string_view text) {
  double value = 0.0;
  const char* const last = text.data() + text.size();
  const auto [end, ec] = std::from_chars(text.data(), last, value);
  if (ec != std::errc{} || end != last || text.empty()) {
    return std::nullopt;
  }
  return value;
}

namespace {
constexpr std::uint64_t kMicrosPerSecond = 1'000'000;
constexpr std::size_t kMicroDigits = 6;

std::optional<std::uint64_t> parse_digits(std::string_view digits) {
  std::uint64_t value = 0;
  const char* const last = digits.data() + digits.size();
  const auto [end, ec] = std::from_chars(digits.data(), last, value);
  if (ec != std::errc{} || end != last || digits.empty()) {
    return std::nullopt;
  }
  return value;
}
}  // namespace

std::string format_time_s(std::uint64_t time_us) {
  std::string fraction = std::to_string(time_us % kMicrosPerSecond);
  fraction.insert(0, kMicroDigits - fraction.size(), '0');
  return std::to_string(time_us / kMicrosPerSecond) + "." + fraction;
}

std::optional<std::uint64_t> parse_time_s(std::string_view text) {
  const std::size_t dot = text.find('.');
  const auto whole = parse_digits(text.substr(0, dot));
  if (!whole || *whole > UINT64_MAX / kMicrosPerSecond - 1) {
    return std::nullopt;
  }
  std::uint64_t micros = 0;
  if (dot != std::string_view::npos) {
    std::string fraction(text.substr(dot + 1));
    if (fraction.size() > kMicroDigits) {
      return std::nullopt;
    }
    fraction.append(kMicroDigits - fraction.size(), '0');
    const auto parsed = parse_digits(fraction);
    if (!parsed) {
      return std::nullopt;
    }
    micros = *parsed;
  }
  return *whole * kMicrosPerSecond + micros;
}

}  // namespace hil::bench::trace
