#include "hil/bench/faults/can_fault_channel.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

#include "channel_core.hpp"
#include "hil/bench/faults/can_wire.hpp"

namespace hil::bench::faults {
namespace detail {

// Outcome of putting one frame on the bus.
struct Transmission {
  bool delivered = false;
  std::uint64_t end_us = 0;  // when the bus is free again
};

class CanChannelState : public ChannelCore<hil::protocol::CanFrame> {
 public:
  explicit CanChannelState(CanBusConfig config) : config_(config) {}

  Transmission transmit(std::uint64_t start_us, const hil::protocol::CanFrame& frame);
  std::uint64_t tx_free_us() const { return tx_free_us_; }
  std::uint32_t tec() const { return tec_; }
  // Nothing an error left behind: a frame sent now goes out at once and changes no state.
  bool healthy_and_idle(std::uint64_t t_us) const {
    return tec_ == 0 && !bus_off_until_us_ && tx_free_us_ <= t_us;
  }

 private:
  // Bit position in this attempt at which the first error is detected, or none.
  std::optional<std::uint32_t> first_error_bit(std::uint32_t frame_bits, std::uint8_t data_bytes);
  std::uint64_t bits_to_us(std::uint64_t bits) const {
    return (bits * 1'000'000U + config_.bitrate_bit_s - 1U) / config_.bitrate_bit_s;
  }

  CanBusConfig config_;
  std::uint32_t tec_ = 0;
  std::uint64_t tx_free_us_ = 0;
  std::optional<std::uint64_t> bus_off_until_us_;
};

std::optional<std::uint32_t> CanChannelState::first_error_bit(std::uint32_t frame_bits,
                                                              std::uint8_t data_bytes) {
  std::optional<std::uint32_t> first;
  const auto note = [&first](std::uint32_t bit) { first = first ? std::min(*first, bit) : bit; };
  for (ActiveLinkFault& f : faults().all()) {
    if (std::holds_alternative<BitErrors>(f.kind)) {
      // Only the first hit matters: the attempt stops there, so later positions are never sent.
      if (f.gap < frame_bits) {
        note(static_cast<std::uint32_t>(f.gap));
      }
    } else if (const auto* bytes = std::get_if<DropBytes>(&f.kind)) {
      bool lost = false;
      for_each_hit(f, bytes->probability, data_bytes, [&lost](std::uint64_t) { lost = true; });
      if (lost) {
        note(frame_bits - 1U);
      }
    }
  }
  // Advance every bit-error process by the bits actually sent in this attempt.
  const std::uint32_t sent = first ? *first + 1U : frame_bits;
  for (ActiveLinkFault& f : faults().all()) {
    if (const auto* bits = std::get_if<BitErrors>(&f.kind)) {
      if (f.gap < sent) {
        f.gap = f.rng.geometric_gap(bits->rate_per_bit);
      } else {
        f.gap -= sent;
      }
    }
  }
  return first;
}

Transmission CanChannelState::transmit(std::uint64_t start_us, const hil::protocol::CanFrame& frame) {
  LinkStats& s = stats();
  if (bus_off_until_us_) {
    if (start_us < *bus_off_until_us_) {
      ++s.can_frames_lost_bus_off;
      return {false, start_us};
    }
    bus_off_until_us_.reset();
    tec_ = 0;
  }
  const std::uint32_t frame_bits = can_frame_wire_bits(frame);
  std::uint64_t bus_bits = 0;
  for (;;) {
    const std::optional<std::uint32_t> error_bit = first_error_bit(frame_bits, frame.len);
    if (!error_bit) {
      tec_ = tec_ > 0 ? tec_ - 1U : 0U;
      tx_free_us_ = start_us + bits_to_us(bus_bits);
      return {true, tx_free_us_};
    }
    s.units_corrupted += bus_bits == 0 ? 1U : 0U;  // the frame's first spoiled attempt
    ++s.can_error_frames;
    bus_bits += *error_bit + 1U + kCanErrorFrameBits;
    tec_ += 8U;
    if (tec_ >= kCanBusOffTec) {
      ++s.can_bus_off_events;
      ++s.can_frames_lost_bus_off;
      tx_free_us_ = start_us + bits_to_us(bus_bits);
      bus_off_until_us_ = tx_free_us_ + config_.bus_off_restart_us;
      return {false, tx_free_us_};
    }
    if (config_.one_shot) {
      ++s.can_frames_lost_one_shot;
      tx_free_us_ = start_us + bits_to_us(bus_bits);
      return {false, tx_free_us_};
    }
    if (tec_ >= kCanErrorPassiveTec) {
      bus_bits += kCanSuspendTransmissionBits;
    }
    ++s.can_retransmissions;
  }
}

namespace {

// Packs garbage bytes into frames of up to 8 bytes, one drawn identifier per frame.
std::vector<hil::protocol::CanFrame> garbage_frames(const GarbageDraw& garbage) {
  std::vector<hil::protocol::CanFrame> frames;
  const std::vector<std::uint8_t>& bytes = garbage.bytes;
  for (std::size_t at = 0; at < bytes.size(); at += hil::protocol::kCanMaxDataBytes) {
    hil::protocol::CanFrame f;
    f.id = garbage.frame_ids[at / hil::protocol::kCanMaxDataBytes];
    f.len = static_cast<std::uint8_t>(
        std::min<std::size_t>(hil::protocol::kCanMaxDataBytes, bytes.size() - at));
    std::copy_n(bytes.begin() + static_cast<std::ptrdiff_t>(at), f.len, f.data);
    frames.push_back(f);
  }
  return frames;
}

}  // namespace
}  // namespace detail

CanFaultChannel::CanFaultChannel(CanBusConfig config)
    : state_(std::make_unique<detail::CanChannelState>(config)) {
  if (config.bitrate_bit_s == 0) {
    throw std::invalid_argument("CAN fault channel: bitrate_bit_s is 0; give the bus bitrate, "
                                "e.g. 1000000");
  }
}
CanFaultChannel::~CanFaultChannel() = default;
CanFaultChannel::CanFaultChannel(CanFaultChannel&&) noexcept = default;
CanFaultChannel& CanFaultChannel::operator=(CanFaultChannel&&) noexcept = default;

void CanFaultChannel::activate(std::size_t fault_index, const LinkFaultKind& kind, FaultRng rng,
                               std::uint64_t at_us) {
  state_->activate(fault_index, kind, rng, at_us);
}

void CanFaultChannel::deactivate(std::size_t fault_index, std::uint64_t /*at_us*/) {
  state_->deactivate(fault_index);
}

void CanFaultChannel::push(std::uint64_t t_us, const hil::protocol::CanFrame& frame) {
  detail::ActiveLinkFaults& faults = state_->faults();
  ++state_->stats().units_sent;
  if (faults.empty() && state_->healthy_and_idle(t_us)) {
    // The common case of a healthy bus: an error-free frame takes no time.
    state_->deliver(t_us, t_us, frame, {});
    return;
  }
  const detail::GarbageDraw garbage = faults.draw_garbage(true);
  const detail::UnitFate fate = faults.decide_unit();
  if (faults.disconnected()) {
    state_->lose_disconnected();
    return;
  }
  if (!garbage.bytes.empty()) {
    state_->stats().garbage_bytes += garbage.bytes.size();
    for (const hil::protocol::CanFrame& g : detail::garbage_frames(garbage)) {
      state_->deliver_garbage(t_us, g);
    }
  }
  const std::uint64_t start_us = std::max(t_us, state_->tx_free_us());
  const detail::Transmission tx = state_->transmit(start_us, frame);
  if (tx.delivered) {
    state_->deliver(t_us, tx.end_us, frame, fate);
  }
}

std::vector<CanDelivery> CanFaultChannel::pop(std::uint64_t t_us) { return state_->pop(t_us); }

std::optional<std::uint64_t> CanFaultChannel::next_delivery_us() const {
  return state_->next_delivery_us();
}

const LinkStats& CanFaultChannel::stats() const { return state_->stats(); }

std::uint32_t CanFaultChannel::transmit_error_count() const { return state_->tec(); }

}  // namespace hil::bench::faults
