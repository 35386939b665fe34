#pragma once
// The move-to-position profile of the real firmware: a square-root braking curve toward the goal,
// acceleration-limited on the way up, followed immediately on the way down, and a sticky `done`
// that short-brakes the motor once within tolerance (no active hold).
#include <cstdint>

namespace hil::emulator::firmware {

inline constexpr std::int32_t kMtpDoneToleranceTicks = 40;
inline constexpr float kMtpCurveDecel = 10.0F;          // desired = sqrt(2 * 10 * |error|)
inline constexpr float kMtpMinSpeedCounts = 15.0F;      // floor, so the last ticks still close
inline constexpr float kMtpAccelPerUpdateCounts = 150.0F;
inline constexpr float kMtpDefaultLimitCounts = 300.0F; // used when the command gives <= 0

struct MtpStep {
  bool brake = false;             // done: short-brake the motor
  float velocity_target_counts = 0.0F;
  bool clear_integral = false;    // decelerating: the PID integral is dropped
};

class MoveToPosition {
 public:
  // A different goal restarts the profile and clears `done`; the same goal only updates the
  // limit, so re-sending a reached goal keeps the motor braked.
  void set_goal(std::int32_t goal_ticks, std::int32_t speed_limit_counts);
  void reset();
  MtpStep step(std::int32_t position_ticks);

  bool done() const { return done_; }
  std::int32_t goal_ticks() const { return goal_ticks_; }

 private:
  std::int32_t goal_ticks_ = 0;
  float limit_counts_ = kMtpDefaultLimitCounts;
  float profile_counts_ = 0.0F;
  bool done_ = false;
};

}  // namespace hil::emulator::firmware
