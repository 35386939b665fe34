#pragma once

// Chassis <-> wheel transforms, exactly the formulas of docs/motion-stack.md. Wheel order is fixed:
// differential {left, right}; mecanum {front-left, front-right, back-left, back-right}.

#include <Eigen/Core>

#include "hil/stack/frames.hpp"
#include "hil/stack/robot_config.hpp"

namespace hil::stack {

// At most four wheels, stored inline: no allocation in the control loop.
using WheelVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, 4, 1>;

class Kinematics {
 public:
  // Throws std::invalid_argument for non-positive geometry (a configuration error).
  explicit Kinematics(const Geometry& geometry);

  [[nodiscard]] Eigen::Index wheel_count() const;
  [[nodiscard]] WheelVector inverse(const ChassisVelocity& chassis) const;  // -> wheel rad/s
  [[nodiscard]] ChassisVelocity forward(const WheelVector& wheel_rad_s) const;
  [[nodiscard]] const Geometry& geometry() const { return geometry_; }

 private:
  Geometry geometry_;
  double half_sum_m_ = 0.0;  // mecanum L = (wheelbase + track_width) / 2
};

// Scales all wheels by one common factor so none exceeds max_wheel_rad_s (keeps the direction).
[[nodiscard]] WheelVector desaturate(const WheelVector& wheel_rad_s, double max_wheel_rad_s);

// Speed Mode: the dominant wheel runs at 100 % PWM, the others in proportion (rounded, clamped).
[[nodiscard]] WheelVector speed_mode_pwm_percent(const WheelVector& wheel_rad_s);

}  // namespace hil::stack
