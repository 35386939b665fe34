#include "hil/bench/faults/serial_fault_channel.hpp"

#include <bit>

#include "channel_core.hpp"

namespace hil::bench::faults {
namespace detail {

class SerialChannelState : public ChannelCore<std::vector<std::uint8_t>> {};

namespace {

// Flips the hit bits of every active bit_errors fault, in place.
void apply_bit_errors(ActiveLinkFaults& faults, std::vector<std::uint8_t>& data) {
  for (ActiveLinkFault& f : faults.all()) {
    if (const auto* k = std::get_if<BitErrors>(&f.kind)) {
      for_each_hit(f, k->rate_per_bit, data.size() * 8U, [&](std::uint64_t bit) {
        data[bit / 8U] = static_cast<std::uint8_t>(data[bit / 8U] ^ (1U << (bit % 8U)));
      });
    }
  }
}

// Marks the bytes every active drop_bytes fault loses; returns how many.
std::uint64_t mark_dropped_bytes(ActiveLinkFaults& faults, std::vector<bool>& dropped) {
  std::uint64_t count = 0;
  for (ActiveLinkFault& f : faults.all()) {
    if (const auto* k = std::get_if<DropBytes>(&f.kind)) {
      for_each_hit(f, k->probability, dropped.size(), [&](std::uint64_t byte) {
        count += dropped[byte] ? 0U : 1U;
        dropped[byte] = true;
      });
    }
  }
  return count;
}

std::uint64_t flipped_bits(std::span<const std::uint8_t> sent,
                           const std::vector<std::uint8_t>& received,
                           const std::vector<bool>& dropped) {
  std::uint64_t count = 0;
  for (std::size_t i = 0; i < sent.size(); ++i) {
    if (!dropped[i]) {
      count += static_cast<std::uint64_t>(std::popcount(static_cast<unsigned>(sent[i] ^ received[i])));
    }
  }
  return count;
}

void erase_marked(std::vector<std::uint8_t>& data, const std::vector<bool>& marked) {
  std::size_t kept = 0;
  for (std::size_t i = 0; i < data.size(); ++i) {
    if (!marked[i]) {
      data[kept++] = data[i];
    }
  }
  data.resize(kept);
}

}  // namespace
}  // namespace detail

SerialFaultChannel::SerialFaultChannel() : state_(std::make_unique<detail::SerialChannelState>()) {}
SerialFaultChannel::~SerialFaultChannel() = default;
SerialFaultChannel::SerialFaultChannel(SerialFaultChannel&&) noexcept = default;
SerialFaultChannel& SerialFaultChannel::operator=(SerialFaultChannel&&) noexcept = default;

void SerialFaultChannel::activate(std::size_t fault_index, const LinkFaultKind& kind, FaultRng rng,
                                  std::uint64_t at_us) {
  state_->activate(fault_index, kind, rng, at_us);
}

void SerialFaultChannel::deactivate(std::size_t fault_index, std::uint64_t /*at_us*/) {
  state_->deactivate(fault_index);
}

void SerialFaultChannel::push(std::uint64_t t_us, std::span<const std::uint8_t> bytes) {
  detail::ActiveLinkFaults& faults = state_->faults();
  LinkStats& stats = state_->stats();
  ++stats.units_sent;
  std::vector<std::uint8_t> data(bytes.begin(), bytes.end());
  if (faults.empty()) {
    // The common case of a healthy link: nothing to draw, so skip the bookkeeping.
    state_->deliver(t_us, t_us, std::move(data), {});
    return;
  }
  std::vector<bool> dropped(data.size(), false);
  // Every fault draws for this chunk before any outcome is applied (see ActiveLinkFaults).
  detail::apply_bit_errors(faults, data);
  const std::uint64_t bytes_dropped = detail::mark_dropped_bytes(faults, dropped);
  std::vector<std::uint8_t> garbage = faults.draw_garbage(false).bytes;
  const detail::UnitFate fate = faults.decide_unit();

  if (faults.disconnected()) {
    state_->lose_disconnected();
    return;
  }
  if (!garbage.empty()) {
    stats.garbage_bytes += garbage.size();
    state_->deliver_garbage(t_us, std::move(garbage));
  }
  if (!fate.dropped) {
    const std::uint64_t flipped = detail::flipped_bits(bytes, data, dropped);
    stats.bits_flipped += flipped;
    stats.bytes_dropped += bytes_dropped;
    stats.units_corrupted += flipped > 0 || bytes_dropped > 0 ? 1U : 0U;
  }
  if (bytes_dropped > 0) {
    detail::erase_marked(data, dropped);
  }
  state_->deliver(t_us, t_us, std::move(data), fate);
}

std::vector<SerialDelivery> SerialFaultChannel::pop(std::uint64_t t_us) { return state_->pop(t_us); }

std::optional<std::uint64_t> SerialFaultChannel::next_delivery_us() const {
  return state_->next_delivery_us();
}

const LinkStats& SerialFaultChannel::stats() const { return state_->stats(); }

}  // namespace hil::bench::faults
