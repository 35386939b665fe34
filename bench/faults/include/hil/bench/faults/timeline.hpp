#pragma once
// A scenario's fault timeline: which fault, from when, for how long. Times are simulated
// microseconds since the start of the run (real-time links: since the run started on the
// monotonic clock).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "hil/bench/faults/fault_spec.hpp"

namespace hil::bench::faults {

struct FaultStart {
  // Empty: the fault starts offset_us after the run starts. Otherwise it starts offset_us after
  // the first start of the mission step with this name.
  std::string step;
  std::uint64_t offset_us = 0;
};

struct FaultEntry {
  FaultSpec spec;
  FaultStart start;
  std::optional<std::uint64_t> duration_us;  // nothing: active until the end of the run
};

using FaultTimeline = std::vector<FaultEntry>;

}  // namespace hil::bench::faults
