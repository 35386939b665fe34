#pragma once

// The two feedback blocks of the stack, each stateful and advanced once per tick with its dt.

#include "hil/stack/robot_config.hpp"

namespace hil::stack {

// Error PID for the motion layer: integral clamp and dead-band, low-pass filtered derivative of
// the error, output clamp.
class Pid {
 public:
  explicit Pid(const PidGains& gains) : gains_(gains) {}
  [[nodiscard]] double update(double error, double dt_s);
  void reset();

 private:
  PidGains gains_;
  double integral_ = 0.0;
  double previous_error_ = 0.0;
  double filtered_derivative_ = 0.0;
  bool primed_ = false;
};

// One drive-layer axis, the structure of docs/motion-stack.md: feed-forward plus PID, derivative
// on the filtered measurement (so setpoint steps do not kick). Its output is a corrected chassis
// velocity, not an actuator command, so it has no saturation of its own.
class AxisController {
 public:
  explicit AxisController(const AxisGains& gains) : gains_(gains) {}
  [[nodiscard]] double update(double reference, double measured, double dt_s);
  void reset();

 private:
  AxisGains gains_;
  double integral_ = 0.0;
  double previous_measured_ = 0.0;
  double filtered_derivative_ = 0.0;
  bool primed_ = false;
};

}  // namespace hil::stack
