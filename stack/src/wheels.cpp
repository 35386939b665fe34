#include "hil/stack/wheels.hpp"

#include <stdexcept>
#include <string>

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

void throw_wheel_of_other_drivetrain(Drivetrain held, Drivetrain asked, std::string_view wheel) {
  throw std::logic_error("the " + std::string(to_string(asked)) + " wheel " + std::string(wheel) +
                         " was asked of a " + std::string(to_string(held)) +
                         " robot's wheels: two wheel maps of different robots were mixed");
}

}  // namespace hil::stack
