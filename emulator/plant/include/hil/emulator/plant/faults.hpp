#pragma once
// Run-time fault knobs of the plant. The bench's fault timeline writes these between advance()
// calls; every knob's neutral value is the default, so a default-constructed PlantFaults is a
// healthy robot. Motor and sensing faults are indexed by firmware port, wheel faults by wheel.
#include <array>
#include <cstdint>

#include "hil/emulator/firmware/hardware.hpp"
#include "hil/emulator/plant/config.hpp"

namespace hil::emulator::plant {

struct PlantFaults {
  // Port p behaves as if plugged into the socket of port port_permutation[p] (identity: healthy).
  std::array<std::uint8_t, firmware::kMotorPorts> port_permutation = {0, 1, 2, 3};
  std::array<bool, firmware::kMotorPorts> motor_reversed{};   // leads swapped on top of wiring
  std::array<bool, firmware::kMotorPorts> motor_dead{};       // open winding: no current, no BEMF
  std::array<bool, kMaxWheels> wheel_blocked{};               // gearbox jammed: wheel cannot turn
  double bemf_glitch_probability = 0.0;                       // added to the configured rate
  double noise_scale = 1.0;                                   // multiplies every sensor noise
  double imu_extra_bias_dps = 0.0;
  bool imu_yaw_sign_error = false;                            // board z axis reported negated
  double battery_extra_resistance_ohm = 0.0;                  // aged pack: deeper sag under load
  double battery_voltage_drop_v = 0.0;                        // discharged pack
  bool low_friction_patches_enabled = true;                   // the map's patches take effect
};

}  // namespace hil::emulator::plant
