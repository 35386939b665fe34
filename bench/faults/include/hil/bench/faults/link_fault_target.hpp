#pragma once
// What the fault engine needs from one direction of a link: switch a fault on and off at an
// exact time. SerialFaultChannel and CanFaultChannel implement it.
#include <cstddef>
#include <cstdint>

#include "hil/bench/faults/fault_spec.hpp"
#include "hil/bench/faults/rng.hpp"

namespace hil::bench::faults {

class LinkFaultTarget {
 public:
  virtual ~LinkFaultTarget() = default;
  // `fault_index` identifies the fault until deactivate(); `rng` is its own stream.
  virtual void activate(std::size_t fault_index, const LinkFaultKind& kind, FaultRng rng,
                        std::uint64_t at_us) = 0;
  virtual void deactivate(std::size_t fault_index, std::uint64_t at_us) = 0;
};

}  // namespace hil::bench::faults
