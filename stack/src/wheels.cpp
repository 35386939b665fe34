#include "hil/stack/wheels.hpp"

namespace hil::stack {

std::string_view to_string(Drivetrain drivetrain) {
  return drivetrain == Drivetrain::mecanum ? "mecanum" : "differential";
}

std::string_view to_string(DifferentialWheel wheel) {
  return wheel == DifferentialWheel::left ? "left" : "right";
}

std::string_view to_string(MecanumWheel wheel) {
  switch (wheel) {
    case MecanumWheel::front_left: return "front_left";
    case MecanumWheel::front_right: return "front_right";
    case MecanumWheel::back_left: return "back_left";
    case MecanumWheel::back_right: return "back_right";
  }
  return "unknown";
}

}  // namespace hil::stack
