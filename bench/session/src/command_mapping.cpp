#include "hil/bench/session/command_mapping.hpp"

#include <cmath>

namespace hil::bench::session {

namespace proto = hil::protocol;

namespace {

struct Clamped {
  double value = 0.0;
  bool clamped = false;
};

Clamped clamp_rounded(double value, double limit_lo, double limit_hi) {
  const double rounded = std::round(value);
  if (rounded < limit_lo) return {limit_lo, true};
  if (rounded > limit_hi) return {limit_hi, true};
  return {rounded, false};
}

bool finite(const stack::MotorCommand& command) {
  switch (command.mode) {
    case stack::MotorMode::pwm:
      return std::isfinite(command.pwm_percent);
    case stack::MotorMode::velocity:
      return std::isfinite(command.velocity_units_s);
    case stack::MotorMode::move_to_position:
      return std::isfinite(command.speed_limit_units_s);
    case stack::MotorMode::coast:
    case stack::MotorMode::brake:
      break;
  }
  return true;
}

}  // namespace

WireCommand to_wire(std::uint8_t port, const stack::MotorCommand& command) {
  if (!finite(command)) {
    return WireCommand{proto::MotorStop{port, false}, false, true};
  }
  switch (command.mode) {
    case stack::MotorMode::coast:
      return WireCommand{proto::MotorStop{port, false}};
    case stack::MotorMode::brake:
      return WireCommand{proto::MotorStop{port, true}};
    case stack::MotorMode::pwm: {
      const Clamped duty = clamp_rounded(command.pwm_percent * kDutyCountsPerPercent,
                                         -kMaxDutyCounts, kMaxDutyCounts);
      return WireCommand{proto::MotorPwm{port, static_cast<std::int16_t>(duty.value)},
                         duty.clamped};
    }
    case stack::MotorMode::velocity: {
      const Clamped target =
          clamp_rounded(command.velocity_units_s, -kMaxBemfCounts, kMaxBemfCounts);
      return WireCommand{proto::MotorVelocity{port, static_cast<std::int16_t>(target.value)},
                         target.clamped};
    }
    case stack::MotorMode::move_to_position: {
      // The wire's 0 means "firmware default 300"; a non-positive stack limit means the same.
      const Clamped limit =
          command.speed_limit_units_s <= 0.0
              ? Clamped{0.0, false}
              : clamp_rounded(command.speed_limit_units_s, 1.0, kMaxSpeedLimitCounts);
      // INT32_MIN is outside the wire range (-2147483647 .. 2147483647).
      const bool goal_clamped = command.position_ticks < -2147483647;
      const std::int32_t goal = goal_clamped ? -2147483647 : command.position_ticks;
      return WireCommand{proto::MotorPosition{port, goal, static_cast<std::uint16_t>(limit.value)},
                         limit.clamped || goal_clamped};
    }
  }
  return WireCommand{proto::MotorStop{port, false}, false, true};
}

std::int16_t bemf_offset_to_wire(std::int32_t offset_counts, bool& clamped) {
  clamped = offset_counts < -kMaxBemfOffsetCounts || offset_counts > kMaxBemfOffsetCounts;
  const std::int32_t bounded = offset_counts < -kMaxBemfOffsetCounts  ? -kMaxBemfOffsetCounts
                               : offset_counts > kMaxBemfOffsetCounts ? kMaxBemfOffsetCounts
                                                                      : offset_counts;
  return static_cast<std::int16_t>(bounded);
}

}  // namespace hil::bench::session
