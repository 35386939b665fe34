#pragma once
// Host-side text forms of protocol messages: "Name field=value ..." logical text and hex serial
// frames (CAN frames as text: candump.hpp). Used by hilbench, the generator and the tests; not part
// of the firmware codec (it allocates and returns error text).
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "hil/protocol/can_frame.hpp"
#include "hil/protocol/descriptor.hpp"
#include "hil/protocol/dynamic.hpp"

namespace hil::protocol::text {

// Expected-like result: a value, or a message saying what went wrong and what to do.
template <class T>
class Result {
 public:
  static Result success(T value) { return Result(std::move(value), {}); }
  static Result failure(std::string message) { return Result(std::nullopt, std::move(message)); }
  bool ok() const { return value_.has_value(); }
  const T& value() const { return *value_; }
  T& value() { return *value_; }
  const std::string& error() const { return error_; }

 private:
  Result(std::optional<T> value, std::string error)
      : value_(std::move(value)), error_(std::move(error)) {}
  std::optional<T> value_;
  std::string error_;
};

// One message in logical units, fields in table order.
struct LogicalMessage {
  const MessageDescriptor* message = nullptr;
  std::array<double, kMaxFieldsPerMessage> values{};
  friend bool operator==(const LogicalMessage&, const LogicalMessage&) = default;
};

// "MotorPwm motor=1 duty_counts=-250": every field exactly once, any order.
Result<LogicalMessage> parse_logical(std::string_view text);
// The same single-line form, values printed exactly at the field's resolution.
std::string format_logical(const LogicalMessage& message);
// Multi-line human form with units and meanings, for `hilbench frame decode`.
std::string describe_logical(const LogicalMessage& message);
std::string format_value(const FieldDescriptor& field, double value);
// Decimals that print every multiple of a Real field's scale exactly (0.0625 -> 4, 0.01 -> 2);
// 0 for the other kinds.
int field_decimals(const FieldDescriptor& field);
// Name of an Enumeration field's value ("Pwm", "BadCrc"); empty for other kinds, "?" if unnamed.
std::string enum_name(const FieldDescriptor& field, double value);
// "MotorPwm" -> "motor_pwm", "BadCrc" -> "bad_crc".
std::string snake_case(std::string_view camel_case);

std::string to_hex(std::span<const std::uint8_t> bytes);
// Hex digits, optionally separated by spaces, colons or dashes.
Result<std::vector<std::uint8_t>> parse_hex(std::string_view text);

Result<std::vector<std::uint8_t>> encode_serial(const LogicalMessage& message,
                                                std::uint8_t sequence);
Result<CanFrame> encode_can_frame(const LogicalMessage& message, std::uint8_t node,
                                  std::uint8_t counter);

struct SerialDecoded {
  std::uint8_t sequence = 0;
  std::vector<LogicalMessage> messages;
};
// Exactly one frame: bytes may include the trailing delimiter or not.
Result<SerialDecoded> decode_serial(std::span<const std::uint8_t> bytes);

struct CanDecoded {
  std::uint8_t node = 0;
  std::uint8_t counter = 0;
  LogicalMessage message;
};
Result<CanDecoded> decode_can_frame(const CanFrame& frame);

}  // namespace hil::protocol::text
