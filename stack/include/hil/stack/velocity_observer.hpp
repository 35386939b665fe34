#pragma once

// The body's velocity over the floor, as the stall guard judges it: the wheels' forward estimate
// corrected by the accelerometer. Wheels that slip (a robot pushing against a wall) keep turning,
// so the wheels alone say "moving"; the collision that stopped the body is a deceleration the
// accelerometer saw. The estimate follows the integrated acceleration and is pulled toward the
// wheels' estimate with a time constant: the accelerometer is trusted for the short term, the
// wheels for the long term, so an accelerometer bias b shifts the estimate by at most b times
// the time constant instead of without bound. The bias measured at standstill
// (accel_calibration.hpp) is taken off every reading, so only what is left of it does.

#include "hil/stack/accel_calibration.hpp"
#include "hil/stack/frames.hpp"
#include "hil/stack/platform.hpp"

namespace hil::stack {

class VelocityObserver {
 public:
  explicit VelocityObserver(double wheel_time_constant_s);

  // Starts from the wheels' estimate and the accelerometer integral as they are now.
  void reset(const ChassisVelocity& wheels, const ImuReading& imu);
  // The accelerometer's standstill bias, subtracted from every later reading.
  void set_accel_bias(const AccelBias& bias) { bias_ = bias; }
  // wheels: vx, vy from the kinematics; imu: the accelerometer integral and the yaw rate, which
  // is also the estimate's wz.
  ChassisVelocity update(const ChassisVelocity& wheels, const ImuReading& imu, double dt_s);
  [[nodiscard]] const ChassisVelocity& velocity() const { return velocity_; }

 private:
  double wheel_time_constant_s_;
  ChassisVelocity velocity_;
  AccelBias bias_;
  double forward_integral_m_s_ = 0.0;  // the accelerometer integral at the previous update
  double right_integral_m_s_ = 0.0;
};

}  // namespace hil::stack
