#include "hil/stack/robot_file.hpp"

#include <map>

#include "hil/config/fields.hpp"

namespace hil::stack {
namespace {

using hil::config::Fields;
using hil::config::Range;

constexpr config::FileKind kRobotFile{"robot file", "docs/robot-file.md", {}};
const RobotConfig kDefaults{};
// The BemfOffset message's range (protocol/SPEC.md); standstill offsets are typically 20-40.
constexpr std::int64_t kMaxBemfOffsetCounts = 500;

void read_geometry(Fields r, Geometry& g) {
  g.wheel_radius_m = r.quantity("wheel_radius", "m", Range::positive);
  g.wheelbase_m = r.quantity("wheelbase", "m", Range::positive);
  if (g.drivetrain == Drivetrain::mecanum) {
    g.track_width_m = r.quantity("track_width", "m", Range::positive);
  }
  r.finish();
}

void read_firmware(Fields r, FirmwareUnits& f) {
  const std::string unit = r.choice("velocity_unit", {"ticks_per_second", "ticks_per_sample"},
                                    std::string("ticks_per_second"));
  f.velocity_unit =
      unit == "ticks_per_second" ? VelocityUnit::ticks_per_second : VelocityUnit::ticks_per_sample;
  f.bemf_sample_rate_hz = r.quantity("bemf_sample_rate", "Hz", Range::positive,
                                     kDefaults.firmware.bemf_sample_rate_hz);
  r.finish();
}

void read_motors(Fields r, RobotConfig& c) {
  std::map<std::int64_t, std::string> port_owner;
  c.motors = make_wheels<MotorCalibration>(c.geometry.drivetrain, [&](auto id) {
    const std::string wheel(to_string(id));
    const bool present = r.has(wheel);
    Fields m = r.child(wheel, "motors.<wheel>");
    if (!present) {
      r.fail(wheel, "missing motor '" + wheel + "'; this drivetrain needs one entry per wheel (" +
                        "see docs/robot-file.md, motors)");
    }
    MotorCalibration motor;
    const std::int64_t port = m.integer("port", 0, 3);
    if (auto [it, inserted] = port_owner.emplace(port, wheel); !inserted) {
      m.fail("port", "port " + std::to_string(port) + " is already used by motor '" + it->second +
                         "'; give each motor its own port");
    }
    motor.port = static_cast<std::uint8_t>(port);
    motor.inverted = m.boolean("inverted", false);
    motor.ticks_to_rad = m.quantity("ticks_to_rad", "rad/tick", Range::positive);
    motor.bemf_offset_counts = static_cast<std::int32_t>(
        m.whole_quantity("bemf_offset", "counts", 0, kMaxBemfOffsetCounts, 0));
    m.finish();
    return motor;
  });
  r.finish();
}

void read_encoder(Fields r, EncoderFilter& e) {
  e.velocity_alpha =
      r.number("velocity_alpha", Range::unit_interval, kDefaults.encoder.velocity_alpha);
  e.jump_limit_rad = r.quantity("jump_limit", "rad", Range::positive,
                                kDefaults.encoder.jump_limit_rad);
  r.finish();
}

void read_axis(Fields r, AxisGains& a, const AxisGains& d, std::string_view velocity_unit) {
  a.ks = r.quantity("ks", velocity_unit, Range::non_negative, d.ks);
  a.kv = r.number("kv", Range::any, d.kv);
  a.ka = r.number("ka", Range::any, d.ka);
  a.kp = r.number("kp", Range::non_negative, d.kp);
  a.ki = r.number("ki", Range::non_negative, d.ki);
  a.kd = r.number("kd", Range::non_negative, d.kd);
  a.derivative_alpha = r.number("derivative_alpha", Range::unit_interval, d.derivative_alpha);
  r.finish();
}

void read_drive(Fields r, std::array<AxisGains, 3>& drive) {
  read_axis(r.child("vx", "drive.<axis>"), drive[0], kDefaults.drive[0], "m/s");
  read_axis(r.child("vy", "drive.<axis>"), drive[1], kDefaults.drive[1], "m/s");
  read_axis(r.child("wz", "drive.<axis>"), drive[2], kDefaults.drive[2], "rad/s");
  r.finish();
}

void read_pid(Fields r, PidGains& p, const PidGains& d) {
  p.kp = r.number("kp", Range::non_negative, d.kp);
  p.ki = r.number("ki", Range::non_negative, d.ki);
  p.kd = r.number("kd", Range::non_negative, d.kd);
  p.integral_limit = r.number("integral_limit", Range::non_negative, d.integral_limit);
  p.integral_deadband = r.number("integral_deadband", Range::non_negative, d.integral_deadband);
  p.derivative_alpha = r.number("derivative_alpha", Range::unit_interval, d.derivative_alpha);
  p.output_limit = r.number("output_limit", Range::positive, d.output_limit);
  r.finish();
}

void read_motion(Fields r, MotionGains& m) {
  const MotionGains& d = kDefaults.motion;
  read_pid(r.child("distance_pid", "motion.<pid>"), m.distance, d.distance);
  read_pid(r.child("heading_pid", "motion.<pid>"), m.heading, d.heading);
  m.velocity_feedforward = r.number("velocity_feedforward", Range::non_negative,
                                    d.velocity_feedforward);
  m.cross_track_kp_per_s = r.number("cross_track_gain", Range::non_negative,
                                    d.cross_track_kp_per_s);
  r.finish();
}

void read_limits(Fields r, MotionLimits& l) {
  const MotionLimits& d = kDefaults.limits;
  l.max_speed_m_s = r.quantity("max_speed", "m/s", Range::positive, d.max_speed_m_s);
  l.acceleration_m_s2 =
      r.quantity("acceleration", "m/s^2", Range::positive, d.acceleration_m_s2);
  l.deceleration_m_s2 = r.quantity("deceleration", "m/s^2", Range::non_negative,
                                   d.deceleration_m_s2);
  l.max_turn_rate_rad_s = r.quantity("max_turn_rate", "rad/s", Range::positive,
                                     d.max_turn_rate_rad_s);
  l.turn_acceleration_rad_s2 = r.quantity("turn_acceleration", "rad/s^2",
                                          Range::positive, d.turn_acceleration_rad_s2);
  l.turn_deceleration_rad_s2 = r.quantity("turn_deceleration", "rad/s^2",
                                          Range::non_negative, d.turn_deceleration_rad_s2);
  l.max_wheel_speed_rad_s = r.quantity("max_wheel_speed", "rad/s",
                                       Range::positive, d.max_wheel_speed_rad_s);
  r.finish();
}

void read_completion(Fields r, Completion& c) {
  const Completion& d = kDefaults.completion;
  c.distance_tolerance_m = r.quantity("distance_tolerance", "m", Range::positive,
                                      d.distance_tolerance_m);
  c.velocity_tolerance_m_s = r.quantity("velocity_tolerance", "m/s", Range::positive,
                                        d.velocity_tolerance_m_s);
  c.angle_tolerance_rad =
      r.quantity("angle_tolerance", "rad", Range::positive, d.angle_tolerance_rad);
  c.yaw_rate_tolerance_rad_s = r.quantity("yaw_rate_tolerance", "rad/s",
                                          Range::positive, d.yaw_rate_tolerance_rad_s);
  c.settle_s = r.quantity("settle", "s", Range::non_negative, d.settle_s);
  r.finish();
}

void read_guards(Fields r, Guards& g) {
  const Guards& d = kDefaults.guards;
  g.timeout_scale = r.number("timeout_scale", Range::positive, d.timeout_scale);
  g.timeout_margin_s =
      r.quantity("timeout_margin", "s", Range::non_negative, d.timeout_margin_s);
  g.open_ended_timeout_s = r.quantity("open_ended_timeout", "s", Range::positive,
                                      d.open_ended_timeout_s);
  g.stall_speed_ratio = r.number("stall_speed_ratio", Range::unit_interval, d.stall_speed_ratio);
  g.stall_min_speed_m_s =
      r.quantity("stall_min_speed", "m/s", Range::positive, d.stall_min_speed_m_s);
  g.stall_min_turn_rate_rad_s = r.quantity("stall_min_turn_rate", "rad/s",
                                           Range::positive, d.stall_min_turn_rate_rad_s);
  g.stall_duration_s =
      r.quantity("stall_duration", "s", Range::positive, d.stall_duration_s);
  g.stall_observer_time_constant_s = r.quantity("stall_observer_time_constant", "s",
                                                Range::positive, d.stall_observer_time_constant_s);
  g.accel_calibration_s =
      r.quantity("accel_calibration", "s", Range::non_negative, d.accel_calibration_s);
  r.finish();
}

void read_speed_mode(Fields r, SpeedModeSettings& s) {
  s.ack_timeout_s = r.quantity("ack_timeout", "s", Range::positive,
                               kDefaults.speed_mode.ack_timeout_s);
  r.finish();
}

void read_control(Fields r, RobotConfig& c) {
  c.control_period_s =
      r.quantity("period", "s", Range::positive, kDefaults.control_period_s);
  r.finish();
}

RobotFile read_robot_file(Fields r) {
  const std::int64_t format = r.integer("format", 0, 1000000);
  if (format != kRobotFileFormat) {
    r.fail("format", "format " + std::to_string(format) + " is not supported; this build reads " +
                         "format: " + std::to_string(kRobotFileFormat));
  }
  RobotFile file;
  RobotConfig& c = file.config;
  c.name = r.text("name");
  c.geometry.drivetrain =
      r.choice("drivetrain", {"differential", "mecanum"}) == "mecanum" ? Drivetrain::mecanum
                                                                       : Drivetrain::differential;
  read_geometry(r.child("geometry"), c.geometry);
  read_firmware(r.child("firmware"), c.firmware);
  read_motors(r.child("motors"), c);
  read_encoder(r.child("encoder"), c.encoder);
  read_drive(r.child("drive"), c.drive);
  read_motion(r.child("motion"), c.motion);
  read_limits(r.child("limits"), c.limits);
  read_completion(r.child("completion"), c.completion);
  read_guards(r.child("guards"), c.guards);
  read_speed_mode(r.child("speed_mode"), c.speed_mode);
  read_control(r.child("control"), c);
  r.finish();
  file.accepted_keys = r.accepted_keys();
  return file;
}

}  // namespace

RobotFile parse_robot_file(std::string_view yaml_text, const std::string& source_name) {
  return read_robot_file(Fields::parse(yaml_text, source_name, kRobotFile));
}

RobotFile load_robot_file(const std::string& path) {
  return read_robot_file(Fields::load(path, kRobotFile));
}

}  // namespace hil::stack
