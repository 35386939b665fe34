#include "hil/emulator/firmware/motor_control.hpp"

#include <cmath>

#include "hil/emulator/firmware/timing.hpp"

namespace hil::emulator::firmware {
namespace {

bool finite_non_negative(float value) { return std::isfinite(value) && value >= 0.0F; }

}  // namespace

MotorControl::MotorControl(Hardware& hardware, bool speed_mode_at_boot) : hardware_(hardware) {
  reset(speed_mode_at_boot);
}

void MotorControl::reset(bool speed_mode) {
  channels_ = {};
  limits_ = PidLimits{};
  speed_mode_ = speed_mode;
  next_slot_us_ = hardware_.micros();
  next_port_ = 0;
  window_active_ = false;
  samples_taken_ = 0;
  aborted_cycles_ = 0;
  discarded_samples_ = 0;
  cycle_outcomes_ = {};
  for (std::uint8_t port = 0; port < kMotorPorts; ++port) {
    apply(port);
  }
}

std::uint32_t MotorControl::sample_due_us() const {
  return window_start_us_ + kBemfSettleUs + kBemfSampleSpacingUs * samples_taken_;
}

std::uint32_t MotorControl::next_event_us() const {
  return window_active_ ? sample_due_us() : next_slot_us_;
}

void MotorControl::service() {
  const std::uint32_t now = hardware_.micros();
  // Each pass handles the earliest due event; a window's samples always fall before the next
  // slot, so handling the window first keeps events in time order even after a late call.
  for (;;) {
    if (window_active_ && time_reached(now, sample_due_us())) {
      take_sample(now);
    } else if (!window_active_ && time_reached(now, next_slot_us_)) {
      start_slot(now);
    } else {
      return;
    }
  }
}

void MotorControl::start_slot(std::uint32_t now_us) {
  next_slot_us_ += kBemfSlotPeriodUs;
  if (time_reached(now_us, next_slot_us_)) {
    next_slot_us_ = now_us + kBemfSlotPeriodUs;  // resynchronise after a stall, do not burst
  }
  if (speed_mode_) {
    update_all(now_us);
    return;
  }
  window_port_ = next_port_;
  next_port_ = static_cast<std::uint8_t>((next_port_ + 1) % kMotorPorts);
  window_active_ = true;
  window_start_us_ = now_us;
  samples_taken_ = 0;
  // Both pins LOW, duty kept: the terminals float and show the back-EMF.
  hardware_.set_bridge(window_port_, BridgeState::kCoast, channels_[window_port_].output().duty_counts);
}

void MotorControl::take_sample(std::uint32_t now_us) {
  if (now_us - window_start_us_ > kBemfCycleAbortUs) {
    ++aborted_cycles_;
    cycle_outcomes_[window_port_] = CycleOutcome::kAborted;
    end_window();
    return;
  }
  const TerminalSample sample = hardware_.read_terminals(window_port_);
  raw_counts_[samples_taken_] =
      static_cast<std::int32_t>(sample.high_counts) - static_cast<std::int32_t>(sample.low_counts);
  ++samples_taken_;
  if (samples_taken_ == kBemfSamplesPerWindow) {
    finish_window(now_us);
  }
}

void MotorControl::finish_window(std::uint32_t now_us) {
  const bool accepted = channels_[window_port_].on_conversion(raw_counts_, now_us);
  cycle_outcomes_[window_port_] = accepted ? CycleOutcome::kMeasured : CycleOutcome::kDiscarded;
  if (!accepted) {
    ++discarded_samples_;
  }
  end_window();
  update_all(now_us);
}

void MotorControl::end_window() {
  window_active_ = false;
  samples_taken_ = 0;
  for (std::int32_t& raw : raw_counts_) {
    raw = 0;
  }
  apply(window_port_);
}

void MotorControl::update_all(std::uint32_t now_us) {
  for (std::uint8_t port = 0; port < kMotorPorts; ++port) {
    channels_[port].control_update(now_us, limits_);
    apply(port);
  }
}

void MotorControl::apply(std::uint8_t port) {
  const BridgeOutput output = channels_[port].output();
  hardware_.set_bridge(port, output.state, output.duty_counts);
}

void MotorControl::apply_if_open_loop(std::uint8_t port) {
  if (!channels_[port].is_open_loop() || (window_active_ && window_port_ == port)) {
    return;
  }
  channels_[port].control_update(hardware_.micros(), limits_);
  apply(port);
}

CommandResult MotorControl::set_off(std::uint8_t port) {
  if (port >= kMotorPorts) {
    return CommandResult::kInvalidPort;
  }
  channels_[port].set_off();
  apply_if_open_loop(port);
  return CommandResult::kOk;
}

CommandResult MotorControl::set_brake(std::uint8_t port) {
  if (port >= kMotorPorts) {
    return CommandResult::kInvalidPort;
  }
  channels_[port].set_brake();
  apply_if_open_loop(port);
  return CommandResult::kOk;
}

CommandResult MotorControl::set_pwm(std::uint8_t port, std::int16_t duty_counts) {
  if (port >= kMotorPorts) {
    return CommandResult::kInvalidPort;
  }
  if (duty_counts < -kMaxDutyCounts || duty_counts > kMaxDutyCounts) {
    return CommandResult::kOutOfRange;
  }
  channels_[port].set_pwm(duty_counts);
  apply_if_open_loop(port);
  return CommandResult::kOk;
}

CommandResult MotorControl::set_velocity(std::uint8_t port, std::int32_t target_counts) {
  if (port >= kMotorPorts) {
    return CommandResult::kInvalidPort;
  }
  if (target_counts < -kMaxBemfTargetCounts || target_counts > kMaxBemfTargetCounts) {
    return CommandResult::kOutOfRange;
  }
  if (speed_mode_) {
    return CommandResult::kRefusedInSpeedMode;
  }
  channels_[port].set_velocity(target_counts);
  return CommandResult::kOk;
}

CommandResult MotorControl::set_position_goal(std::uint8_t port, std::int32_t goal_ticks,
                                              std::int32_t speed_limit_counts) {
  if (port >= kMotorPorts) {
    return CommandResult::kInvalidPort;
  }
  if (speed_limit_counts > kMaxBemfTargetCounts) {
    return CommandResult::kOutOfRange;
  }
  if (speed_mode_) {
    return CommandResult::kRefusedInSpeedMode;
  }
  channels_[port].set_position_goal(goal_ticks, speed_limit_counts);
  return CommandResult::kOk;
}

CommandResult MotorControl::set_gains(std::uint8_t port, const PidGains& gains) {
  if (port >= kMotorPorts) {
    return CommandResult::kInvalidPort;
  }
  if (!finite_non_negative(gains.kp) || !finite_non_negative(gains.ki_per_s) ||
      !finite_non_negative(gains.kd_s)) {
    return CommandResult::kOutOfRange;
  }
  channels_[port].set_gains(gains);
  return CommandResult::kOk;
}

CommandResult MotorControl::set_limits(const PidLimits& limits) {
  const auto max_counts = static_cast<float>(kMaxDutyCounts);
  if (!std::isfinite(limits.output_counts) || limits.output_counts <= 0.0F ||
      limits.output_counts > max_counts || !finite_non_negative(limits.integral_counts) ||
      limits.integral_counts > max_counts) {
    return CommandResult::kOutOfRange;
  }
  limits_ = limits;
  return CommandResult::kOk;
}

CommandResult MotorControl::set_offset(std::uint8_t port, std::int32_t offset_counts) {
  if (port >= kMotorPorts) {
    return CommandResult::kInvalidPort;
  }
  if (offset_counts < -kMaxBemfTargetCounts || offset_counts > kMaxBemfTargetCounts) {
    return CommandResult::kOutOfRange;
  }
  channels_[port].set_offset(offset_counts);
  return CommandResult::kOk;
}

CommandResult MotorControl::reset_position(std::uint8_t port) {
  if (port >= kMotorPorts) {
    return CommandResult::kInvalidPort;
  }
  channels_[port].reset_position();
  return CommandResult::kOk;
}

void MotorControl::set_speed_mode(bool enabled) {
  if (enabled == speed_mode_) {
    return;
  }
  speed_mode_ = enabled;
  if (window_active_) {
    end_window();
  }
  for (std::uint8_t port = 0; port < kMotorPorts; ++port) {
    channels_[port].drop_measurement();
    if (enabled && !channels_[port].is_open_loop()) {
      channels_[port].set_off();
      apply_if_open_loop(port);
    }
  }
}

void MotorControl::coast_all() {
  for (std::uint8_t port = 0; port < kMotorPorts; ++port) {
    channels_[port].set_off();
    channels_[port].control_update(hardware_.micros(), limits_);
    apply(port);
  }
}

}  // namespace hil::emulator::firmware
