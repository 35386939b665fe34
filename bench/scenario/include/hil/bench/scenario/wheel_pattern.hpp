#pragma once
// Wheel direction patterns: how each physical wheel turned (and how each port was commanded)
// over a step, and what a mismatch with the expected pattern means in words a user can act on:
// "front-right and back-right look swapped", "back-left spins backwards".
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "hil/bench/scenario/scenario.hpp"

namespace hil::bench::scenario {

// A value counts as still (zero) when it is below this fraction of the largest magnitude of the
// step: on a mecanum diagonal the two idle wheels still see heading corrections of a few percent
// of the driven wheels' speed, and a real reversal is never that small.
inline constexpr double kStillFraction = 0.2;

// `totals` are per-wheel rotations (rad) or per-port command integrals over a step; totals
// whose magnitudes all stay below `floor` mean nothing moved at all.
[[nodiscard]] std::vector<WheelDirection> classify_wheels(std::span<const double> rotation_rad,
                                                          double floor_rad);
[[nodiscard]] std::vector<CommandSign> classify_commands(std::span<const double> command_integral,
                                                         double floor);

// One sentence per problem; empty when every expected entry matches. Wheel names as the plant
// names them (front_right), printed with '-' (front-right).
[[nodiscard]] std::vector<std::string> explain_wheels(
    std::span<const std::optional<WheelDirection>> expected,
    std::span<const WheelDirection> observed, std::span<const std::string> wheel_names);
[[nodiscard]] std::vector<std::string> explain_commands(
    std::span<const std::optional<CommandSign>> expected, std::span<const CommandSign> observed);

// The one wheel that turned against its own port's command (through the robot file's port and
// `inverted` flag): its motor is reversed but not declared. This holds whatever the stack did to
// fight the fault, where the pattern against the expectation may point at the wrong wheel.
// Nothing when no wheel or several do (several: ports are swapped, explain_wheels says which).
// `wheels` in the plant's wheel order, named by `wheel_names`; the robot's motor of a wheel is
// the one of the same name. `commands` per port.
[[nodiscard]] std::optional<std::string> explain_polarity(
    std::span<const WheelDirection> wheels, std::span<const CommandSign> commands,
    const stack::Wheels<stack::MotorCalibration>& motors, std::span<const std::string> wheel_names);

}  // namespace hil::bench::scenario
