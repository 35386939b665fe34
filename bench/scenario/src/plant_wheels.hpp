#pragma once
// The plant numbers its wheels (ground truth, the per-step wheel rotations, traces), in the
// order of wheel_names(); the stack names them (hil/stack/wheels.hpp). The two meet here, by
// name, so no bench code pairs a plant wheel with a robot wheel by position.
#include <algorithm>
#include <cstddef>
#include <optional>
#include <span>
#include <string>

#include "hil/stack/wheels.hpp"

namespace hil::bench::scenario::detail {

// The plant's index of the robot's `wheel`; nothing when the plant has no wheel of that name.
template <class Wheel>
[[nodiscard]] std::optional<std::size_t> plant_wheel_index(std::span<const std::string> plant_names,
                                                           Wheel wheel) {
  const auto found = std::find(plant_names.begin(), plant_names.end(), stack::to_string(wheel));
  if (found == plant_names.end()) return std::nullopt;
  return static_cast<std::size_t>(found - plant_names.begin());
}

// Values in the plant's wheel order as the robot's wheels; nothing when one of the robot's
// wheels is not among the plant's.
[[nodiscard]] std::optional<stack::Wheels<double>> robot_wheel_values(
    std::span<const double> plant_order, std::span<const std::string> plant_names,
    stack::Drivetrain drivetrain);

}  // namespace hil::bench::scenario::detail
