#pragma once
// One motor port: its mode, BEMF signal chain, position integrator, velocity PID and
// move-to-position profile. Pure logic; MotorControl decides when each piece runs.
#include <cstdint>

#include "hil/emulator/firmware/bemf_filter.hpp"
#include "hil/emulator/firmware/hardware.hpp"
#include "hil/emulator/firmware/move_to_position.hpp"
#include "hil/emulator/firmware/velocity_pid.hpp"

namespace hil::emulator::firmware {

enum class MotorMode : std::uint8_t {
  kOff = 0,             // coast
  kBrake = 1,           // short brake
  kPwm = 2,             // open-loop duty, no supply compensation
  kVelocity = 3,        // BEMF PID
  kMoveToPosition = 4,  // MTP profile on top of the velocity PID
};

struct BridgeOutput {
  BridgeState state = BridgeState::kCoast;
  std::int16_t duty_counts = 0;
};

class MotorChannel {
 public:
  // Mode setters: entering a different mode resets PID, profile and `done`.
  void set_off();
  void set_brake();
  void set_pwm(std::int16_t duty_counts);
  void set_velocity(std::int32_t target_counts);
  void set_position_goal(std::int32_t goal_ticks, std::int32_t speed_limit_counts);

  void set_gains(const PidGains& gains) { gains_ = gains; }
  void set_offset(std::int32_t offset_counts) { offset_counts_ = offset_counts; }
  void reset_position();
  // Speed Mode: the measurement is gone, reported BEMF is zero and position stays where it was.
  void drop_measurement();

  // One completed sampling window. Returns false when the guard discarded it.
  bool on_conversion(const std::int32_t (&raw_counts)[3], std::uint32_t now_us);
  // One controller refresh; the result is what the H-bridge must be set to.
  BridgeOutput control_update(std::uint32_t now_us, const PidLimits& limits);
  // OFF, BRAKE and PWM need no measurement, so commands to them take effect at once.
  bool is_open_loop() const;
  // True once after a move-to-position gave up (kMtpNoProgressUs without progress) and the
  // channel switched itself to BRAKE.
  bool take_abandoned_move();

  MotorMode mode() const { return mode_; }
  std::int32_t bemf_counts() const { return bemf_counts_; }
  std::int32_t position_ticks() const;
  bool done() const { return mode_ == MotorMode::kMoveToPosition && mtp_.done(); }
  const PidGains& gains() const { return gains_; }
  std::int32_t offset_counts() const { return offset_counts_; }
  BridgeOutput output() const { return output_; }
  float filtered_counts() const { return filter_.filtered_counts(); }
  float integral_counts() const { return pid_.integral_counts(); }

 private:
  void enter(MotorMode mode);
  float measured_dt_s(std::uint32_t now_us);
  BridgeOutput closed_loop(float target_counts, float dt_s, const PidLimits& limits);

  MotorMode mode_ = MotorMode::kOff;
  std::int16_t pwm_duty_counts_ = 0;
  std::int32_t velocity_target_counts_ = 0;
  MoveToPosition mtp_;
  VelocityPid pid_;
  PidGains gains_;
  BemfFilter filter_;
  std::int32_t offset_counts_ = 0;
  std::int32_t bemf_counts_ = 0;
  // v21 position: corrected BEMF integrated over time, kept in count-microseconds so the sum is
  // exact and deterministic; ticks = sum / 1e6, so ticks/s equals BEMF counts.
  std::int64_t position_count_us_ = 0;
  std::uint32_t last_conversion_us_ = 0;
  bool has_conversion_ = false;
  std::uint32_t last_control_us_ = 0;
  bool has_control_ = false;
  bool move_abandoned_ = false;
  BridgeOutput output_;
};

}  // namespace hil::emulator::firmware
