#pragma once
// One direction of a CAN link (the frames one node transmits) with the active link faults
// applied, in simulated time, like SerialFaultChannel.
//
// A real bus never hands a receiver a corrupted frame: every node checks the CRC, stuffing and
// form, and a detected error makes the nodes send an error frame, which destroys the frame for
// all, after which the transmitter retransmits automatically. The channel models exactly that:
// - bit_errors hit the frame's bits on the wire (exact stuff bits of its content); a hit
//   aborts the attempt at that bit, followed by an error frame (17 bits);
// - drop_bytes: a byte lost inside a frame is a CRC error, detected at the end of the frame;
// - the transmit error counter (TEC) rises by 8 per error and falls by 1 per success; at 128
//   the node is error passive and waits 8 more bits before retransmitting; at 256 it goes bus
//   off: that frame and every frame sent until the restart (bus_off_restart_us, as Linux'
//   `restart-ms`) are lost, then the TEC starts again at 0;
// - one_shot (CAN_CTRLMODE_ONE_SHOT) disables retransmission: a corrupted frame is lost.
// Retransmissions delay the frame and, since the controller sends in order, every frame queued
// behind it. An error-free frame takes no time (the in-process bus is ideal); only failed
// attempts and error frames cost bus time, at the configured bitrate. The residual rate of
// errors CAN's CRC misses (below 1e-10 of corrupted frames) is neglected: no corrupted frame
// is ever delivered.
// drop_frames models a receiver overrun, duplicates the known case of an error in the last bit
// of EOF (receivers already accepted the frame, the transmitter retransmits it), garbage frames
// of an alien node with random identifiers.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "hil/bench/faults/delivery.hpp"
#include "hil/bench/faults/link_fault_target.hpp"
#include "hil/bench/faults/link_stats.hpp"

namespace hil::bench::faults {
namespace detail {
class CanChannelState;
}

struct CanBusConfig {
  std::uint32_t bitrate_bit_s = 1'000'000;     // the protocol's CAN bitrate
  bool one_shot = false;                        // no automatic retransmission
  std::uint64_t bus_off_restart_us = 100'000;  // `ip link set canX type can restart-ms 100`
};

class CanFaultChannel final : public LinkFaultTarget {
 public:
  explicit CanFaultChannel(CanBusConfig config = {});
  ~CanFaultChannel() override;
  CanFaultChannel(CanFaultChannel&&) noexcept;
  CanFaultChannel& operator=(CanFaultChannel&&) noexcept;

  void activate(std::size_t fault_index, const LinkFaultKind& kind, FaultRng rng,
                std::uint64_t at_us) override;
  void deactivate(std::size_t fault_index, std::uint64_t at_us) override;

  // Transmits one frame at t_us (times must not decrease between calls).
  void push(std::uint64_t t_us, const hil::protocol::CanFrame& frame);
  // Every frame due at or before t_us, in delivery order.
  std::vector<CanDelivery> pop(std::uint64_t t_us);
  std::optional<std::uint64_t> next_delivery_us() const;
  const LinkStats& stats() const;
  // The transmitter's error counter now (0..255), for link-statistics reports.
  std::uint32_t transmit_error_count() const;

 private:
  std::unique_ptr<detail::CanChannelState> state_;
};

}  // namespace hil::bench::faults
