#pragma once
// One DC gear motor, its gearbox and its wheel: motor current and wheel speed, integrated over
// arbitrary intervals with the bridge input held constant.
//
// Current: exact exponential solution of L di/dt = V - R i - e with the wheel speed held over
// the interval; L/R (0.25 ms by default) is shorter than most intervals, so an explicit update
// would be unstable, and the exact solution also resolves the current decay after a coast
// starts (what the firmware's 500 us settle waits out). Wheel: implicit Euler on viscous and
// traction-slip terms (both stiff), Coulomb friction with stiction handled as a stop condition.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "hil/emulator/firmware/hardware.hpp"
#include "hil/emulator/plant/config.hpp"

namespace hil::emulator::plant {

// The ground contact seen by the wheel along its traction axis over one physics step, frozen
// from the chassis state at the step's start. A lifted wheel has zero stiffness and force.
struct WheelContact {
  double axis_speed_m_s = 0.0;      // contact point velocity along the traction axis
  double rim_projection = 1.0;      // wheel forward direction projected on the traction axis
  double slip_stiffness_n_s_m = 0.0;
  double force_limit_n = 0.0;
};

// Terminal voltages at the motor leads, lead A positive when the motor drives forward.
struct LeadVoltages {
  double a_v = 0.0;
  double b_v = 0.0;
};

class DriveUnit {
 public:
  DriveUnit() = default;
  DriveUnit(const MotorConfig& motor, double wheel_radius_m);

  // duty_fraction is signed, already in this motor's own sense (wiring applied).
  void set_input(firmware::BridgeState state, double duty_fraction);

  struct StepResult {
    double traction_n = 0.0;        // force on the chassis along the traction axis
    double supply_current_a = 0.0;  // drawn from the battery, averaged over the interval
  };
  StepResult step(double dt_s, double supply_v, const WheelContact& contact, bool dead,
                  bool blocked);

  LeadVoltages leads(double supply_v, bool dead) const;
  double back_emf_v() const { return back_emf_v_per_rad_s_ * omega_rad_s_; }

  double omega_rad_s() const { return omega_rad_s_; }
  double current_a() const { return current_a_; }
  firmware::BridgeState state() const { return state_; }
  double duty_fraction() const { return duty_fraction_; }
  double last_slip_m_s() const { return last_slip_m_s_; }

  template <typename Hasher>
  void hash_into(Hasher& hasher) const {
    hasher.add(current_a_);
    hasher.add(omega_rad_s_);
    hasher.add(duty_fraction_);
    hasher.add(state_);
    hasher.add(last_slip_m_s_);
  }

 private:
  double average_current(double dt_s, double supply_v);
  double next_omega(double dt_s, double drive_torque_nm, const WheelContact& contact) const;
  double traction(double omega_rad_s, const WheelContact& contact) const;

  MotorConfig motor_{};
  double wheel_radius_m_ = 0.0;
  double back_emf_v_per_rad_s_ = 0.0;   // wheel side: ke * gear ratio
  double torque_nm_per_a_ = 0.0;        // wheel side: kt * gear ratio
  double inertia_kg_m2_ = 0.0;          // wheel side: rotor * ratio^2 + wheel
  double tau_electrical_s_ = 0.0;
  // exp(-dt/tau) by step length, direct-mapped on whole microseconds (every segment of a 1 ms
  // physics step has its own entry): a mission's segments take a few dozen lengths, in turn, and
  // one exp per wheel and segment was 4 % of the in-process loop (callgrind). An entry holds its
  // exact dt, so a hit returns what the exp would, and traces do not change.
  struct DecayEntry {
    double dt_s = -1.0;
    double decay = 0.0;
  };
  static constexpr std::size_t kDecayEntries = 1024;
  double decay_for(double dt_s);
  std::vector<DecayEntry> decay_cache_;

  firmware::BridgeState state_ = firmware::BridgeState::kCoast;
  double duty_fraction_ = 0.0;
  double current_a_ = 0.0;
  double omega_rad_s_ = 0.0;
  double last_slip_m_s_ = 0.0;
};

}  // namespace hil::emulator::plant
