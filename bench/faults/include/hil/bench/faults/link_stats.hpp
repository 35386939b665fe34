#pragma once
// Counters of one faulty link direction, for link-statistics expectations and reports. A "unit"
// is a serial write chunk or a CAN frame.
#include <cstdint>

namespace hil::bench::faults {

struct LinkStats {
  std::uint64_t units_sent = 0;
  std::uint64_t units_delivered = 0;          // including duplicates and garbage frames
  std::uint64_t units_dropped = 0;            // by drop_frames
  std::uint64_t units_lost_disconnected = 0;  // sent or in flight during a disconnect
  std::uint64_t units_duplicated = 0;
  std::uint64_t units_held_for_reorder = 0;
  std::uint64_t bits_flipped = 0;             // serial: flipped in delivered data
  std::uint64_t bytes_dropped = 0;            // serial only
  std::uint64_t garbage_bytes = 0;
  std::uint64_t units_garbage = 0;  // noise chunks (serial) or alien frames (CAN) added
  // Units the link spoiled: serial chunks delivered with flipped bits or lost bytes; CAN frames a
  // bit error hit at least once (the bus destroys every such attempt, so what arrives is a clean
  // retransmission or nothing).
  std::uint64_t units_corrupted = 0;
  // CAN bus error handling (CanFaultChannel only).
  std::uint64_t can_error_frames = 0;
  std::uint64_t can_retransmissions = 0;
  std::uint64_t can_frames_lost_one_shot = 0;
  std::uint64_t can_frames_lost_bus_off = 0;
  std::uint64_t can_bus_off_events = 0;
};

}  // namespace hil::bench::faults
