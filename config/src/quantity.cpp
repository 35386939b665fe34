#include "hil/config/quantity.hpp"

#include <charconv>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace hil::config {
namespace {

// The factors of the angle conversions, each one constant, as the loaders always multiplied.
constexpr double kRadiansPerDegree = std::numbers::pi / 180.0;
constexpr double kRadiansPerRevolution = 2.0 * std::numbers::pi;

double radians_per(AngleScale angle) {
  switch (angle) {
    case AngleScale::degree: return kRadiansPerDegree;
    case AngleScale::revolution: return kRadiansPerRevolution;
    case AngleScale::none:
    case AngleScale::radian: return 1.0;
  }
  return 1.0;
}

std::string_view trim(std::string_view text) {
  const auto first = text.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  const auto last = text.find_last_not_of(" \t");
  return text.substr(first, last - first + 1);
}

// `number` times 10^shift, rounded once: the shift goes into the decimal exponent of the text.
std::optional<double> parse_scaled(std::string_view number, int shift) {
  const std::optional<double> plain = parse_number(number);
  if (!plain || shift == 0 || *plain == 0.0) return plain;
  const auto e = number.find_first_of("eE");
  long long exponent = 0;
  if (e != std::string_view::npos) {
    std::string_view digits = number.substr(e + 1);
    if (!digits.empty() && digits.front() == '+') digits.remove_prefix(1);
    const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), exponent);
    // A finite non-zero number has an exponent of a few hundred at most.
    if (error != std::errc() || end != digits.data() + digits.size()) return std::nullopt;
  }
  std::string shifted(number.substr(0, e));
  shifted += 'e';
  shifted += std::to_string(exponent + shift);
  double value = 0.0;
  const auto [end, error] = std::from_chars(shifted.data(), shifted.data() + shifted.size(), value);
  if (error != std::errc() || end != shifted.data() + shifted.size() || !std::isfinite(value)) {
    return std::nullopt;
  }
  return value;
}

double convert_angle(double value, AngleScale from, AngleScale to) {
  if (from == to) return value;
  const double radians = value * radians_per(from);
  return to == AngleScale::radian || to == AngleScale::none ? radians : radians / radians_per(to);
}

}  // namespace

const Unit* find_unit(std::string_view symbol) {
  for (const Unit& unit : unit_table()) {
    if (unit.symbol == symbol) return &unit;
  }
  return nullptr;
}

std::string units_of(Dimension dimension) {
  std::string list;
  for (const Unit& unit : unit_table()) {
    if (unit.dimension != dimension) continue;
    if (!list.empty()) list += ", ";
    list += unit.symbol;
  }
  return list;
}

std::optional<double> parse_number(std::string_view text) {
  text = trim(text);
  double value = 0.0;
  const char* end = text.data() + text.size();
  const auto [stop, error] = std::from_chars(text.data(), end, value);
  if (error != std::errc() || stop != end || !std::isfinite(value)) return std::nullopt;
  return value;
}

Quantity parse_quantity(std::string_view text, std::string_view unit) {
  const Unit* target = find_unit(unit);
  if (target == nullptr) {
    throw std::logic_error("parse_quantity: '" + std::string(unit) + "' is not in the unit table");
  }
  const std::string accepted = units_of(target->dimension);
  const std::string_view body = trim(text);
  double ignored = 0.0;
  const auto [stop, error] = std::from_chars(body.data(), body.data() + body.size(), ignored);
  const auto length = static_cast<std::size_t>(stop - body.data());
  const std::string_view number = error == std::errc() ? body.substr(0, length) : std::string_view{};
  const std::string_view symbol = number.empty() ? std::string_view{} : trim(body.substr(length));
  // Messages are appended piecewise: GCC 12 warns falsely (-Wrestrict) on "literal" + string.
  std::string problem = "'";
  problem += body;
  if (!parse_number(number)) {
    problem += "' is not a number with a unit";
  } else if (symbol.empty()) {
    problem += "' has no unit";
  } else {
    const Unit* written = find_unit(symbol);
    if (written == nullptr || written->dimension != target->dimension) {
      problem += "': unit '";
      problem += symbol;
      problem += "' does not fit here (a ";
      problem += dimension_name(target->dimension);
      problem += "); use one of: ";
      problem += accepted;
      return {std::nullopt, problem};
    }
    const std::optional<double> scaled =
        parse_scaled(number, written->decimal_exponent - target->decimal_exponent);
    if (!scaled) {
      problem += "' is beyond the range of numbers in ";
      problem += unit;
      problem += "; check its exponent";
      return {std::nullopt, problem};
    }
    return {convert_angle(*scaled, written->angle, target->angle), {}};
  }
  problem += "; write e.g. '1.5 ";
  problem += accepted.substr(0, accepted.find(','));
  problem += "' (units: ";
  problem += accepted;
  problem += ")";
  return {std::nullopt, problem};
}

}  // namespace hil::config
