#include "hil/stack/robot_file.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "yaml_reader.hpp"

namespace hil::stack {
namespace {

using config::Dimension;
using config::Range;
using config::YamlReader;

const RobotConfig kDefaults{};

std::vector<std::string> wheel_names(Drivetrain drivetrain) {
  if (drivetrain == Drivetrain::differential) return {"left", "right"};
  return {"front_left", "front_right", "back_left", "back_right"};
}

void read_geometry(YamlReader r, Geometry& g) {
  g.wheel_radius_m = r.quantity("wheel_radius", Dimension::length, Range::positive);
  g.wheelbase_m = r.quantity("wheelbase", Dimension::length, Range::positive);
  if (g.drivetrain == Drivetrain::mecanum) {
    g.track_width_m = r.quantity("track_width", Dimension::length, Range::positive);
  }
  r.finish();
}

void read_firmware(YamlReader r, FirmwareUnits& f) {
  const std::string unit = r.choice("velocity_unit", {"ticks_per_second", "ticks_per_sample"},
                                    std::string("ticks_per_second"));
  f.velocity_unit =
      unit == "ticks_per_second" ? VelocityUnit::ticks_per_second : VelocityUnit::ticks_per_sample;
  f.bemf_sample_rate_hz = r.quantity("bemf_sample_rate", Dimension::frequency, Range::positive,
                                     kDefaults.firmware.bemf_sample_rate_hz);
  r.finish();
}

std::int32_t whole_counts(YamlReader& r, const std::string& key, double value) {
  if (std::abs(value - std::round(value)) > 1e-9) {
    r.fail(key, "BEMF counts are whole numbers; round the value");
  }
  return static_cast<std::int32_t>(std::lround(value));
}

void read_motors(YamlReader r, RobotConfig& c) {
  std::map<long, std::string> port_owner;
  for (const std::string& wheel : wheel_names(c.geometry.drivetrain)) {
    const bool present = r.has(wheel);
    YamlReader m = r.child(wheel, "motors.<wheel>");
    if (!present) {
      r.fail(wheel, "missing motor '" + wheel + "'; this drivetrain needs one entry per wheel (" +
                        "see docs/robot-file.md, motors)");
    }
    MotorCalibration motor;
    const long port = m.integer("port", 0, 3);
    if (auto [it, inserted] = port_owner.emplace(port, wheel); !inserted) {
      m.fail("port", "port " + std::to_string(port) + " is already used by motor '" + it->second +
                         "'; give each motor its own port");
    }
    motor.port = static_cast<std::uint8_t>(port);
    motor.inverted = m.boolean("inverted", false);
    motor.ticks_to_rad = m.quantity("ticks_to_rad", Dimension::angle_per_tick, Range::positive);
    motor.bemf_offset_counts = whole_counts(
        m, "bemf_offset", m.quantity("bemf_offset", Dimension::counts, Range::non_negative, 0.0));
    m.finish();
    c.motors.push_back(motor);
  }
  r.finish();
}

void read_encoder(YamlReader r, EncoderFilter& e) {
  e.velocity_alpha =
      r.number("velocity_alpha", Range::unit_interval, kDefaults.encoder.velocity_alpha);
  e.jump_limit_rad = r.quantity("jump_limit", Dimension::angle, Range::positive,
                                kDefaults.encoder.jump_limit_rad);
  r.finish();
}

void read_axis(YamlReader r, AxisGains& a, const AxisGains& d, Dimension velocity) {
  a.ks = r.quantity("ks", velocity, Range::non_negative, d.ks);
  a.kv = r.number("kv", Range::any, d.kv);
  a.ka = r.number("ka", Range::any, d.ka);
  a.kp = r.number("kp", Range::non_negative, d.kp);
  a.ki = r.number("ki", Range::non_negative, d.ki);
  a.kd = r.number("kd", Range::non_negative, d.kd);
  a.derivative_alpha = r.number("derivative_alpha", Range::unit_interval, d.derivative_alpha);
  r.finish();
}

void read_drive(YamlReader r, std::array<AxisGains, 3>& drive) {
  read_axis(r.child("vx", "drive.<axis>"), drive[0], kDefaults.drive[0], Dimension::speed);
  read_axis(r.child("vy", "drive.<axis>"), drive[1], kDefaults.drive[1], Dimension::speed);
  read_axis(r.child("wz", "drive.<axis>"), drive[2], kDefaults.drive[2], Dimension::angular_rate);
  r.finish();
}

void read_pid(YamlReader r, PidGains& p, const PidGains& d) {
  p.kp = r.number("kp", Range::non_negative, d.kp);
  p.ki = r.number("ki", Range::non_negative, d.ki);
  p.kd = r.number("kd", Range::non_negative, d.kd);
  p.integral_limit = r.number("integral_limit", Range::non_negative, d.integral_limit);
  p.integral_deadband = r.number("integral_deadband", Range::non_negative, d.integral_deadband);
  p.derivative_alpha = r.number("derivative_alpha", Range::unit_interval, d.derivative_alpha);
  p.output_limit = r.number("output_limit", Range::positive, d.output_limit);
  r.finish();
}

void read_motion(YamlReader r, MotionGains& m) {
  const MotionGains& d = kDefaults.motion;
  read_pid(r.child("distance_pid", "motion.<pid>"), m.distance, d.distance);
  read_pid(r.child("heading_pid", "motion.<pid>"), m.heading, d.heading);
  m.velocity_feedforward = r.number("velocity_feedforward", Range::non_negative,
                                    d.velocity_feedforward);
  m.cross_track_kp_per_s = r.number("cross_track_gain", Range::non_negative,
                                    d.cross_track_kp_per_s);
  r.finish();
}

void read_limits(YamlReader r, MotionLimits& l) {
  const MotionLimits& d = kDefaults.limits;
  l.max_speed_m_s = r.quantity("max_speed", Dimension::speed, Range::positive, d.max_speed_m_s);
  l.acceleration_m_s2 =
      r.quantity("acceleration", Dimension::acceleration, Range::positive, d.acceleration_m_s2);
  l.deceleration_m_s2 = r.quantity("deceleration", Dimension::acceleration, Range::non_negative,
                                   d.deceleration_m_s2);
  l.max_turn_rate_rad_s = r.quantity("max_turn_rate", Dimension::angular_rate, Range::positive,
                                     d.max_turn_rate_rad_s);
  l.turn_acceleration_rad_s2 = r.quantity("turn_acceleration", Dimension::angular_acceleration,
                                          Range::positive, d.turn_acceleration_rad_s2);
  l.turn_deceleration_rad_s2 = r.quantity("turn_deceleration", Dimension::angular_acceleration,
                                          Range::non_negative, d.turn_deceleration_rad_s2);
  l.max_wheel_speed_rad_s = r.quantity("max_wheel_speed", Dimension::angular_rate,
                                       Range::positive, d.max_wheel_speed_rad_s);
  r.finish();
}

void read_completion(YamlReader r, Completion& c) {
  const Completion& d = kDefaults.completion;
  c.distance_tolerance_m = r.quantity("distance_tolerance", Dimension::length, Range::positive,
                                      d.distance_tolerance_m);
  c.velocity_tolerance_m_s = r.quantity("velocity_tolerance", Dimension::speed, Range::positive,
                                        d.velocity_tolerance_m_s);
  c.angle_tolerance_rad =
      r.quantity("angle_tolerance", Dimension::angle, Range::positive, d.angle_tolerance_rad);
  c.yaw_rate_tolerance_rad_s = r.quantity("yaw_rate_tolerance", Dimension::angular_rate,
                                          Range::positive, d.yaw_rate_tolerance_rad_s);
  c.settle_s = r.quantity("settle", Dimension::time, Range::non_negative, d.settle_s);
  r.finish();
}

void read_guards(YamlReader r, Guards& g) {
  const Guards& d = kDefaults.guards;
  g.timeout_scale = r.number("timeout_scale", Range::positive, d.timeout_scale);
  g.timeout_margin_s =
      r.quantity("timeout_margin", Dimension::time, Range::non_negative, d.timeout_margin_s);
  g.open_ended_timeout_s = r.quantity("open_ended_timeout", Dimension::time, Range::positive,
                                      d.open_ended_timeout_s);
  g.stall_speed_ratio = r.number("stall_speed_ratio", Range::unit_interval, d.stall_speed_ratio);
  g.stall_min_speed_m_s =
      r.quantity("stall_min_speed", Dimension::speed, Range::positive, d.stall_min_speed_m_s);
  g.stall_min_turn_rate_rad_s = r.quantity("stall_min_turn_rate", Dimension::angular_rate,
                                           Range::positive, d.stall_min_turn_rate_rad_s);
  g.stall_duration_s =
      r.quantity("stall_duration", Dimension::time, Range::positive, d.stall_duration_s);
  g.stall_observer_time_constant_s = r.quantity("stall_observer_time_constant", Dimension::time,
                                                Range::positive, d.stall_observer_time_constant_s);
  r.finish();
}

void read_speed_mode(YamlReader r, SpeedModeSettings& s) {
  s.ack_timeout_s = r.quantity("ack_timeout", Dimension::time, Range::positive,
                               kDefaults.speed_mode.ack_timeout_s);
  r.finish();
}

void read_control(YamlReader r, RobotConfig& c) {
  c.control_period_s =
      r.quantity("period", Dimension::time, Range::positive, kDefaults.control_period_s);
  r.finish();
}

}  // namespace

RobotFile parse_robot_file(std::string_view yaml_text, const std::string& source_name) {
  YAML::Node root;
  try {
    root = YAML::Load(std::string(yaml_text));
  } catch (const YAML::Exception& error) {
    throw RobotFileError(source_name + ":" + std::to_string(error.mark.line + 1) + ":" +
                         std::to_string(error.mark.column + 1) + ": YAML syntax error: " +
                         error.msg + "; fix the indentation or quoting there");
  }
  if (!root.IsMap()) {
    throw RobotFileError(source_name +
                         ":1: a robot file is a YAML mapping that starts with 'format: 1'");
  }
  auto accepted = std::make_shared<std::set<std::string>>();
  YamlReader r(root, source_name, accepted);
  const long format = r.integer("format", 0, 1000000);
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
  file.accepted_keys.assign(accepted->begin(), accepted->end());
  return file;
}

RobotFile load_robot_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    throw RobotFileError(path + ": cannot open the robot file; check the path");
  }
  std::ostringstream text;
  text << in.rdbuf();
  return parse_robot_file(text.str(), path);
}

}  // namespace hil::stack
