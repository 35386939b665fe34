#include "active_link_faults.hpp"

#include <algorithm>

#include "hil/protocol/can_frame.hpp"
#include "hil/bench/common/overloaded.hpp"

namespace hil::bench::faults::detail {

using common::Overloaded;

void ActiveLinkFaults::activate(std::size_t index, const LinkFaultKind& kind, FaultRng rng) {
  deactivate(index);
  ActiveLinkFault fault{index, kind, rng, 0};
  if (const auto* bits = std::get_if<BitErrors>(&kind)) {
    fault.gap = fault.rng.geometric_gap(bits->rate_per_bit);
  } else if (const auto* bytes = std::get_if<DropBytes>(&kind)) {
    fault.gap = fault.rng.geometric_gap(bytes->probability);
  }
  const auto at = std::lower_bound(
      faults_.begin(), faults_.end(), index,
      [](const ActiveLinkFault& f, std::size_t i) { return f.index < i; });
  faults_.insert(at, std::move(fault));
}

void ActiveLinkFaults::deactivate(std::size_t index) {
  std::erase_if(faults_, [index](const ActiveLinkFault& f) { return f.index == index; });
}

bool ActiveLinkFaults::disconnected() const {
  return std::any_of(faults_.begin(), faults_.end(), [](const ActiveLinkFault& f) {
    return std::holds_alternative<Disconnect>(f.kind);
  });
}

UnitFate ActiveLinkFaults::decide_unit() {
  UnitFate fate;
  for (ActiveLinkFault& f : faults_) {
    std::visit(Overloaded{
                   [&](const DropFrames& k) { fate.dropped |= f.rng.chance(k.probability); },
                   [&](const Duplicates& k) { fate.duplicated |= f.rng.chance(k.probability); },
                   [&](const Reorder& k) {
                     if (f.rng.chance(k.probability)) {
                       fate.held = true;
                       fate.delay_us += k.hold_us;
                     }
                   },
                   [&](const Delay& k) {
                     fate.delay_us += k.delay_us + f.rng.below(k.jitter_us + 1);
                   },
                   [](const auto&) {},
               },
               f.kind);
  }
  return fate;
}

GarbageDraw ActiveLinkFaults::draw_garbage(bool frame_ids) {
  GarbageDraw garbage;
  for (ActiveLinkFault& f : faults_) {
    const auto* k = std::get_if<Garbage>(&f.kind);
    if (k == nullptr || !f.rng.chance(k->probability)) {
      continue;
    }
    const std::uint64_t count = 1 + f.rng.below(k->max_bytes);
    for (std::uint64_t i = 0; i < count; ++i) {
      garbage.bytes.push_back(static_cast<std::uint8_t>(f.rng.next_u64() >> 56U));
    }
    for (std::uint64_t i = 0; frame_ids && i < count; i += hil::protocol::kCanMaxDataBytes) {
      garbage.frame_ids.push_back(
          static_cast<std::uint16_t>(f.rng.below(hil::protocol::kCanMaxStandardId + 1U)));
    }
  }
  return garbage;
}

}  // namespace hil::bench::faults::detail
