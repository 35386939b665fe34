#include "hil/stack/kinematics.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace hil::stack {
namespace {

void require_positive(double value, const char* what) {
  if (!(value > 0.0)) {
    throw std::invalid_argument(std::string("kinematics: ") + what + " must be > 0, got " +
                                std::to_string(value) + "; fix the robot geometry");
  }
}

// The largest wheel speed magnitude, 0 for no wheel turning.
double peak_of(const Wheels<double>& wheel_rad_s) {
  double peak = 0.0;
  for_each_wheel(wheel_rad_s, [&](auto, double w) { peak = std::max(peak, std::abs(w)); });
  return peak;
}

}  // namespace

Kinematics::Kinematics(const Geometry& geometry) : geometry_(geometry) {
  require_positive(geometry.wheel_radius_m, "wheel_radius");
  require_positive(geometry.wheelbase_m, "wheelbase");
  if (geometry.drivetrain == Drivetrain::mecanum) {
    require_positive(geometry.track_width_m, "track_width");
    half_sum_m_ = (geometry.wheelbase_m + geometry.track_width_m) / 2.0;
  }
}

Wheels<double> Kinematics::inverse(const ChassisVelocity& c) const {
  const double r = geometry_.wheel_radius_m;
  if (geometry_.drivetrain == Drivetrain::differential) {
    const double half_base = geometry_.wheelbase_m / 2.0;
    DifferentialWheels<double> w;
    w[DifferentialWheel::left] = (c.vx_m_s - c.wz_rad_s * half_base) / r;
    w[DifferentialWheel::right] = (c.vx_m_s + c.wz_rad_s * half_base) / r;
    return w;
  }
  const double l = half_sum_m_;
  MecanumWheels<double> w;
  w[MecanumWheel::front_left] = (c.vx_m_s + c.vy_m_s - l * c.wz_rad_s) / r;
  w[MecanumWheel::front_right] = (c.vx_m_s - c.vy_m_s + l * c.wz_rad_s) / r;
  w[MecanumWheel::back_left] = (c.vx_m_s - c.vy_m_s - l * c.wz_rad_s) / r;
  w[MecanumWheel::back_right] = (c.vx_m_s + c.vy_m_s + l * c.wz_rad_s) / r;
  return w;
}

ChassisVelocity Kinematics::forward(const Wheels<double>& wheel_rad_s) const {
  if (drivetrain_of(wheel_rad_s) != geometry_.drivetrain) {
    throw std::invalid_argument("kinematics: wheel speeds of a " +
                                std::string(to_string(drivetrain_of(wheel_rad_s))) +
                                " drivetrain given to the kinematics of a " +
                                std::string(to_string(geometry_.drivetrain)) + " robot");
  }
  return std::visit([this](const auto& w) { return forward_of(w); }, wheel_rad_s);
}

ChassisVelocity Kinematics::forward_of(const DifferentialWheels<double>& w) const {
  const double r = geometry_.wheel_radius_m;
  const double left = w[DifferentialWheel::left];
  const double right = w[DifferentialWheel::right];
  return {(left + right) * r / 2.0, 0.0, (right - left) * r / geometry_.wheelbase_m};
}

ChassisVelocity Kinematics::forward_of(const MecanumWheels<double>& w) const {
  const double r = geometry_.wheel_radius_m;
  const double l = half_sum_m_;
  const double fl = w[MecanumWheel::front_left];
  const double fr = w[MecanumWheel::front_right];
  const double bl = w[MecanumWheel::back_left];
  const double br = w[MecanumWheel::back_right];
  return {(fl + fr + bl + br) * r / 4.0, (fl - fr - bl + br) * r / 4.0,
          (-fl + fr - bl + br) * r / (4.0 * l)};
}

Wheels<double> desaturate(const Wheels<double>& wheel_rad_s, double max_wheel_rad_s) {
  const double peak = peak_of(wheel_rad_s);
  if (peak <= max_wheel_rad_s) return wheel_rad_s;
  const double scale = max_wheel_rad_s / peak;
  return map_wheels(wheel_rad_s, [scale](auto, double w) { return w * scale; });
}

Wheels<double> speed_mode_pwm_percent(const Wheels<double>& wheel_rad_s) {
  const double peak = peak_of(wheel_rad_s);
  // Below this the command is a stop, not a direction: scaling it to 100 % would lurch.
  constexpr double kStoppedRadS = 1e-6;
  if (peak < kStoppedRadS) return map_wheels(wheel_rad_s, [](auto, double) { return 0.0; });
  return map_wheels(wheel_rad_s, [peak](auto, double w) {
    return std::clamp(std::round(100.0 * w / peak), -100.0, 100.0);
  });
}

}  // namespace hil::stack
