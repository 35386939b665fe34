#pragma once
// The move-to-position profile of the real firmware: a square-root braking curve toward the goal,
// acceleration-limited on the way up, followed immediately on the way down, and a sticky `done`
// that short-brakes the motor once within tolerance (no active hold). PROJECT: a move whose
// position has not come closer to its goal for kMtpNoProgressUs gives up, so no host waits for a
// `done` that cannot come (a wheel turning below the +-25-count dead zone reads zero, so its
// position stands still however long it turns).
#include <cstdint>

namespace hil::emulator::firmware {

inline constexpr std::int32_t kMtpDoneToleranceTicks = 40;
inline constexpr float kMtpCurveDecel = 10.0F;          // desired = sqrt(2 * 10 * |error|)
inline constexpr float kMtpMinSpeedCounts = 15.0F;      // floor, so the last ticks still close
inline constexpr float kMtpAccelPerUpdateCounts = 150.0F;
inline constexpr float kMtpDefaultLimitCounts = 300.0F; // used when the command gives <= 0
// With the host's BEMF offsets set, the longest stretch without progress of a move that then
// finished was 0.34 s (mecanum plant on the floor and on a stand, seeds 1..8, goals 45..3000
// ticks both ways); 1 s keeps three times that.
inline constexpr std::uint32_t kMtpNoProgressUs = 1000000;

struct MtpStep {
  bool brake = false;             // done: short-brake the motor
  float velocity_target_counts = 0.0F;
  bool clear_integral = false;    // decelerating: the PID integral is dropped
  bool gave_up = false;           // no progress for kMtpNoProgressUs: the move cannot finish
};

class MoveToPosition {
 public:
  // A different goal restarts the profile and clears `done`; the same goal only updates the
  // limit, so re-sending a reached goal keeps the motor braked.
  void set_goal(std::int32_t goal_ticks, std::int32_t speed_limit_counts);
  void reset();
  MtpStep step(std::int32_t position_ticks, std::uint32_t now_us);

  bool done() const { return done_; }
  std::int32_t goal_ticks() const { return goal_ticks_; }

 private:
  // Updates the progress record; true once the distance has not shrunk for kMtpNoProgressUs.
  bool stuck(std::int64_t distance_ticks, std::uint32_t now_us);

  std::int32_t goal_ticks_ = 0;
  float limit_counts_ = kMtpDefaultLimitCounts;
  float profile_counts_ = 0.0F;
  bool done_ = false;
  // Progress: the smallest distance to the goal so far and when it was reached.
  bool tracking_ = false;
  std::int64_t closest_ticks_ = 0;
  std::uint32_t closest_at_us_ = 0;
};

}  // namespace hil::emulator::firmware
