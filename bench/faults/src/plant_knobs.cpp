#include "hil/bench/faults/applier.hpp"

#include "hil/stack/frames.hpp"

namespace hil::bench::faults {

emulator::plant::PlantFaults plant_knobs(const PlantFaultState& state, double noise_scale) {
  emulator::plant::PlantFaults knobs;
  knobs.port_permutation = state.port_permutation;
  knobs.motor_reversed = state.motor_reversed;
  knobs.motor_dead = state.motor_dead;
  for (std::size_t wheel = 0; wheel < knobs.wheel_blocked.size(); ++wheel) {
    knobs.wheel_blocked[wheel] = state.wheel_blocked[wheel];
  }
  knobs.bemf_glitch_probability = state.bemf_glitch_probability;
  knobs.noise_scale = noise_scale * state.noise_scale;
  knobs.imu_extra_bias_dps = stack::rad_to_deg(state.imu_yaw_rate_bias_rad_s);
  knobs.imu_yaw_sign_error = state.imu_yaw_sign_error;
  knobs.battery_voltage_drop_v = state.battery_voltage_drop_v;
  knobs.battery_extra_resistance_ohm = state.battery_extra_resistance_ohm;
  knobs.low_friction_patches_enabled = state.low_friction_patches_enabled;
  return knobs;
}

}  // namespace hil::bench::faults
