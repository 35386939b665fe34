#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <string>

#include "hil/protocol/can.hpp"
#include "hil/protocol/codec.hpp"
#include "hil/protocol/serial.hpp"
#include "hil/protocol/text.hpp"

namespace hil::protocol::text {
namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r' || s.front() == '\n')) {
    s.remove_prefix(1);
  }
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r' || s.back() == '\n')) {
    s.remove_suffix(1);
  }
  return s;
}

std::optional<double> parse_number(std::string_view text) {
  if (text == "true") {
    return 1.0;
  }
  if (text == "false") {
    return 0.0;
  }
  double value = 0.0;
  const char* first = text.data();
  if (!text.empty() && text.front() == '+') {
    ++first;
  }
  const auto [end, ec] = std::from_chars(first, text.data() + text.size(), value);
  if (ec != std::errc{} || end != text.data() + text.size()) {
    return std::nullopt;
  }
  return value;
}

int hex_digit(char c) {
  if (c >= '0' && c <= '9') {
    return c - '0';
  }
  if (c >= 'a' && c <= 'f') {
    return c - 'a' + 10;
  }
  if (c >= 'A' && c <= 'F') {
    return c - 'A' + 10;
  }
  return -1;
}

std::string field_list(const MessageDescriptor& message) {
  std::string list;
  for (const FieldDescriptor& field : message.fields) {
    list += list.empty() ? "" : " ";
    list += std::string(field.name) + std::string("=<") + std::to_string(field.raw_min) + ".." +
            std::to_string(field.raw_max) + (field.scale != 1.0 ? " x " + format_value(field, field.scale) : "") +
            (field.unit.empty() ? "" : std::string(" ") + std::string(field.unit)) + ">";
  }
  return list;
}

Result<LogicalMessage> decode_record(std::uint8_t id, std::span<const std::uint8_t> payload) {
  const MessageDescriptor* message = find_message(id);
  if (message == nullptr) {
    char hex[8];
    std::snprintf(hex, sizeof hex, "0x%02X", static_cast<unsigned>(id));
    return Result<LogicalMessage>::failure(std::string("unknown message id ") + hex +
                                           ": not in this protocol version's table (protocol/SPEC.md)");
  }
  LogicalMessage logical;
  logical.message = message;
  const SizeResult r = decode_values(id, payload, logical.values);
  if (r.error != Error::Ok) {
    return Result<LogicalMessage>::failure(std::string(message->name) + ": " + to_string(r.error) +
                                           " (" + describe(r.error) + ")");
  }
  return Result<LogicalMessage>::success(logical);
}

Result<std::vector<std::uint8_t>> encode_payload_of(const LogicalMessage& message) {
  std::vector<std::uint8_t> payload(kMaxPayloadBytes);
  const SizeResult r = encode_values(message.message->id,
                                     std::span<const double>(message.values.data(), message.message->fields.size()),
                                     payload);
  if (r.error != Error::Ok) {
    return Result<std::vector<std::uint8_t>>::failure(
        std::string(message.message->name) + ": " + to_string(r.error) + " (" + describe(r.error) +
        "); valid fields: " + field_list(*message.message));
  }
  payload.resize(r.size);
  return Result<std::vector<std::uint8_t>>::success(payload);
}

}  // namespace

int field_decimals(const FieldDescriptor& field) {
  if (field.kind != LogicalKind::Real) {
    return 0;
  }
  for (int decimals = 0; decimals < 9; ++decimals) {
    const double shifted = field.scale * std::pow(10.0, decimals);
    if (std::fabs(shifted - std::round(shifted)) < 1e-9) {
      return decimals;
    }
  }
  return 9;
}

std::string enum_name(const FieldDescriptor& field, double value) {
  const auto raw = static_cast<int>(value);
  if (field.c_type == "MotorMode") {
    static constexpr const char* kModes[] = {"Off", "Brake", "Pwm", "Velocity", "Position"};
    return raw >= 0 && raw < 5 ? kModes[raw] : "?";
  }
  if (field.c_type == "Error") {
    return to_string(static_cast<Error>(raw));
  }
  return {};
}

std::string snake_case(std::string_view camel_case) {
  std::string name;
  for (const char c : camel_case) {
    if (std::isupper(static_cast<unsigned char>(c)) != 0 && !name.empty()) {
      name += '_';
    }
    name += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return name;
}

std::string format_value(const FieldDescriptor& field, double value) {
  if (field.kind != LogicalKind::Real) {
    return std::to_string(static_cast<long long>(value));
  }
  const int decimals = field_decimals(field);
  const double quantised = std::round(value / field.scale) * field.scale;
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, quantised == 0.0 ? 0.0 : quantised);
  return buffer;
}

Result<LogicalMessage> parse_logical(std::string_view text) {
  text = trim(text);
  const std::size_t space = text.find_first_of(" \t");
  const std::string_view name = text.substr(0, space);
  const MessageDescriptor* message = find_message(name);
  if (message == nullptr) {
    std::string known;
    for (const MessageDescriptor& m : messages()) {
      known += known.empty() ? "" : ", ";
      known += m.name;
    }
    return Result<LogicalMessage>::failure(std::string("unknown message name '") + std::string(name) +
                                           "'; known messages: " + known);
  }
  LogicalMessage logical;
  logical.message = message;
  std::array<bool, kMaxFieldsPerMessage> given{};
  std::string_view rest = space == std::string_view::npos ? std::string_view{} : text.substr(space);
  while (!(rest = trim(rest)).empty()) {
    const std::size_t end = rest.find_first_of(" \t");
    const std::string_view token = rest.substr(0, end);
    rest = end == std::string_view::npos ? std::string_view{} : rest.substr(end);
    const std::size_t eq = token.find('=');
    const std::string_view key = token.substr(0, eq);
    std::size_t index = 0;
    while (index < message->fields.size() && message->fields[index].name != key) {
      ++index;
    }
    if (eq == std::string_view::npos || index == message->fields.size()) {
      return Result<LogicalMessage>::failure(std::string("'") + std::string(token) + "' is not a field=value of " +
                                             std::string(name) + "; expected " + field_list(*message));
    }
    const std::optional<double> value = parse_number(token.substr(eq + 1));
    if (!value) {
      return Result<LogicalMessage>::failure(std::string("field ") + std::string(key) + ": '" +
                                             std::string(token.substr(eq + 1)) + "' is not a number");
    }
    if (given[index]) {
      return Result<LogicalMessage>::failure(std::string("field ") + std::string(key) + " given twice");
    }
    given[index] = true;
    logical.values[index] = *value;
  }
  for (std::size_t i = 0; i < message->fields.size(); ++i) {
    if (!given[i]) {
      return Result<LogicalMessage>::failure(std::string("field ") + std::string(message->fields[i].name) +
                                             std::string(" missing; ") + std::string(name) + " needs " +
                                             field_list(*message));
    }
  }
  return Result<LogicalMessage>::success(logical);
}

std::string format_logical(const LogicalMessage& message) {
  std::string out(message.message->name);
  for (std::size_t i = 0; i < message.message->fields.size(); ++i) {
    const FieldDescriptor& field = message.message->fields[i];
    out += ' ';
    out += field.name;
    out += '=';
    out += format_value(field, message.values[i]);
  }
  return out;
}

std::string describe_logical(const LogicalMessage& message) {
  const MessageDescriptor& m = *message.message;
  char header[96];
  std::snprintf(header, sizeof header, " (id 0x%02X, %s)\n", static_cast<unsigned>(m.id),
                m.direction == Direction::HostToFirmware ? "host to firmware" : "firmware to host");
  std::string out = std::string(m.name) + header;
  for (std::size_t i = 0; i < m.fields.size(); ++i) {
    const FieldDescriptor& field = m.fields[i];
    std::string value = format_value(field, message.values[i]);
    if (!field.unit.empty()) {
      value += std::string(" ") + std::string(field.unit);
    }
    if (const std::string name = enum_name(field, message.values[i]); !name.empty()) {
      value += " (" + name + ")";
    }
    char line[256];
    std::snprintf(line, sizeof line, "  %-22s %-22s %s\n", std::string(field.name).c_str(), value.c_str(),
                  std::string(field.doc).c_str());
    out += line;
  }
  return out;
}

std::string to_hex(std::span<const std::uint8_t> bytes) {
  static constexpr char kDigits[] = "0123456789abcdef";
  std::string out;
  for (const std::uint8_t byte : bytes) {
    out += kDigits[byte >> 4U];
    out += kDigits[byte & 0x0FU];
  }
  return out;
}

Result<std::vector<std::uint8_t>> parse_hex(std::string_view text) {
  std::vector<std::uint8_t> bytes;
  int high = -1;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == ' ' || c == ':' || c == '-' || c == '\t') {
      if (high >= 0) {
        return Result<std::vector<std::uint8_t>>::failure(std::string("odd hex digit before position ") + std::to_string(i));
      }
      continue;
    }
    const int digit = hex_digit(c);
    if (digit < 0) {
      return Result<std::vector<std::uint8_t>>::failure(std::string("'") + std::string(1, c) + "' at position " +
                                                        std::to_string(i) + " is not a hex digit");
    }
    if (high < 0) {
      high = digit;
    } else {
      bytes.push_back(static_cast<std::uint8_t>(high * 16 + digit));
      high = -1;
    }
  }
  if (high >= 0 || bytes.empty()) {
    return Result<std::vector<std::uint8_t>>::failure("hex needs a whole, non-zero number of bytes (two digits each)");
  }
  return Result<std::vector<std::uint8_t>>::success(bytes);
}

Result<std::vector<std::uint8_t>> encode_serial(const LogicalMessage& message, std::uint8_t sequence) {
  const auto payload = encode_payload_of(message);
  if (!payload.ok()) {
    return payload;
  }
  FrameEncoder encoder(sequence);
  encoder.add_record(message.message->id, payload.value());
  std::vector<std::uint8_t> wire(kMaxWireFrameBytes);
  const SizeResult r = encoder.finish(wire);
  wire.resize(r.size);
  return Result<std::vector<std::uint8_t>>::success(wire);
}

Result<CanFrame> encode_can_frame(const LogicalMessage& message, std::uint8_t node, std::uint8_t counter) {
  const auto payload = encode_payload_of(message);
  if (!payload.ok()) {
    return Result<CanFrame>::failure(payload.error());
  }
  if (node > kMaxNodeId) {
    return Result<CanFrame>::failure(std::string("node id ") + std::to_string(node) + " exceeds 15");
  }
  CanFrame frame;
  encode_can_record(message.message->id, node, counter, payload.value(), frame);
  return Result<CanFrame>::success(frame);
}

Result<SerialDecoded> decode_serial(std::span<const std::uint8_t> bytes) {
  if (!bytes.empty() && bytes.back() == kFrameDelimiter) {
    bytes = bytes.first(bytes.size() - 1U);
  }
  for (const std::uint8_t byte : bytes) {
    if (byte == kFrameDelimiter) {
      return Result<SerialDecoded>::failure("0x00 inside the frame: give exactly one frame (delimiter only at the end)");
    }
  }
  Deframer deframer;
  deframer.push(bytes);
  const RxResult r = deframer.push(kFrameDelimiter);
  if (r.status != RxStatus::Frame) {
    return Result<SerialDecoded>::failure(std::string("frame rejected: ") + to_string(r.error) + " (" +
                                          describe(r.error) + ")");
  }
  SerialDecoded decoded;
  decoded.sequence = deframer.frame().sequence;
  for (const Record record : deframer.frame().records) {
    auto message = decode_record(record.id, record.payload);
    if (!message.ok()) {
      return Result<SerialDecoded>::failure(message.error());
    }
    decoded.messages.push_back(message.value());
  }
  return Result<SerialDecoded>::success(decoded);
}

Result<CanDecoded> decode_can_frame(const CanFrame& frame) {
  CanRecord record;
  if (const Error e = parse_can(frame, record); e != Error::Ok) {
    return Result<CanDecoded>::failure(std::string("CAN frame rejected: ") + to_string(e) + " (" + describe(e) + ")");
  }
  auto message = decode_record(record.id, record.payload);
  if (!message.ok()) {
    return Result<CanDecoded>::failure(message.error());
  }
  return Result<CanDecoded>::success(CanDecoded{record.node, record.counter, message.value()});
}

}  // namespace hil::protocol::text
