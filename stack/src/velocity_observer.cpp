#include "hil/stack/velocity_observer.hpp"

#include <cmath>

namespace hil::stack {

VelocityObserver::VelocityObserver(double wheel_time_constant_s)
    : wheel_time_constant_s_(wheel_time_constant_s) {}

void VelocityObserver::reset(const ChassisVelocity& wheels, const ImuReading& imu) {
  velocity_ = wheels;
  forward_integral_m_s_ = imu.forward_accel_integral_m_s;
  right_integral_m_s_ = imu.right_accel_integral_m_s;
}

ChassisVelocity VelocityObserver::update(const ChassisVelocity& wheels, const ImuReading& imu,
                                         double dt_s) {
  const double pull = 1.0 - std::exp(-dt_s / wheel_time_constant_s_);
  // In the rotating body frame (y right, yaw counter-clockwise) the velocity changes by the
  // measured acceleration minus the turn's share: a body circling at constant speed reads a
  // centripetal acceleration while its body-frame velocity stays constant.
  const double w = imu.yaw_rate_rad_s;
  const double forward_m_s =
      imu.forward_accel_integral_m_s - forward_integral_m_s_ - bias_.forward_m_s2 * dt_s;
  const double right_m_s =
      imu.right_accel_integral_m_s - right_integral_m_s_ - bias_.right_m_s2 * dt_s;
  const double vx_m_s = velocity_.vx_m_s + forward_m_s - w * velocity_.vy_m_s * dt_s;
  const double vy_m_s = velocity_.vy_m_s + right_m_s + w * velocity_.vx_m_s * dt_s;
  forward_integral_m_s_ = imu.forward_accel_integral_m_s;
  right_integral_m_s_ = imu.right_accel_integral_m_s;
  velocity_.vx_m_s = vx_m_s + pull * (wheels.vx_m_s - vx_m_s);
  velocity_.vy_m_s = vy_m_s + pull * (wheels.vy_m_s - vy_m_s);
  velocity_.wz_rad_s = w;
  return velocity_;
}

}  // namespace hil::stack
