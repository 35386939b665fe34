#include "hil/stack/pid.hpp"

#include <algorithm>
#include <cmath>

namespace hil::stack {
namespace {

double sign_of(double value) { return value > 0.0 ? 1.0 : (value < 0.0 ? -1.0 : 0.0); }

// First-order low-pass: alpha is the weight of the new sample.
double low_pass(double filtered, double sample, double alpha) {
  return filtered + alpha * (sample - filtered);
}

}  // namespace

double Pid::update(double error, double dt_s) {
  if (dt_s <= 0.0) return 0.0;
  if (std::abs(error) > gains_.integral_deadband) {
    integral_ = std::clamp(integral_ + error * dt_s, -gains_.integral_limit, gains_.integral_limit);
  }
  const double raw_derivative = primed_ ? (error - previous_error_) / dt_s : 0.0;
  filtered_derivative_ = low_pass(filtered_derivative_, raw_derivative, gains_.derivative_alpha);
  previous_error_ = error;
  primed_ = true;
  const double output = gains_.kp * error + gains_.ki * integral_ + gains_.kd * filtered_derivative_;
  return std::clamp(output, -gains_.output_limit, gains_.output_limit);
}

void Pid::reset() { *this = Pid(gains_); }

double AxisController::update(double reference, double measured, double dt_s) {
  const double error = reference - measured;
  if (dt_s > 0.0) {
    integral_ += error * dt_s;
    const double raw_derivative = primed_ ? (measured - previous_measured_) / dt_s : 0.0;
    filtered_derivative_ = low_pass(filtered_derivative_, raw_derivative, gains_.derivative_alpha);
  }
  previous_measured_ = measured;
  primed_ = true;
  constexpr double kAccelerationReference = 0.0;  // the motion layer plans no acceleration
  return gains_.ks * sign_of(reference) + gains_.kv * reference +
         gains_.ka * kAccelerationReference + gains_.kp * error + gains_.ki * integral_ -
         gains_.kd * filtered_derivative_;
}

void AxisController::reset() { *this = AxisController(gains_); }

}  // namespace hil::stack
