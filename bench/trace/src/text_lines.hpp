#pragma once
// Line and field splitting and line-numbered errors shared by the text trace files
// (samples.csv, wire.log).
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "hil/bench/trace/result.hpp"

namespace hil::bench::trace {

// Splits at '\n'; a final line end does not start another line. A '\r' before '\n' is kept, so
// a file that went through a CRLF conversion fails to parse instead of parsing differently.
[[nodiscard]] std::vector<std::string_view> split_lines(std::string_view text);
[[nodiscard]] std::vector<std::string_view> split_fields(std::string_view line, char separator);

// 'text', for error messages.
[[nodiscard]] std::string quoted(std::string_view text);
// "<source>:<line>: <what>; <what to do>", a kBadFile error.
[[nodiscard]] Error bad_line(std::string_view source_name, std::size_t line_number,
                             const std::string& what, std::string_view what_to_do);

}  // namespace hil::bench::trace
