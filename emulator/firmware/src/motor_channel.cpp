#include "hil/emulator/firmware/motor_channel.hpp"

#include <cmath>

#include "hil/emulator/firmware/timing.hpp"

namespace hil::emulator::firmware {
namespace {

constexpr std::int64_t kMicrosPerSecond = 1000000;

// Zero duty leaves both direction pins LOW, which is a coast on the real board.
BridgeOutput drive(float duty_counts) {
  const auto rounded = static_cast<std::int16_t>(std::lround(duty_counts));
  if (rounded == 0) {
    return BridgeOutput{BridgeState::kCoast, 0};
  }
  return BridgeOutput{BridgeState::kDrive, rounded};
}

}  // namespace

void MotorChannel::enter(MotorMode mode) {
  if (mode == mode_) {
    return;
  }
  mode_ = mode;
  pid_.reset();
  mtp_.reset();
  has_control_ = false;
}

void MotorChannel::set_off() { enter(MotorMode::kOff); }

void MotorChannel::set_brake() { enter(MotorMode::kBrake); }

void MotorChannel::set_pwm(std::int16_t duty_counts) {
  enter(MotorMode::kPwm);
  pwm_duty_counts_ = duty_counts;
}

void MotorChannel::set_velocity(std::int32_t target_counts) {
  enter(MotorMode::kVelocity);
  velocity_target_counts_ = target_counts;
}

void MotorChannel::set_position_goal(std::int32_t goal_ticks, std::int32_t speed_limit_counts) {
  enter(MotorMode::kMoveToPosition);
  mtp_.set_goal(goal_ticks, speed_limit_counts);
}

void MotorChannel::reset_position() { position_count_us_ = 0; }

bool MotorChannel::take_abandoned_move() {
  const bool abandoned = move_abandoned_;
  move_abandoned_ = false;
  return abandoned;
}

void MotorChannel::drop_measurement() {
  filter_.reset();
  bemf_counts_ = 0;
  has_conversion_ = false;
}

std::int32_t MotorChannel::position_ticks() const {
  return static_cast<std::int32_t>(position_count_us_ / kMicrosPerSecond);
}

bool MotorChannel::on_conversion(const std::int32_t (&raw_counts)[3], std::uint32_t now_us) {
  const std::uint32_t dt_us = has_conversion_ ? now_us - last_conversion_us_ : kBemfMeasurePeriodUs;
  last_conversion_us_ = now_us;
  has_conversion_ = true;
  if (!filter_.accept(raw_counts)) {
    return false;
  }
  bemf_counts_ = filter_.corrected_counts(offset_counts_);
  position_count_us_ += static_cast<std::int64_t>(bemf_counts_) * dt_us;
  return true;
}

float MotorChannel::measured_dt_s(std::uint32_t now_us) {
  const float dt_s = has_control_ ? static_cast<float>(now_us - last_control_us_) * 1e-6F : 0.0F;
  last_control_us_ = now_us;
  has_control_ = true;
  return dt_s;
}

BridgeOutput MotorChannel::closed_loop(float target_counts, float dt_s, const PidLimits& limits) {
  const float error = target_counts - static_cast<float>(bemf_counts_);
  return drive(pid_.update(error, dt_s, gains_, limits));
}

bool MotorChannel::is_open_loop() const {
  return mode_ == MotorMode::kOff || mode_ == MotorMode::kBrake || mode_ == MotorMode::kPwm;
}

BridgeOutput MotorChannel::control_update(std::uint32_t now_us, const PidLimits& limits) {
  const float dt_s = measured_dt_s(now_us);
  switch (mode_) {
    case MotorMode::kOff:
      output_ = BridgeOutput{BridgeState::kCoast, 0};
      break;
    case MotorMode::kBrake:
      output_ = BridgeOutput{BridgeState::kShortBrake, 0};
      break;
    case MotorMode::kPwm:
      output_ = drive(pwm_duty_counts_);
      break;
    case MotorMode::kVelocity:
      output_ = closed_loop(static_cast<float>(velocity_target_counts_), dt_s, limits);
      break;
    case MotorMode::kMoveToPosition: {
      const MtpStep step = mtp_.step(position_ticks(), now_us);
      if (step.gave_up) {
        // The move ends as a MotorStop{brake} would end it; the host learns why from the Ack.
        enter(MotorMode::kBrake);
        move_abandoned_ = true;
        output_ = BridgeOutput{BridgeState::kShortBrake, 0};
        break;
      }
      if (step.clear_integral) {
        pid_.clear_integral();
      }
      output_ = step.brake ? BridgeOutput{BridgeState::kShortBrake, 0}
                           : closed_loop(step.velocity_target_counts, dt_s, limits);
      break;
    }
  }
  return output_;
}

}  // namespace hil::emulator::firmware
