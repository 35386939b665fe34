#pragma once
// The one way trace files print and read numbers. Doubles are printed in their shortest text that
// reads back to the same bits (std::to_chars), which is independent of the locale and of the
// machine, so the same doubles always give the same bytes and a one-bit change shows in the text.
// Times are integer microseconds printed as seconds with exactly six decimals.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace hil::bench::trace {

// NaN prints as `nan`, infinities as `inf` and `-inf`, negative zero as `-0`.
[[nodiscard]] std::string format_number(double value);
// Accepts exactly what format_number prints (and any other decimal or exponent form).
[[nodiscard]] std::optional<double> parse_number(std::string_view text);

// Fixed decimals for people (reports, plots), never for trace files: 0.8412 -> "0.84" at 2.
[[nodiscard]] std::string format_fixed(double value, int decimals);

// 1234500 -> "1.234500"
[[nodiscard]] std::string format_time_s(std::uint64_t time_us);
// "1.234500" -> 1234500; fewer than six decimals are allowed, more are not (no rounding).
[[nodiscard]] std::optional<std::uint64_t> parse_time_s(std::string_view text);

}  // namespace hil::bench::trace
