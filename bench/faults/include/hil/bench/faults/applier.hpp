#pragma once
// The effective plant and firmware fault state the engine derives from the active faults, and
// the interface the runner implements over the emulator to apply it. The engine hands over the
// whole state whenever it changes, so the runner maps one struct onto the plant's knobs and
// never has to combine overlapping faults itself.
#include <array>
#include <cstdint>

#include "hil/emulator/firmware/hardware.hpp"
#include "hil/emulator/plant/faults.hpp"

namespace hil::bench::faults {

inline constexpr std::uint8_t kFaultMaxWheels = 4;

struct PlantFaultState {
  // Port p behaves as if plugged into the socket of port port_permutation[p].
  std::array<std::uint8_t, emulator::firmware::kMotorPorts> port_permutation = {0, 1, 2, 3};
  std::array<bool, emulator::firmware::kMotorPorts> motor_reversed{};
  std::array<bool, emulator::firmware::kMotorPorts> motor_dead{};
  std::array<bool, kFaultMaxWheels> wheel_blocked{};
  double bemf_glitch_probability = 0.0;  // extra, on top of the plant's configured rate
  double noise_scale = 1.0;
  double imu_yaw_rate_bias_rad_s = 0.0;  // extra, CCW positive
  bool imu_yaw_sign_error = false;
  double battery_voltage_drop_v = 0.0;
  double battery_extra_resistance_ohm = 0.0;
  // The map's patches are permanent unless the timeline schedules low_friction_patch faults:
  // then they exist only while one is active.
  bool low_friction_patches_enabled = true;

  bool operator==(const PlantFaultState&) const = default;
};

struct FirmwareFaultState {
  bool held_in_reset = false;
  // Resets requested so far: the runner resets the firmware whenever this grows (a reset of
  // zero duration never shows as held_in_reset).
  std::uint32_t resets = 0;
  bool link_watchdog_tripped = false;

  bool operator==(const FirmwareFaultState&) const = default;
};

class FaultApplier {
 public:
  virtual ~FaultApplier() = default;
  virtual void apply(const PlantFaultState& state) = 0;
  virtual void apply(const FirmwareFaultState& state) = 0;
};

// The emulator's plant knobs for `state`, the same in process and for a spawned hilemu;
// `noise_scale` is the scenario's emulator.noise_scale, applied under every noise_scale fault.
[[nodiscard]] emulator::plant::PlantFaults plant_knobs(const PlantFaultState& state, double noise_scale);

}  // namespace hil::bench::faults
