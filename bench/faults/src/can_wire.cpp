#include "hil/bench/faults/can_wire.hpp"

#include <array>

namespace hil::bench::faults {
namespace {

// SOF, 11-bit id, RTR, IDE, r0, 4-bit DLC, up to 64 data bits, 15 CRC bits.
constexpr std::size_t kMaxStuffedRegionBits = 19 + 64 + 15;
// CRC delimiter (1), ACK slot and delimiter (2), end of frame (7): fixed form, never stuffed.
constexpr std::uint32_t kUnstuffedTailBits = 10;

struct BitString {
  std::array<std::uint8_t, kMaxStuffedRegionBits> bits{};
  std::size_t size = 0;

  void append(std::uint32_t value, unsigned width) {
    for (unsigned i = width; i-- > 0;) {
      bits[size++] = static_cast<std::uint8_t>((value >> i) & 1U);
    }
  }
};

BitString header_and_data(const hil::protocol::CanFrame& frame) {
  BitString s;
  s.append(0, 1);  // SOF (dominant)
  s.append(frame.id & hil::protocol::kCanMaxStandardId, 11);
  s.append(0, 3);  // RTR (data frame), IDE (standard id), r0
  const unsigned len = frame.len > hil::protocol::kCanMaxDataBytes ? hil::protocol::kCanMaxDataBytes
                                                                   : frame.len;
  s.append(len, 4);
  for (unsigned i = 0; i < len; ++i) {
    s.append(frame.data[i], 8);
  }
  return s;
}

std::uint16_t crc15_of(const BitString& s) {
  unsigned crc = 0;
  for (std::size_t i = 0; i < s.size; ++i) {
    const unsigned feedback = s.bits[i] ^ ((crc >> 14U) & 1U);
    crc = ((crc << 1U) & 0x7FFFU) ^ (feedback != 0U ? 0x4599U : 0U);
  }
  return static_cast<std::uint16_t>(crc);
}

}  // namespace

std::uint16_t can_crc15(const hil::protocol::CanFrame& frame) {
  return crc15_of(header_and_data(frame));
}

std::uint32_t can_frame_wire_bits(const hil::protocol::CanFrame& frame) {
  BitString s = header_and_data(frame);
  s.append(crc15_of(s), 15);
  // After five equal bits the transmitter inserts one of the opposite level, which itself
  // starts the next run.
  std::uint32_t stuffed = 0;
  std::uint8_t level = s.bits[0];
  std::uint32_t run = 0;
  for (std::size_t i = 0; i < s.size; ++i) {
    if (s.bits[i] == level) {
      ++run;
    } else {
      level = s.bits[i];
      run = 1;
    }
    if (run == 5) {
      ++stuffed;
      level = static_cast<std::uint8_t>(level ^ 1U);
      run = 1;
    }
  }
  return static_cast<std::uint32_t>(s.size) + stuffed + kUnstuffedTailBits;
}

}  // namespace hil::bench::faults
