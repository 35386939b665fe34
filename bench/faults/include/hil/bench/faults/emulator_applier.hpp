#pragma once
// The fault engine's plant and firmware state mapped onto the in-process emulator's knobs.
#include <cstdint>
#include <optional>
#include <string>

#include "hil/bench/faults/applier.hpp"
#include "hil/bench/faults/timeline.hpp"
#include "hil/emulator/emulator.hpp"

namespace hil::bench::faults {

class EmulatorFaultApplier final : public faults::FaultApplier {
 public:
  // `noise_scale` is the scenario's emulator.noise_scale, applied under every noise_scale fault.
  EmulatorFaultApplier(emulator::Emulator& emulator, double noise_scale)
      : emulator_(emulator), noise_scale_(noise_scale) {}

  void apply(const faults::PlantFaultState& state) override;
  void apply(const faults::FirmwareFaultState& state) override;

 private:
  emulator::Emulator& emulator_;
  double noise_scale_;
  std::uint32_t resets_done_ = 0;
};

// Why a run without the bench's protocol link (a replay feeding recorded commands straight to
// the emulator) cannot play this timeline (what and what to do), or nothing. Scenario runs play
// every fault.
[[nodiscard]] std::optional<std::string> unsupported_in_process(const faults::FaultTimeline& timeline);

}  // namespace hil::bench::faults
