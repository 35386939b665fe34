#include "plant_wheels.hpp"

namespace hil::bench::scenario::detail {

std::optional<stack::Wheels<double>> robot_wheel_values(std::span<const double> plant_order,
                                                        std::span<const std::string> plant_names,
                                                        stack::Drivetrain drivetrain) {
  bool complete = true;
  stack::Wheels<double> out = stack::make_wheels<double>(drivetrain, [&](auto wheel) {
    const std::optional<std::size_t> index = plant_wheel_index(plant_names, wheel);
    complete = complete && index && *index < plant_order.size();
    return complete ? plant_order[*index] : 0.0;
  });
  if (!complete) return std::nullopt;
  return out;
}

}  // namespace hil::bench::scenario::detail
