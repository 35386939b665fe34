#pragma once

// Chassis <-> wheel transforms, exactly the formulas of docs/motion-stack.md, on wheels by name
// (wheels.hpp): the differential formulas read left and right, the mecanum ones front-left to
// back-right, and nothing but the drivetrain's own wheel ids can index them.

#include "hil/stack/frames.hpp"
#include "hil/stack/robot_config.hpp"
#include "hil/stack/wheels.hpp"

namespace hil::stack {

class Kinematics {
 public:
  // Throws std::invalid_argument for non-positive geometry (a configuration error).
  explicit Kinematics(const Geometry& geometry);

  [[nodiscard]] Wheels<double> inverse(const ChassisVelocity& chassis) const;  // -> wheel rad/s
  // Throws std::invalid_argument for wheels of the other drivetrain.
  [[nodiscard]] ChassisVelocity forward(const Wheels<double>& wheel_rad_s) const;
  [[nodiscard]] const Geometry& geometry() const { return geometry_; }

 private:
  [[nodiscard]] ChassisVelocity forward_of(const DifferentialWheels<double>& w) const;
  [[nodiscard]] ChassisVelocity forward_of(const MecanumWheels<double>& w) const;

  Geometry geometry_;
  double half_sum_m_ = 0.0;  // mecanum L = (wheelbase + track_width) / 2
};

// Scales all wheels by one common factor so none exceeds max_wheel_rad_s (keeps the direction).
[[nodiscard]] Wheels<double> desaturate(const Wheels<double>& wheel_rad_s, double max_wheel_rad_s);

// Speed Mode: the dominant wheel runs at 100 % PWM, the others in proportion (rounded, clamped).
[[nodiscard]] Wheels<double> speed_mode_pwm_percent(const Wheels<double>& wheel_rad_s);

}  // namespace hil::stack
