#pragma once

// The robot definition as the stack consumes it. Defaults are the reference stack's
// (docs/motion-stack.md); the YAML loader (robot_file.hpp) fills this from a robot file.

#include <array>
#include <cstdint>
#include <numbers>
#include <string>

#include "hil/stack/wheels.hpp"

namespace hil::stack {

struct Geometry {
  Drivetrain drivetrain = Drivetrain::mecanum;
  double wheel_radius_m = 0.0375;
  // Differential: left-right wheel spacing (docs/motion-stack.md's name). Mecanum: front-to-back.
  double wheelbase_m = 0.0;
  double track_width_m = 0.0;  // mecanum only: left-to-right
};

// Which unit the firmware's velocity target and BEMF readback are in.
enum class VelocityUnit : std::uint8_t {
  ticks_per_second,  // v21: position ticks are BEMF integrated over seconds
  ticks_per_sample,  // v17: BEMF summed once per BEMF sample, at sample_rate_hz
};

struct FirmwareUnits {
  VelocityUnit velocity_unit = VelocityUnit::ticks_per_second;
  double bemf_sample_rate_hz = 200.0;  // only used with ticks_per_sample
};

struct MotorCalibration {
  std::uint8_t port = 0;
  bool inverted = false;
  double ticks_to_rad = 0.0031;            // wheel radians per position tick
  std::int32_t bemf_offset_counts = 0;     // standstill offset sent to the firmware
};

struct EncoderFilter {
  double velocity_alpha = 0.5;                       // IIR weight of the new sample
  double jump_limit_rad = 5.0 * 2.0 * std::numbers::pi;  // per-tick delta above this is rejected
};

// One drive-layer axis: u = kS sign(ref) + kV ref + kA a_ref + kp e + ki int(e) - kd d(meas)/dt.
struct AxisGains {
  double ks = 0.0;
  double kv = 1.0;
  double ka = 0.0;
  double kp = 0.0;
  double ki = 0.0;
  double kd = 0.0;
  double derivative_alpha = 0.3;
};

struct PidGains {
  double kp = 0.0;
  double ki = 0.0;
  double kd = 0.0;
  double integral_limit = 10.0;
  double integral_deadband = 0.01;
  double derivative_alpha = 0.3;
  double output_limit = 10.0;
};

struct MotionGains {
  PidGains distance{2.0, 0.0, 0.5};
  PidGains heading{2.0, 0.0, 0.3};
  double velocity_feedforward = 1.0;
  double cross_track_kp_per_s = 2.0;  // lateral correction speed per metre off the line
};

struct MotionLimits {
  double max_speed_m_s = 0.2;
  double acceleration_m_s2 = 0.4;
  double deceleration_m_s2 = 0.0;  // 0: same as acceleration
  double max_turn_rate_rad_s = 2.0;
  double turn_acceleration_rad_s2 = 4.0;
  double turn_deceleration_rad_s2 = 0.0;  // 0: same as turn acceleration
  double max_wheel_speed_rad_s = 4.4;
};

struct Completion {
  double distance_tolerance_m = 0.002;
  double velocity_tolerance_m_s = 0.02;
  double angle_tolerance_rad = 0.035;
  double yaw_rate_tolerance_rad_s = 0.05;
  double settle_s = 0.1;
};

// Timeout and stall guards of every primitive (the reference stack has neither).
struct Guards {
  double timeout_scale = 2.0;      // timeout = scale * planned profile duration + margin
  double timeout_margin_s = 1.0;
  double open_ended_timeout_s = 30.0;  // for until= steps, which have no planned duration
  double stall_speed_ratio = 0.2;  // measured below this fraction of commanded counts as stalled
  double stall_min_speed_m_s = 0.03;
  double stall_min_turn_rate_rad_s = 0.2;
  double stall_duration_s = 0.3;
  // How fast the travel-speed estimate the stall guard judges returns from the accelerometer's
  // account to the wheels' (velocity_observer.hpp).
  double stall_observer_time_constant_s = 10.0;
  // Standstill before the mission in which the accelerometer's bias is measured
  // (accel_calibration.hpp); 0 measures nothing and trusts the accelerometer as it reads.
  double accel_calibration_s = 0.2;
};

struct SpeedModeSettings {
  double ack_timeout_s = 0.5;
};

struct RobotConfig {
  std::string name;
  Geometry geometry;
  FirmwareUnits firmware;
  // One motor per wheel of geometry.drivetrain.
  Wheels<MotorCalibration> motors = MecanumWheels<MotorCalibration>{};
  EncoderFilter encoder;
  std::array<AxisGains, 3> drive{};  // vx, vy, wz
  MotionGains motion;
  MotionLimits limits;
  Completion completion;
  Guards guards;
  SpeedModeSettings speed_mode;
  double control_period_s = 0.01;
};

}  // namespace hil::stack
