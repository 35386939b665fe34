// The units files may write. A new unit is one row here and one in docs/units.md (the unit test
// config.UnitsAreDocumented compares the two).
#include <array>

#include "hil/config/quantity.hpp"

namespace hil::config {
namespace {

using D = Dimension;
using A = AngleScale;

constexpr std::array kUnits{
    Unit{"m", D::length, 0, A::none},
    Unit{"cm", D::length, -2, A::none},
    Unit{"mm", D::length, -3, A::none},
    Unit{"rad", D::angle, 0, A::radian},
    Unit{"deg", D::angle, 0, A::degree},
    Unit{"rev", D::angle, 0, A::revolution},
    Unit{"s", D::time, 0, A::none},
    Unit{"ms", D::time, -3, A::none},
    Unit{"us", D::time, -6, A::none},
    Unit{"m/s", D::speed, 0, A::none},
    Unit{"cm/s", D::speed, -2, A::none},
    Unit{"mm/s", D::speed, -3, A::none},
    Unit{"m/s^2", D::acceleration, 0, A::none},
    Unit{"cm/s^2", D::acceleration, -2, A::none},
    Unit{"mm/s^2", D::acceleration, -3, A::none},
    Unit{"rad/s", D::angular_rate, 0, A::radian},
    Unit{"deg/s", D::angular_rate, 0, A::degree},
    Unit{"rad/s^2", D::angular_acceleration, 0, A::radian},
    Unit{"deg/s^2", D::angular_acceleration, 0, A::degree},
    Unit{"rad/s/sqrt(s)", D::rate_random_walk, 0, A::radian},
    Unit{"deg/s/sqrt(s)", D::rate_random_walk, 0, A::degree},
    Unit{"Hz", D::frequency, 0, A::none},
    Unit{"rad/tick", D::angle_per_tick, 0, A::radian},
    Unit{"counts", D::counts, 0, A::none},
    Unit{"kg", D::mass, 0, A::none},
    Unit{"g", D::mass, -3, A::none},
    Unit{"kg*m^2", D::moment_of_inertia, 0, A::none},
    Unit{"g*cm^2", D::moment_of_inertia, -7, A::none},
    Unit{"V", D::voltage, 0, A::none},
    Unit{"mV", D::voltage, -3, A::none},
    Unit{"A", D::current, 0, A::none},
    Unit{"mA", D::current, -3, A::none},
    Unit{"ohm", D::resistance, 0, A::none},
    Unit{"H", D::inductance, 0, A::none},
    Unit{"mH", D::inductance, -3, A::none},
    Unit{"uH", D::inductance, -6, A::none},
    Unit{"N*m", D::torque, 0, A::none},
    Unit{"mN*m", D::torque, -3, A::none},
    Unit{"N*m/A", D::torque_constant, 0, A::none},
    Unit{"V*s/rad", D::back_emf_constant, 0, A::radian},
    Unit{"N*m*s/rad", D::rotational_damping, 0, A::radian},
};

}  // namespace

std::span<const Unit> unit_table() { return kUnits; }

std::string_view dimension_name(Dimension dimension) {
  switch (dimension) {
    case D::length: return "length";
    case D::angle: return "angle";
    case D::time: return "time";
    case D::speed: return "speed";
    case D::acceleration: return "acceleration";
    case D::angular_rate: return "angular rate";
    case D::angular_acceleration: return "angular acceleration";
    case D::rate_random_walk: return "rate random walk";
    case D::frequency: return "frequency";
    case D::angle_per_tick: return "angle per tick";
    case D::counts: return "counts";
    case D::mass: return "mass";
    case D::moment_of_inertia: return "moment of inertia";
    case D::voltage: return "voltage";
    case D::current: return "current";
    case D::resistance: return "resistance";
    case D::inductance: return "inductance";
    case D::torque: return "torque";
    case D::torque_constant: return "torque constant";
    case D::back_emf_constant: return "back-EMF constant";
    case D::rotational_damping: return "rotational damping";
  }
  return "quantity";
}

}  // namespace hil::config
