#pragma once
// What the command handlers act on, seen from outside the firmware: the bench's corruption audit
// compares every record with what the host sent. The firmware works the same without an
// observer; a board port has none.
#include <cstdint>
#include <span>

namespace hil::emulator::firmware {

class CommandObserver {
 public:
  // A host record that passed the link layer and decoded: the command handlers act on it (carry
  // it out, or refuse it for what it asks). sequence: the serial frame's sequence number or the
  // CAN rolling counter.
  virtual void on_command(std::uint8_t id, std::uint8_t sequence,
                          std::span<const std::uint8_t> payload) = 0;
  // Frames or records the link layer or the codec refused in one poll of the link (CRC, framing,
  // length, repeated sequence, undecodable payload), so nothing reached the handlers from them.
  virtual void on_rejected(std::uint32_t count) = 0;

 protected:
  ~CommandObserver() = default;
};

}  // namespace hil::emulator::firmware
