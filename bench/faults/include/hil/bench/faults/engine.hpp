#pragma once
// The fault engine the scenario runner drives: the scheduler, the per-fault random streams,
// the link channels of both directions and the plant/firmware applier, kept in step.
//
// Per tick: step_started() when a mission step begins, then advance_to(now) before any link
// traffic at `now`; record the returned events as trace markers; finish(end) at the end.
#include <cstdint>
#include <string_view>
#include <vector>

#include "hil/bench/faults/applier.hpp"
#include "hil/bench/faults/link_fault_target.hpp"
#include "hil/bench/faults/scheduler.hpp"
#include "hil/bench/faults/timeline.hpp"

namespace hil::bench::faults {

// Stream tags: each direction of a link fault draws from its own stream.
inline constexpr std::uint64_t kHostToFirmwareStream = 1;
inline constexpr std::uint64_t kFirmwareToHostStream = 2;

struct FaultLinks {
  LinkFaultTarget* host_to_fw = nullptr;  // what the bench sends
  LinkFaultTarget* fw_to_host = nullptr;  // what the bench receives
};

class FaultEngine {
 public:
  // Throws std::invalid_argument naming the fault (index and kind) when an entry is invalid
  // or the timeline has link faults but no link channels are given. Applies the initial
  // (healthy) plant and firmware state at once.
  FaultEngine(FaultTimeline timeline, std::uint64_t scenario_seed, FaultApplier& applier,
              FaultLinks links);

  void step_started(std::string_view name, std::uint64_t t_us);
  std::vector<FaultEvent> advance_to(std::uint64_t t_us);
  std::vector<FaultEvent> finish(std::uint64_t t_us);

  const FaultScheduler& scheduler() const { return scheduler_; }
  const PlantFaultState& plant_state() const { return plant_state_; }
  const FirmwareFaultState& firmware_state() const { return firmware_state_; }

 private:
  std::vector<FaultEvent> apply(std::vector<FaultEvent> events);
  void apply_link(std::size_t index, const LinkFault& fault, const FaultEvent& event);

  FaultScheduler scheduler_;
  std::uint64_t seed_;
  FaultApplier& applier_;
  FaultLinks links_;
  PlantFaultState plant_state_;
  FirmwareFaultState firmware_state_;
  std::uint32_t resets_ = 0;
};

// The combined effect of the active faults. Overlapping faults of one kind add up (biases,
// voltage drops, resistances), multiply (noise scale), combine as independent events (glitch
// probabilities) or hold if any holds (reversed, dead, blocked, sign error); port swaps
// compose in timeline order.
PlantFaultState plant_fault_state(const FaultTimeline& timeline, const FaultScheduler& scheduler);

}  // namespace hil::bench::faults
