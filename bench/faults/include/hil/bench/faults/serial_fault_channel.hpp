#pragma once
// One direction of a serial link with the active link faults applied, in simulated time: the
// sender push()es each write with its time, the receiver pop()s everything due by its time. No
// threads and no clock, so an in-process run stays lockstep and deterministic; in front of a
// real transport the bench passes monotonic microseconds and waits for next_delivery_us().
//
// Without active faults a chunk is delivered unchanged at its send time. Order of effects:
// bit errors (data bits only: 8 per byte, start and stop bits are not modelled), then dropped
// bytes, on the chunk as sent; garbage is its own chunk just before it; then the chunk-level
// faults: dropped, duplicated, held for reordering, delayed. A disconnect loses everything.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "hil/bench/faults/delivery.hpp"
#include "hil/bench/faults/link_fault_target.hpp"
#include "hil/bench/faults/link_stats.hpp"

namespace hil::bench::faults {
namespace detail {
class SerialChannelState;
}

class SerialFaultChannel final : public LinkFaultTarget {
 public:
  SerialFaultChannel();
  ~SerialFaultChannel() override;
  SerialFaultChannel(SerialFaultChannel&&) noexcept;
  SerialFaultChannel& operator=(SerialFaultChannel&&) noexcept;

  void activate(std::size_t fault_index, const LinkFaultKind& kind, FaultRng rng,
                std::uint64_t at_us) override;
  void deactivate(std::size_t fault_index, std::uint64_t at_us) override;

  // Sends one chunk at t_us (times must not decrease between calls).
  void push(std::uint64_t t_us, std::span<const std::uint8_t> bytes);
  // Every chunk due at or before t_us, in delivery order.
  std::vector<SerialDelivery> pop(std::uint64_t t_us);
  std::optional<std::uint64_t> next_delivery_us() const;
  const LinkStats& stats() const;

 private:
  std::unique_ptr<detail::SerialChannelState> state_;
};

}  // namespace hil::bench::faults
