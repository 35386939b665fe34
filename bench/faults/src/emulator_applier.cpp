#include "hil/bench/faults/emulator_applier.hpp"


namespace hil::bench::faults {

void EmulatorFaultApplier::apply(const faults::PlantFaultState& state) {
  emulator_.plant().faults() = faults::plant_knobs(state, noise_scale_);
}

void EmulatorFaultApplier::apply(const faults::FirmwareFaultState& state) {
  // A reset that is still held boots when released; one of zero length reboots now.
  if (state.resets > resets_done_ && !state.held_in_reset) {
    emulator_.reset_firmware();
  }
  resets_done_ = state.resets;
  emulator_.set_held_in_reset(state.held_in_reset);
  emulator_.set_link_watchdog_tripped(state.link_watchdog_tripped);
}

std::optional<std::string> unsupported_in_process(const faults::FaultTimeline& timeline) {
  for (std::size_t i = 0; i < timeline.size(); ++i) {
    const faults::FaultEntry& entry = timeline[i];
    if (std::holds_alternative<faults::LinkFault>(entry.spec)) {
      return "fault " + std::to_string(i + 1) + " (" +
             std::string(faults::fault_kind_name(entry.spec)) +
             "): link faults act on the bench's protocol link, which a replay of recorded "
             "commands does not have; remove the entry or use `hilbench run`";
    }
  }
  return std::nullopt;
}

}  // namespace hil::bench::faults
