#pragma once
// The per-motor velocity PID of the real firmware: error in BEMF counts, output in signed PWM
// counts, integral in output units with back-calculation anti-windup.
#include <cstdint>

namespace hil::emulator::firmware {

struct PidGains {
  float kp = 1.22F;        // duty counts per BEMF count
  float ki_per_s = 9.0F;   // duty counts per BEMF count-second
  float kd_s = 0.0F;       // duty counts per BEMF count/s
};

// Shared by all four motors, set by the host at run time.
struct PidLimits {
  float output_counts = 399.0F;
  float integral_counts = 399.0F;
};

// dt outside (0, kPidMaxDtS] (first call, timer trouble) is replaced by the nominal 5 ms.
inline constexpr float kPidMaxDtS = 0.1F;
inline constexpr float kPidFallbackDtS = 0.005F;

class VelocityPid {
 public:
  // Returns the clamped output. dt_s is the measured time since the previous update.
  float update(float error_counts, float dt_s, const PidGains& gains, const PidLimits& limits);
  void reset();
  void clear_integral() { integral_counts_ = 0.0F; }
  float integral_counts() const { return integral_counts_; }

 private:
  float integral_counts_ = 0.0F;
  float previous_error_counts_ = 0.0F;
  bool has_previous_ = false;
};

}  // namespace hil::emulator::firmware
