#pragma once
// Return codes of the protocol layer. The numeric values go on the wire (Ack.result,
// LinkStatistics.last_error), so they are part of the protocol: append only, never renumber.
#include <cstddef>
#include <cstdint>

namespace hil::protocol {

// X(Name, value, doc)
#define HIL_PROTOCOL_ERRORS(X)                                                                 \
  X(Ok, 0, "no error")                                                                         \
  X(UnknownMessage, 1, "message id not defined by this protocol version")                      \
  X(WrongDirection, 2, "message id defined, but not for this receiver's direction")            \
  X(BadLength, 3, "payload length differs from the message's defined length")                  \
  X(OutOfRange, 4, "a field lies outside its valid range")                                     \
  X(NotFinite, 5, "an encoder was given NaN or infinity")                                      \
  X(NotAllowedInSpeedMode, 6, "velocity or position command while Speed Mode is on")           \
  X(VersionNotAgreed, 7, "motor command before a Hello with the firmware's protocol version")  \
  X(EmergencyStopActive, 8, "motor command while the emergency stop is latched")               \
  X(BufferTooSmall, 9, "the caller's output buffer cannot hold the result")                    \
  X(FrameTooShort, 10, "serial frame shorter than header plus CRC plus one record")            \
  X(FrameTooLong, 11, "serial frame longer than kMaxEncodedFrameBytes before its delimiter")   \
  X(BadCobs, 12, "COBS code byte points past the end of the frame")                            \
  X(BadCrc, 13, "CRC-32C mismatch")                                                            \
  X(BadFrameVersion, 14, "serial frame header carries another protocol version")               \
  X(BadRecordLayout, 15, "record headers do not tile the frame exactly")                       \
  X(Duplicate, 16, "same sequence (serial) or rolling counter (CAN) as the previous one")      \
  X(BadCanId, 17, "CAN identifier is extended, or its message id is not defined")              \
  X(RecordTooLarge, 18, "the record does not fit the frame under construction")             \
  X(MoveCannotFinish, 19, "move-to-position came no closer to its goal for 1 s: motor braked")

enum class Error : std::uint8_t {
#define HIL_PROTOCOL_ERROR_ENUM(name, value, doc) name = value,
  HIL_PROTOCOL_ERRORS(HIL_PROTOCOL_ERROR_ENUM)
#undef HIL_PROTOCOL_ERROR_ENUM
};

inline constexpr std::int64_t kErrorCodeMax = 19;

// Stable identifier of the code, e.g. "BadCrc"; "?" for values outside the enum.
const char* to_string(Error error);
// One-line explanation for users, taken from the same table.
const char* describe(Error error);

}  // namespace hil::protocol

namespace hil::protocol {

// Result of an operation that writes a variable number of bytes into a caller's buffer.
struct SizeResult {
  Error error = Error::Ok;
  std::size_t size = 0;
};

}  // namespace hil::protocol
