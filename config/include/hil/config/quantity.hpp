#pragma once
// Physical values in every file hilbench reads are written "<number> <unit>": `37.5 mm`,
// `8 ohm`, `0.01135 V*s/rad`. This is the one table of units (docs/units.md lists it) and the one
// parser. A loader asks for a value in the unit it stores (`m`, `deg/s`, `us`); the text is
// converted exactly where the two units differ by a power of ten: the number's decimal exponent
// is shifted before it is converted to binary, so `37.5 mm` read in `m` is the same double as
// `0.0375 m` (multiplying by 0.001 would round twice). Only units whose angles differ (deg, rad,
// rev) are converted by a multiplication.
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace hil::config {

enum class Dimension : std::uint8_t {
  length,
  angle,
  time,
  speed,
  acceleration,
  angular_rate,
  angular_acceleration,
  rate_random_walk,  // a gyro bias walk: angular rate per square root of time
  frequency,
  angle_per_tick,    // wheel angle per position tick of the motor firmware
  counts,            // ADC and BEMF counts
  mass,
  moment_of_inertia,
  voltage,
  current,
  resistance,
  inductance,
  torque,
  torque_constant,   // torque per current
  back_emf_constant, // voltage per angular rate
  rotational_damping,  // torque per angular rate
};

// The angle a unit's number counts in, for the conversions that are not powers of ten.
enum class AngleScale : std::uint8_t { none, radian, degree, revolution };

struct Unit {
  std::string_view symbol;  // as written in files: case and spelling exact
  Dimension dimension;
  // The unit is 10^decimal_exponent of its dimension's first unit in the table (after the
  // angle scale): `mm` is -3, `us` -6, `g*cm^2` -7.
  int decimal_exponent;
  AngleScale angle;
};

// Every unit of every dimension, each dimension's SI unit first (the order docs/units.md shows).
[[nodiscard]] std::span<const Unit> unit_table();
// The unit with this symbol, or nullptr.
[[nodiscard]] const Unit* find_unit(std::string_view symbol);
// "length", "angular rate", ...: for messages and the documentation.
[[nodiscard]] std::string_view dimension_name(Dimension dimension);
// The symbols of a dimension's units: "m, cm, mm".
[[nodiscard]] std::string units_of(Dimension dimension);

struct Quantity {
  std::optional<double> value;  // in the unit asked for, when the text parsed
  std::string problem;          // what is wrong and what to write instead, otherwise
};

// Parses "<number> <unit>" into the value in `unit` (a symbol of the table; another is a
// programming error and throws std::logic_error). The number is a decimal with an optional '-'
// and exponent; one or more spaces separate it from the unit.
[[nodiscard]] Quantity parse_quantity(std::string_view text, std::string_view unit);

// A plain decimal number (no unit): the grammar parse_quantity reads its number with.
[[nodiscard]] std::optional<double> parse_number(std::string_view text);

}  // namespace hil::config
