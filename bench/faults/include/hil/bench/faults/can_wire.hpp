#pragma once
// Bit-level length of a classic CAN 2.0A data frame on the bus, which decides how likely a bit
// error hits it and how long an error and its retransmission take.
#include <cstdint>

#include "hil/protocol/can_frame.hpp"

namespace hil::bench::faults {

// Error flag (6) + error delimiter (8) + intermission (3) after a detected error.
inline constexpr std::uint32_t kCanErrorFrameBits = 17;
// An error-passive transmitter waits this long before it may retransmit.
inline constexpr std::uint32_t kCanSuspendTransmissionBits = 8;
// Transmit error counter thresholds (ISO 11898-1).
inline constexpr std::uint32_t kCanErrorPassiveTec = 128;
inline constexpr std::uint32_t kCanBusOffTec = 256;

// The CRC-15 of the frame's SOF..data bits (polynomial 0x4599).
std::uint16_t can_crc15(const hil::protocol::CanFrame& frame);
// Bits from SOF to the end of EOF, with the exact stuff bits of this frame's content
// (44 + 8 * len unstuffed).
std::uint32_t can_frame_wire_bits(const hil::protocol::CanFrame& frame);

}  // namespace hil::bench::faults
