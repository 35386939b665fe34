#include "drive_unit.hpp"

#include <algorithm>
#include <cmath>

namespace hil::emulator::plant {
namespace {

double sign_of(double value) { return value > 0.0 ? 1.0 : (value < 0.0 ? -1.0 : 0.0); }

}  // namespace

DriveUnit::DriveUnit(const MotorConfig& motor, double wheel_radius_m)
    : motor_(motor),
      wheel_radius_m_(wheel_radius_m),
      back_emf_v_per_rad_s_(motor.ke_v_s_rad * motor.gear_ratio),
      torque_nm_per_a_(motor.kt_nm_a * motor.gear_ratio),
      inertia_kg_m2_(motor.rotor_inertia_kg_m2 * motor.gear_ratio * motor.gear_ratio +
                     motor.wheel_inertia_kg_m2),
      tau_electrical_s_(motor.inductance_h / motor.resistance_ohm),
      decay_cache_(kDecayEntries) {}

void DriveUnit::set_input(firmware::BridgeState state, double duty_fraction) {
  state_ = state;
  duty_fraction_ = duty_fraction;
}

double DriveUnit::average_current(double dt_s, double supply_v) {
  const double i0 = current_a_;
  double applied_v = 0.0;
  switch (state_) {
    case firmware::BridgeState::kDrive:
      applied_v = duty_fraction_ * supply_v;
      break;
    case firmware::BridgeState::kShortBrake:
      applied_v = 0.0;
      break;
    case firmware::BridgeState::kCoast:
      // Floating bridge: only the inductor's stored current flows, through the body diodes
      // against the supply, until it reaches zero; then the leads carry nothing.
      if (i0 == 0.0) {
        return 0.0;
      }
      applied_v = -sign_of(i0) * (supply_v + 2.0 * motor_.diode_drop_v);
      break;
  }
  const double tau = tau_electrical_s_;
  const double i_inf = (applied_v - back_emf_v()) / motor_.resistance_ohm;
  if (state_ == firmware::BridgeState::kCoast && i_inf * i0 < 0.0) {
    const double t_zero_s = tau * std::log(1.0 - i0 / i_inf);
    if (t_zero_s < dt_s) {
      current_a_ = 0.0;
      return (i_inf * t_zero_s + tau * i0) / dt_s;
    }
  }
  const double decay = decay_for(dt_s);
  current_a_ = i_inf + (i0 - i_inf) * decay;
  return i_inf + (i0 - i_inf) * tau * (1.0 - decay) / dt_s;
}

double DriveUnit::decay_for(double dt_s) {
  const auto slot = static_cast<std::size_t>(dt_s * 1e6 + 0.5) % kDecayEntries;
  DecayEntry& entry = decay_cache_[slot];
  if (entry.dt_s != dt_s) {
    entry = {dt_s, std::exp(-dt_s / tau_electrical_s_)};
  }
  return entry.decay;
}

double DriveUnit::traction(double omega_rad_s, const WheelContact& contact) const {
  const double rim_m_s = omega_rad_s * wheel_radius_m_ * contact.rim_projection;
  const double force_n = contact.slip_stiffness_n_s_m * (rim_m_s - contact.axis_speed_m_s);
  return std::clamp(force_n, -contact.force_limit_n, contact.force_limit_n);
}

double DriveUnit::next_omega(double dt_s, double drive_torque_nm,
                             const WheelContact& contact) const {
  const double lever_m = wheel_radius_m_ * contact.rim_projection;
  double direction = sign_of(omega_rad_s_);
  if (direction == 0.0) {
    const double torque_at_rest_nm = drive_torque_nm - lever_m * traction(0.0, contact);
    if (std::abs(torque_at_rest_nm) <= motor_.stiction_nm) {
      return 0.0;
    }
    direction = sign_of(torque_at_rest_nm);
  }
  const double inertia_rate = inertia_kg_m2_ / dt_s;
  const double momentum = inertia_rate * omega_rad_s_ + drive_torque_nm - motor_.coulomb_nm * direction;
  const double stiffness = contact.slip_stiffness_n_s_m;
  double omega = (momentum + lever_m * stiffness * contact.axis_speed_m_s) /
                 (inertia_rate + motor_.viscous_nm_s_rad + stiffness * lever_m * lever_m);
  const double force_n = stiffness * (omega * lever_m - contact.axis_speed_m_s);
  if (std::abs(force_n) > contact.force_limit_n) {
    const double saturated_n = sign_of(force_n) * contact.force_limit_n;
    omega = (momentum - lever_m * saturated_n) / (inertia_rate + motor_.viscous_nm_s_rad);
  }
  // Kinetic friction cannot reverse the wheel: it stops, and stiction decides the next interval.
  return omega * direction < 0.0 ? 0.0 : omega;
}

DriveUnit::StepResult DriveUnit::step(double dt_s, double supply_v, const WheelContact& contact,
                                      bool dead, bool blocked) {
  double current_avg_a = 0.0;
  if (dead) {
    current_a_ = 0.0;
  } else {
    current_avg_a = average_current(dt_s, supply_v);
  }
  omega_rad_s_ = blocked ? 0.0 : next_omega(dt_s, torque_nm_per_a_ * current_avg_a, contact);
  last_slip_m_s_ =
      omega_rad_s_ * wheel_radius_m_ * contact.rim_projection - contact.axis_speed_m_s;

  StepResult result;
  result.traction_n = traction(omega_rad_s_, contact);
  if (state_ == firmware::BridgeState::kDrive) {
    result.supply_current_a = duty_fraction_ * current_avg_a;
  } else if (state_ == firmware::BridgeState::kCoast) {
    result.supply_current_a = -std::abs(current_avg_a);  // flyback returns charge to the pack
  }
  return result;
}

LeadVoltages DriveUnit::leads(double supply_v, bool dead) const {
  if (dead) {
    return {};
  }
  switch (state_) {
    case firmware::BridgeState::kDrive:
      if (duty_fraction_ > 0.0) {
        return {supply_v, 0.0};
      }
      if (duty_fraction_ < 0.0) {
        return {0.0, supply_v};
      }
      return {};
    case firmware::BridgeState::kShortBrake:
      return {};
    case firmware::BridgeState::kCoast:
      break;
  }
  // While flyback current flows, one lead is clamped above the supply by a diode and the other
  // below ground (the ADC reads that as 0); afterwards the leads show the back-EMF.
  const double clamp_v = supply_v + motor_.diode_drop_v;
  if (current_a_ > 0.0) {
    return {0.0, clamp_v};
  }
  if (current_a_ < 0.0) {
    return {clamp_v, 0.0};
  }
  const double emf_v = back_emf_v();
  return emf_v >= 0.0 ? LeadVoltages{emf_v, 0.0} : LeadVoltages{0.0, -emf_v};
}

}  // namespace hil::emulator::plant
