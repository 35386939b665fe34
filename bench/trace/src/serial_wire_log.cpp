#include "hil/bench/trace/serial_wire_log.hpp"

#include <array>
#include <charconv>
#include <cstddef>
#include <cstdint>

#include "hil/bench/trace/number_text.hpp"
#include "text_lines.hpp"

namespace hil::bench::trace {

namespace {

constexpr std::array<char, 16> kHexDigits{'0', '1', '2', '3', '4', '5', '6', '7',
                                          '8', '9', 'A', 'B', 'C', 'D', 'E', 'F'};
constexpr int kHexBase = 16;
constexpr std::size_t kByteTextSize = 2;

std::optional<std::uint8_t> parse_hex_byte(std::string_view text) {
  std::uint8_t value = 0;
  const char* const last = text.data() + text.size();
  const auto [end, ec] = std::from_chars(text.data(), last, value, kHexBase);
  if (ec != std::errc{} || end != last || text.size() != kByteTextSize) {
    return std::nullopt;
  }
  return value;
}

constexpr std::string_view kWhatToDo =
    "expected '<t_s> <H>F|F>H> <hex bytes>' as docs/trace-format.md describes";

}  // namespace

std::string render_serial_wire_log(const std::vector<WireEvent>& events) {
  std::string text(kSerialWireLogFirstLine);
  text += '\n';
  for (const WireEvent& event : events) {
    text += format_time_s(event.time_us);
    text += ' ';
    text += to_string(event.direction);
    for (const std::uint8_t byte : std::get<SerialChunk>(event.payload).bytes) {
      text += ' ';
      text += kHexDigits.at(byte >> 4U);
      text += kHexDigits.at(byte & 0x0FU);
    }
    text += '\n';
  }
  return text;
}

Result<std::vector<WireEvent>> parse_serial_wire_log(std::string_view text,
                                                     std::string_view source_name) {
  std::vector<WireEvent> events;
  const std::vector<std::string_view> lines = split_lines(text);
  for (std::size_t row = 0; row < lines.size(); ++row) {
    const std::string_view line = lines[row];
    if (line.empty() || line.front() == '#') {
      continue;
    }
    const std::vector<std::string_view> fields = split_fields(line, ' ');
    if (fields.size() < 3) {
      return bad_line(source_name, row + 1, "a chunk needs a time, a direction and bytes",
                      kWhatToDo);
    }
    const auto time_us = parse_time_s(fields[0]);
    if (!time_us) {
      return bad_line(source_name, row + 1, quoted(fields[0]) + " is not a time", kWhatToDo);
    }
    const auto direction = parse_wire_direction(fields[1]);
    if (!direction) {
      return bad_line(source_name, row + 1,
                      quoted(fields[1]) + " is not a direction", kWhatToDo);
    }
    SerialChunk chunk;
    for (std::size_t i = 2; i < fields.size(); ++i) {
      const auto byte = parse_hex_byte(fields[i]);
      if (!byte) {
        return bad_line(source_name, row + 1,
                        quoted(fields[i]) + " is not a two-digit hex byte", kWhatToDo);
      }
      chunk.bytes.push_back(*byte);
    }
    events.push_back({*time_us, *direction, std::move(chunk)});
  }
  return events;
}

}  // namespace hil::bench::trace
