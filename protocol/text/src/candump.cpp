#include "hil/protocol/candump.hpp"

#include <charconv>
#include <cstdint>
#include <cstdio>
#include <limits>

namespace hil::protocol::text {
namespace {

constexpr std::string_view kLineExample = "; expected a candump -L line like '(1700000000.000000) vcan0 123#DEADBEEF'";
constexpr std::string_view kFrameExample = "; expected a frame like '123#DEADBEEF'";

// Built by appending: `"'" + std::string(text)` trips GCC 12's -Wrestrict false positive (bug 105651).
std::string quoted(std::string_view text) {
  std::string result(1, '\'');
  result.append(text).push_back('\'');
  return result;
}

// Hex digits only, either case, no sign or prefix (from_chars takes neither for an unsigned).
bool parse_hex_number(std::string_view text, unsigned& value) {
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value, 16);
  return !text.empty() && ec == std::errc{} && end == text.data() + text.size();
}

bool all_digits(std::string_view text) {
  if (text.empty()) return false;
  for (const char c : text) {
    if (c < '0' || c > '9') return false;
  }
  return true;
}

// "(SECONDS.MICROSECONDS)"; the empty string when it is one, else why not.
std::string parse_timestamp(std::string_view text, std::chrono::microseconds& timestamp) {
  if (text.size() < 3 || text.front() != '(' || text.back() != ')') {
    return "timestamp " + quoted(text) + " is not in parentheses";
  }
  const std::string_view inside = text.substr(1, text.size() - 2);
  const auto dot = inside.find('.');
  const std::string_view seconds = inside.substr(0, dot);
  const std::string_view micros = dot == std::string_view::npos ? "" : inside.substr(dot + 1);
  if (!all_digits(seconds) || micros.size() != 6 || !all_digits(micros)) {
    return "timestamp " + quoted(text) + " is not (SECONDS.MICROSECONDS) with six digits after the point";
  }
  std::int64_t whole = 0;
  std::int64_t fraction = 0;
  const auto [end, ec] = std::from_chars(seconds.data(), seconds.data() + seconds.size(), whole);
  // Whole seconds must leave room for the microseconds in a signed 64-bit count.
  constexpr std::int64_t kMaxWholeSeconds = (std::numeric_limits<std::int64_t>::max() - 999'999) / 1'000'000;
  if (ec != std::errc{} || end != seconds.data() + seconds.size() || whole > kMaxWholeSeconds) {
    return "timestamp " + quoted(text) + " is out of range";
  }
  std::from_chars(micros.data(), micros.data() + micros.size(), fraction);
  timestamp = std::chrono::microseconds{whole * 1'000'000 + fraction};
  return {};
}

// The frame grammar; the empty string when `text` is a frame, else why not.
std::string parse_frame(std::string_view text, CanFrame& frame) {
  const auto hash = text.find('#');
  if (hash == std::string_view::npos) {
    return "frame " + quoted(text) + " has no '#' between identifier and data";
  }
  const std::string_view id = text.substr(0, hash);
  const std::string_view data = text.substr(hash + 1);
  if (id.size() == 8) {
    return "frame " + quoted(text) + " has a 29-bit extended identifier; the protocol uses 11-bit identifiers only";
  }
  if (!data.empty() && (data.front() == '#' || data.front() == 'R' || data.front() == 'r')) {
    return "frame " + quoted(text) + " is a CAN FD or remote frame; the protocol uses classic data frames only";
  }
  unsigned value = 0;
  if (!parse_hex_number(id, value)) return "identifier " + quoted(id) + " is not hexadecimal";
  if (id.size() != 3 || value > kCanMaxStandardId) {
    return "identifier " + quoted(id) + " is not an 11-bit one: three hex digits up to 7FF";
  }
  if (data.size() % 2 != 0 || data.size() > 2U * kCanMaxDataBytes) {
    return "data " + quoted(data) + " is not 0 to 8 bytes as hex pairs";
  }
  CanFrame parsed;
  parsed.id = static_cast<std::uint16_t>(value);
  for (std::size_t i = 0; i < data.size(); i += 2) {
    unsigned byte = 0;
    if (!parse_hex_number(data.substr(i, 2), byte)) return "data " + quoted(data) + " is not hexadecimal";
    parsed.data[i / 2] = static_cast<std::uint8_t>(byte);
  }
  parsed.len = static_cast<std::uint8_t>(data.size() / 2);
  frame = parsed;
  return {};
}

std::string_view next_field(std::string_view& rest) {
  const auto start = rest.find_first_not_of(" \t");
  if (start == std::string_view::npos) {
    rest = {};
    return {};
  }
  rest.remove_prefix(start);
  const auto end = rest.find_first_of(" \t");
  const std::string_view field = rest.substr(0, end);
  rest = end == std::string_view::npos ? std::string_view{} : rest.substr(end);
  return field;
}

bool blank(std::string_view line) { return line.find_first_not_of(" \t\r") == std::string_view::npos; }

}  // namespace

Result<CanFrame> parse_candump_frame(std::string_view text) {
  CanFrame frame;
  if (std::string why = parse_frame(text, frame); !why.empty()) {
    return Result<CanFrame>::failure(why + std::string(kFrameExample));
  }
  return Result<CanFrame>::success(frame);
}

std::string format_candump_frame(const CanFrame& frame) {
  char id[8];
  std::snprintf(id, sizeof id, "%03X#", static_cast<unsigned>(frame.id));
  std::string text = id;
  for (std::size_t i = 0; i < frame.len && i < kCanMaxDataBytes; ++i) {
    char byte[3];
    std::snprintf(byte, sizeof byte, "%02X", static_cast<unsigned>(frame.data[i]));
    text += byte;
  }
  return text;
}

Result<CandumpRecord> parse_candump_line(std::string_view line) {
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  std::string_view rest = line;
  const std::string_view stamp = next_field(rest);
  const std::string_view interface = next_field(rest);
  const std::string_view frame_text = next_field(rest);
  const std::string_view extra = next_field(rest);
  CandumpRecord record;
  std::string why;
  if (frame_text.empty()) why = "line " + quoted(line) + " has fewer than 3 fields";
  if (why.empty()) why = parse_timestamp(stamp, record.timestamp);
  if (why.empty()) why = parse_frame(frame_text, record.frame);
  if (why.empty() && !extra.empty() && extra != "R" && extra != "T") {
    why = "unexpected " + quoted(extra) + " after the frame";
  }
  if (!why.empty()) {
    return Result<CandumpRecord>::failure(why + std::string(kLineExample));
  }
  record.interface = std::string(interface);
  return Result<CandumpRecord>::success(std::move(record));
}

std::string format_candump_line(const CandumpRecord& record) {
  const auto micros = record.timestamp.count();
  char head[48];
  std::snprintf(head, sizeof head, "(%lld.%06lld) ", static_cast<long long>(micros / 1'000'000),
                static_cast<long long>(micros % 1'000'000));
  return head + record.interface + " " + format_candump_frame(record.frame);
}

Result<std::vector<CandumpLogLine>> read_candump_log(std::string_view text, std::string_view source_name) {
  std::vector<CandumpLogLine> lines;
  for (std::size_t number = 1; !text.empty(); ++number) {
    const auto end = text.find('\n');
    const std::string_view line = text.substr(0, end);
    text = end == std::string_view::npos ? std::string_view{} : text.substr(end + 1);
    if (blank(line)) continue;
    auto record = parse_candump_line(line);
    if (!record.ok()) {
      return Result<std::vector<CandumpLogLine>>::failure(std::string(source_name) + ":" + std::to_string(number) +
                                                          ": " + record.error());
    }
    lines.push_back({number, std::move(record.value())});
  }
  return Result<std::vector<CandumpLogLine>>::success(std::move(lines));
}

}  // namespace hil::protocol::text
