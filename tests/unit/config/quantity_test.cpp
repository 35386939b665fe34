// The quantity parser: conversions between units of a dimension, its messages, and the promise
// the loaders' trace hashes rest on: a value written with a decimal prefix (`37.5 mm`) is the very
// double its SI decimal text (`0.0375`) gives, for every value any fixture writes.
#include "hil/config/quantity.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <regex>
#include <string>

namespace hil::config {
namespace {

double value_of(const std::string& text, std::string_view unit) {
  const Quantity parsed = parse_quantity(text, unit);
  EXPECT_TRUE(parsed.value.has_value()) << text << ": " << parsed.problem;
  return parsed.value.value_or(std::nan(""));
}

std::string problem_of(const std::string& text, std::string_view unit) {
  const Quantity parsed = parse_quantity(text, unit);
  EXPECT_FALSE(parsed.value.has_value()) << text << " parsed";
  return parsed.problem;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// The decimal text moved by `shift` places with the digits alone (no exponent arithmetic, no
// from_chars): "37.5" and -3 give "0.0375". An independent way to the exactly scaled value.
std::string shifted_decimal(const std::string& number, int shift) {
  std::string sign;
  std::string digits = number;
  if (!digits.empty() && digits.front() == '-') {
    sign = "-";
    digits.erase(0, 1);
  }
  int exponent = 0;
  if (const auto e = digits.find_first_of("eE"); e != std::string::npos) {
    exponent = std::stoi(digits.substr(e + 1));
    digits.erase(e);
  }
  auto point = digits.find('.');
  if (point == std::string::npos) point = digits.size();
  digits.erase(std::remove(digits.begin(), digits.end(), '.'), digits.end());
  long position = static_cast<long>(point) + exponent + shift;  // digits before the point
  while (position <= 0) {
    digits.insert(0, "0");
    ++position;
  }
  while (static_cast<long>(digits.size()) < position) digits += '0';
  return sign + digits.substr(0, static_cast<std::size_t>(position)) + "." +
         digits.substr(static_cast<std::size_t>(position)) + "0";
}

TEST(Quantity, DecimalPrefixesScaleTheTextExactly) {
  // The plant fixtures' old values and their new forms: the same doubles, bit for bit.
  EXPECT_TRUE(same_bits(value_of("37.5 mm", "m"), 0.0375));
  EXPECT_TRUE(same_bits(value_of("2 mH", "H"), 0.002));
  EXPECT_TRUE(same_bits(value_of("10 g*cm^2", "kg*m^2"), 1.0e-6));
  EXPECT_TRUE(same_bits(value_of("500 g*cm^2", "kg*m^2"), 5.0e-5));
  EXPECT_TRUE(same_bits(value_of("-80 mm", "m"), -0.08));
  EXPECT_TRUE(same_bits(value_of("50 mm/s", "m/s"), 0.05));
  EXPECT_TRUE(same_bits(value_of("1 ms", "us"), 1000.0));
  // Where one multiplication rounds twice: 0.56 * 0.001 is 0.0005600000000000001.
  EXPECT_NE(0.56 * 0.001, 0.00056);
  EXPECT_TRUE(same_bits(value_of("0.56 mm", "m"), 0.00056));
  EXPECT_TRUE(same_bits(value_of("0.56e2 mm", "m"), 0.056));
  EXPECT_TRUE(same_bits(value_of("5.6E-1 mm", "m"), 0.00056));
  EXPECT_TRUE(same_bits(value_of("-0 mm", "m"), -0.0));
}

TEST(Quantity, AnglesConvertByOneMultiplication) {
  // The factor the robot and scenario loaders always used, pi/180 as one constant.
  EXPECT_TRUE(same_bits(value_of("2 deg", "rad"), 2.0 * (std::numbers::pi / 180.0)));
  EXPECT_TRUE(same_bits(value_of("5 rev", "rad"), 5.0 * (2.0 * std::numbers::pi)));
  EXPECT_TRUE(same_bits(value_of("90 deg/s", "rad/s"), 90.0 * (std::numbers::pi / 180.0)));
  // A value read in the unit it is written in is the number itself.
  EXPECT_TRUE(same_bits(value_of("0.05 deg/s", "deg/s"), 0.05));
  EXPECT_NEAR(value_of("1 rad", "deg"), 180.0 / std::numbers::pi, 1e-12);
  EXPECT_NEAR(value_of("0.005 deg/s/sqrt(s)", "rad/s/sqrt(s)"), 0.005 * std::numbers::pi / 180.0, 1e-18);
}

TEST(Quantity, MistakesSayWhatToWrite) {
  EXPECT_EQ(problem_of("37.5", "m"), "'37.5' has no unit; write e.g. '1.5 m' (units: m, cm, mm)");
  EXPECT_EQ(problem_of("37.5 ms", "m"),
            "'37.5 ms': unit 'ms' does not fit here (a length); use one of: m, cm, mm");
  EXPECT_EQ(problem_of("8 Ohm", "ohm"),
            "'8 Ohm': unit 'Ohm' does not fit here (a resistance); use one of: ohm");
  EXPECT_EQ(problem_of("fast m/s", "m/s"),
            "'fast m/s' is not a number with a unit; write e.g. '1.5 m/s' (units: m/s, cm/s, mm/s)");
  EXPECT_NE(problem_of("inf m", "m").find("is not a number with a unit"), std::string::npos);
  EXPECT_NE(problem_of("1e400 m", "m").find("is not a number with a unit"), std::string::npos);
  EXPECT_NE(problem_of("1e307 m", "mm").find("beyond the range of numbers in mm"), std::string::npos);
  EXPECT_THROW((void)parse_quantity("1 m", "furlong"), std::logic_error);
}

TEST(Quantity, TheUnitMayFollowWithoutASpace) {
  EXPECT_TRUE(same_bits(value_of("37.5mm", "m"), 0.0375));
  EXPECT_TRUE(same_bits(value_of("  20   cm ", "cm"), 20.0));
}

TEST(Quantity, EveryValueTheFixturesWriteIsItsExactSiDecimal) {
  const std::regex quantity(R"(:\s*\[?\s*(-?[0-9][0-9.]*(?:[eE][-+]?[0-9]+)?) ([A-Za-z][A-Za-z0-9*/^()]*))");
  const std::regex more(R"(,\s*(-?[0-9][0-9.]*(?:[eE][-+]?[0-9]+)?) ([A-Za-z][A-Za-z0-9*/^()]*)\s*\])");
  std::size_t checked = 0;
  std::size_t prefixed = 0;
  for (const auto& entry :
       std::filesystem::recursive_directory_iterator(std::string(HIL_SOURCE_DIR) + "/fixtures")) {
    if (entry.path().extension() != ".yaml") continue;
    std::ifstream in(entry.path());
    std::string line;
    while (std::getline(in, line)) {
      line = line.substr(0, line.find('#'));
      for (const std::regex* pattern : {&quantity, &more}) {
        for (std::sregex_iterator it(line.begin(), line.end(), *pattern), end; it != end; ++it) {
          const Unit* unit = find_unit((*it)[2].str());
          if (unit == nullptr) continue;  // a word after a number, not a unit
          const Unit& si = *std::find_if(unit_table().begin(), unit_table().end(),
                                         [&](const Unit& u) { return u.dimension == unit->dimension; });
          if (unit->angle != si.angle) continue;  // deg -> rad: a multiplication, tested above
          const std::string decimal = shifted_decimal((*it)[1].str(), unit->decimal_exponent);
          const double expected = std::strtod(decimal.c_str(), nullptr);
          const double parsed = value_of((*it)[1].str() + " " + (*it)[2].str(), si.symbol);
          EXPECT_TRUE(same_bits(parsed, expected))
              << entry.path() << ": '" << (*it)[0] << "' gives " << parsed << ", its SI decimal "
              << decimal << " gives " << expected;
          ++checked;
          prefixed += unit->decimal_exponent != 0 ? 1 : 0;
        }
      }
    }
  }
  EXPECT_GT(checked, 500U) << "the fixtures' quantities were not found";
  EXPECT_GT(prefixed, 100U) << "too few values with a decimal prefix (mm, ms, g*cm^2) were checked";
}

}  // namespace
}  // namespace hil::config
