#pragma once
// The link faults active on one channel direction, each with its own random stream, and the
// draws both channel kinds share. Every active fault makes the same number of draws for a unit
// whatever the other faults decide, so one fault never shifts another's randomness.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "hil/bench/faults/fault_spec.hpp"
#include "hil/bench/faults/rng.hpp"

namespace hil::bench::faults::detail {

struct ActiveLinkFault {
  std::size_t index = 0;
  LinkFaultKind kind;
  FaultRng rng;
  // bit_errors and drop_bytes: positions (bits or bytes) that pass before the next hit.
  std::uint64_t gap = 0;
};

// What the unit-level faults decided for one unit.
struct UnitFate {
  bool dropped = false;
  bool duplicated = false;
  bool held = false;
  std::uint64_t delay_us = 0;  // delay + jitter, plus the hold of a held unit
};

struct GarbageDraw {
  std::vector<std::uint8_t> bytes;
  std::vector<std::uint16_t> frame_ids;
};

class ActiveLinkFaults {
 public:
  void activate(std::size_t index, const LinkFaultKind& kind, FaultRng rng);
  void deactivate(std::size_t index);

  bool empty() const { return faults_.empty(); }
  bool disconnected() const;
  std::vector<ActiveLinkFault>& all() { return faults_; }

  // drop_frames, duplicates, reorder and delay: one set of draws per unit sent.
  UnitFate decide_unit();
  // garbage: the random bytes to insert before this unit (empty: none). With frame_ids, one
  // random standard identifier is drawn per 8 bytes too, for the CAN frames that carry them.
  GarbageDraw draw_garbage(bool frame_ids);

 private:
  std::vector<ActiveLinkFault> faults_;  // ordered by timeline index
};

// Visits the hit positions in [0, count) of a Bernoulli(probability) process whose state is
// `fault.gap`, and leaves the gap ready for the next call (the process continues across units).
template <class OnHit>
void for_each_hit(ActiveLinkFault& fault, double probability, std::uint64_t count, OnHit on_hit) {
  std::uint64_t pos = 0;
  while (fault.gap < count - pos) {
    pos += fault.gap;
    on_hit(pos);
    ++pos;
    fault.gap = fault.rng.geometric_gap(probability);
  }
  fault.gap -= count - pos;
}

}  // namespace hil::bench::faults::detail
