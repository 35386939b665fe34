#pragma once
// One stack motor command -> the protocol message that carries it. The stack speaks percent and
// firmware velocity units (v21: BEMF counts = ticks per second); the wire speaks duty counts and
// BEMF counts with fixed ranges. Out-of-range values are clamped to the wire range (and flagged),
// a NaN or infinite value becomes a coast (and flagged): a motor never gets a command nobody
// asked for.
#include <cstdint>
#include <variant>

#include "hil/protocol/messages.hpp"
#include "hil/stack/platform.hpp"

namespace hil::bench::session {

// Host percent maps x4 onto the PWM compare value (docs/firmware-reference.md), 399 = 99.75 %.
inline constexpr double kDutyCountsPerPercent = 4.0;
inline constexpr std::int16_t kMaxDutyCounts = 399;
inline constexpr std::int16_t kMaxBemfCounts = 2000;
inline constexpr std::uint16_t kMaxSpeedLimitCounts = 2000;

using MotorMessage = std::variant<protocol::MotorStop, protocol::MotorPwm, protocol::MotorVelocity,
                                  protocol::MotorPosition>;

struct WireCommand {
  MotorMessage message;
  bool clamped = false;  // a value lay outside the wire range
  bool invalid = false;  // a value was NaN or infinite; the message is a coast
};

[[nodiscard]] WireCommand to_wire(std::uint8_t port, const stack::MotorCommand& command);

// Same rounding and clamping for the standstill offset (BemfOffset.offset_counts, +-500).
inline constexpr std::int32_t kMaxBemfOffsetCounts = 500;
[[nodiscard]] std::int16_t bemf_offset_to_wire(std::int32_t offset_counts, bool& clamped);

}  // namespace hil::bench::session
