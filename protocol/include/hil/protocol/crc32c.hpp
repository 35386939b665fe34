#pragma once
// CRC-32C (Castagnoli) as used by the serial framing: width 32, poly 0x1EDC6F41 (reflected
// 0x82F63B78), init 0xFFFFFFFF, refin true, refout true, xorout 0xFFFFFFFF, check 0xE3069283.
// Chosen for its Hamming distance of 6 over data words of up to 5243 bits (Koopman), far above
// the 1024-bit frame limit, so every error of up to 5 bits is detected (single and double bit
// errors are also shown exhaustively by the tests).
#include <cstdint>
#include <span>

namespace hil::protocol {

inline constexpr std::uint32_t kCrc32cReflectedPoly = 0x82F63B78U;
inline constexpr std::uint32_t kCrc32cInit = 0xFFFFFFFFU;
inline constexpr std::uint32_t kCrc32cXorOut = 0xFFFFFFFFU;

// Incremental form: state starts at kCrc32cInit, the result is state ^ kCrc32cXorOut.
std::uint32_t crc32c_update(std::uint32_t state, std::span<const std::uint8_t> data);

inline std::uint32_t crc32c(std::span<const std::uint8_t> data) {
  return crc32c_update(kCrc32cInit, data) ^ kCrc32cXorOut;
}

}  // namespace hil::protocol
