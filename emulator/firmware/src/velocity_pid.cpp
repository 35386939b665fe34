#include "hil/emulator/firmware/velocity_pid.hpp"

#include <algorithm>

namespace hil::emulator::firmware {

float VelocityPid::update(float error_counts, float dt_s, const PidGains& gains,
                          const PidLimits& limits) {
  const float dt = (dt_s > 0.0F && dt_s <= kPidMaxDtS) ? dt_s : kPidFallbackDtS;
  const float derivative = has_previous_ ? (error_counts - previous_error_counts_) / dt : 0.0F;
  previous_error_counts_ = error_counts;
  has_previous_ = true;

  const float unsaturated = gains.kp * error_counts + integral_counts_ + gains.kd_s * derivative;
  const float output = std::clamp(unsaturated, -limits.output_counts, limits.output_counts);
  // Back-calculation with tracking time Tt = Ti / 2 = Kp / (2 Ki): while the output saturates
  // the excess pulls the integral back, so it settles where the output sits at the limit
  // instead of winding up (Tt = Ti would let it reach its clamp: no effect at all).
  const float tracking_per_s = gains.kp > 0.0F ? 2.0F * gains.ki_per_s / gains.kp : 0.0F;
  integral_counts_ += dt * (gains.ki_per_s * error_counts + tracking_per_s * (output - unsaturated));
  integral_counts_ = std::clamp(integral_counts_, -limits.integral_counts, limits.integral_counts);
  return output;
}

void VelocityPid::reset() {
  integral_counts_ = 0.0F;
  previous_error_counts_ = 0.0F;
  has_previous_ = false;
}

}  // namespace hil::emulator::firmware
