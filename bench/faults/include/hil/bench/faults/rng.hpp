#pragma once
// The fault engine's random streams. Every fault draws from its own stream, derived from the
// scenario seed, the fault's index in the timeline and the link direction, so adding, removing
// or reordering other faults never shifts a fault's draws. The bits come from the project's
// shared generator (hil::emulator::Rng, xoshiro256** seeded through SplitMix64), so the same
// seed gives the same bits on every standard library; this class adds the fault streams and
// the gap between hits.
#include <cstdint>

#include "hil/emulator/rng.hpp"

namespace hil::bench::faults {

class FaultRng : public hil::emulator::Rng {
 public:
  explicit FaultRng(std::uint64_t seed) : Rng(seed) {}

  // The stream of fault `fault_index` on stream `stream_tag` (a link direction, or 0).
  static FaultRng for_fault(std::uint64_t scenario_seed, std::uint64_t fault_index,
                            std::uint64_t stream_tag);

  // Number of failures before the next success of a Bernoulli(p) process: how many bits (or
  // bytes) pass untouched before the next one is hit. Saturates at UINT64_MAX for p == 0.
  std::uint64_t geometric_gap(double probability);
};

}  // namespace hil::bench::faults
