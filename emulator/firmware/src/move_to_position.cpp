#include "hil/emulator/firmware/move_to_position.hpp"

#include <algorithm>
#include <cmath>

namespace hil::emulator::firmware {

void MoveToPosition::set_goal(std::int32_t goal_ticks, std::int32_t speed_limit_counts) {
  limit_counts_ = speed_limit_counts > 0 ? static_cast<float>(speed_limit_counts)
                                         : kMtpDefaultLimitCounts;
  if (goal_ticks != goal_ticks_) {
    goal_ticks_ = goal_ticks;
    profile_counts_ = 0.0F;
    done_ = false;
    tracking_ = false;
  }
}

void MoveToPosition::reset() {
  goal_ticks_ = 0;
  limit_counts_ = kMtpDefaultLimitCounts;
  profile_counts_ = 0.0F;
  done_ = false;
  tracking_ = false;
}

bool MoveToPosition::stuck(std::int64_t distance_ticks, std::uint32_t now_us) {
  if (!tracking_ || distance_ticks < closest_ticks_) {
    tracking_ = true;
    closest_ticks_ = distance_ticks;
    closest_at_us_ = now_us;
    return false;
  }
  return now_us - closest_at_us_ >= kMtpNoProgressUs;
}

MtpStep MoveToPosition::step(std::int32_t position_ticks, std::uint32_t now_us) {
  const std::int64_t error = static_cast<std::int64_t>(goal_ticks_) - position_ticks;
  if (done_ || (error >= -kMtpDoneToleranceTicks && error <= kMtpDoneToleranceTicks)) {
    done_ = true;
    profile_counts_ = 0.0F;
    return MtpStep{true, 0.0F, true};
  }
  const std::int64_t distance_ticks = error > 0 ? error : -error;
  if (stuck(distance_ticks, now_us)) {
    profile_counts_ = 0.0F;
    return MtpStep{true, 0.0F, true, true};
  }
  const auto magnitude = static_cast<float>(distance_ticks);
  const float curve = std::min(std::max(std::sqrt(2.0F * kMtpCurveDecel * magnitude),
                                        kMtpMinSpeedCounts),
                               limit_counts_);
  const float desired = error > 0 ? curve : -curve;

  const bool same_direction = (desired > 0.0F) == (profile_counts_ > 0.0F) && profile_counts_ != 0.0F;
  if (same_direction && std::fabs(desired) <= std::fabs(profile_counts_)) {
    profile_counts_ = desired;
    return MtpStep{false, profile_counts_, true};
  }
  // Speeding up, starting, or reversing after an overshoot: ramp from the current profile speed
  // (zero when reversing) toward the curve by at most one acceleration step.
  const float base = same_direction ? profile_counts_ : 0.0F;
  const float step = std::clamp(desired - base, -kMtpAccelPerUpdateCounts, kMtpAccelPerUpdateCounts);
  const bool reversing = !same_direction && profile_counts_ != 0.0F;
  profile_counts_ = base + step;
  return MtpStep{false, profile_counts_, reversing};
}

}  // namespace hil::emulator::firmware
