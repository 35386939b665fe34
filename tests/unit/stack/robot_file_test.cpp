// The robot-file loader: the fixtures load with their units converted; unknown keys, missing
// units and invalid values fail with file:line and what to do; every key the loader accepts is
// documented in docs/robot-file.md (and nothing documented is unknown to it).

#include "hil/stack/robot_file.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <numbers>
#include <regex>
#include <set>
#include <sstream>
#include <string>

namespace hil::stack {
namespace {

const std::string kRoot = HIL_SOURCE_DIR;
constexpr double kExact = 1e-12;  // decimal prefixes convert exactly, angles by one multiplication

const char* const kMinimal = R"(format: 1
name: test
drivetrain: mecanum
geometry:
  wheel_radius: 37.5 mm
  wheelbase: 120 mm
  track_width: 150 mm
motors:
  front_left: {port: 0, ticks_to_rad: 0.0031 rad/tick}
  front_right: {port: 1, inverted: true, ticks_to_rad: 0.0031 rad/tick}
  back_left: {port: 2, ticks_to_rad: 0.0031 rad/tick}
  back_right: {port: 3, inverted: true, ticks_to_rad: 0.0031 rad/tick}
)";

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// The message of the error parsing `text` raises (empty when it parses).
std::string error_of(const std::string& text) {
  try {
    (void)parse_robot_file(text, "robot.yaml");
  } catch (const config::FileError& error) {
    return error.what();
  }
  return "";
}

#define EXPECT_CONTAINS(haystack, needle) \
  EXPECT_NE(std::string(haystack).find(needle), std::string::npos) << (haystack)

TEST(RobotFile, MecanumFixtureLoadsWithUnitsConverted) {
  const RobotConfig c = load_robot_file(kRoot + "/fixtures/robots/mecanum.yaml").config;
  EXPECT_EQ(c.name, "mecanum-375");
  EXPECT_EQ(c.geometry.drivetrain, Drivetrain::mecanum);
  EXPECT_NEAR(c.geometry.wheel_radius_m, 0.0375, kExact);
  EXPECT_NEAR(c.geometry.wheelbase_m, 0.160, kExact);
  EXPECT_NEAR(c.geometry.track_width_m, 0.180, kExact);
  ASSERT_EQ(drivetrain_of(c.motors), Drivetrain::mecanum);
  const MotorCalibration& front_right = at(c.motors, MecanumWheel::front_right);
  EXPECT_EQ(front_right.port, 1);
  EXPECT_FALSE(front_right.inverted);  // the fixture plant turns every wheel forward on +duty
  EXPECT_NEAR(front_right.ticks_to_rad, 0.00316, kExact);
  EXPECT_NEAR(at(c.motors, MecanumWheel::back_right).ticks_to_rad, 0.00305, kExact);
  EXPECT_EQ(at(c.motors, MecanumWheel::back_right).bemf_offset_counts, 36);
  EXPECT_NEAR(c.encoder.jump_limit_rad, 10.0 * std::numbers::pi, kExact);
  EXPECT_NEAR(c.limits.deceleration_m_s2, 0.3, kExact);
  EXPECT_NEAR(c.completion.angle_tolerance_rad, 2.0 * std::numbers::pi / 180.0, kExact);
  EXPECT_NEAR(c.completion.settle_s, 0.1, kExact);
  EXPECT_NEAR(c.guards.stall_duration_s, 0.3, kExact);
  EXPECT_NEAR(c.control_period_s, 0.01, kExact);
  EXPECT_EQ(c.firmware.velocity_unit, VelocityUnit::ticks_per_second);
}

TEST(RobotFile, DifferentialFixtureUsesV17UnitsAndDefaults) {
  const RobotConfig c = load_robot_file(kRoot + "/fixtures/robots/differential_v17.yaml").config;
  EXPECT_EQ(c.geometry.drivetrain, Drivetrain::differential);
  EXPECT_EQ(c.firmware.velocity_unit, VelocityUnit::ticks_per_sample);
  EXPECT_NEAR(c.firmware.bemf_sample_rate_hz, 200.0, kExact);
  ASSERT_EQ(drivetrain_of(c.motors), Drivetrain::differential);
  EXPECT_EQ(at(c.motors, DifferentialWheel::right).port, 3);
  EXPECT_NEAR(at(c.motors, DifferentialWheel::left).ticks_to_rad, 1.8e-5, kExact);
  EXPECT_NEAR(c.drive[2].kp, 0.2, kExact);
  const RobotConfig defaults;
  EXPECT_EQ(c.motion.distance.kp, defaults.motion.distance.kp);  // not in the file: default
  EXPECT_EQ(c.speed_mode.ack_timeout_s, 0.5);
}

TEST(RobotFile, MinimalFileIsEnough) {
  EXPECT_EQ(error_of(kMinimal), "");
}

TEST(RobotFile, UnknownKeyIsAnErrorWithItsLine) {
  const std::string e = error_of(std::string(kMinimal) + "wheel_radius: 37.5 mm\n");
  EXPECT_CONTAINS(e, "robot.yaml:13:1: unknown key 'wheel_radius'");
  EXPECT_CONTAINS(e, "docs/robot-file.md");
}

TEST(RobotFile, UnknownNestedKeyIsAnError) {
  const std::string e = error_of(replaced(kMinimal, "  wheelbase: 120 mm\n",
                                          "  wheelbase: 120 mm\n  wheel_base: 120 mm\n"));
  EXPECT_CONTAINS(e, "robot.yaml:7:3: unknown key 'geometry.wheel_base'");
  const std::string motor = error_of(replaced(kMinimal, "{port: 0,", "{port: 0, invert: true,"));
  EXPECT_CONTAINS(motor, "robot.yaml:9:");
  EXPECT_CONTAINS(motor, "unknown key 'motors.front_left.invert'");
}

TEST(RobotFile, MissingUnitIsAnError) {
  const std::string e = error_of(replaced(kMinimal, "37.5 mm", "37.5"));
  EXPECT_CONTAINS(e, "robot.yaml:5:17: geometry.wheel_radius: '37.5' has no unit");
  EXPECT_CONTAINS(e, "write e.g. '1.5 m' (units: m, cm, mm)");
}

TEST(RobotFile, WrongKindOfUnitIsAnError) {
  const std::string e = error_of(replaced(kMinimal, "37.5 mm", "37.5 ms"));
  EXPECT_CONTAINS(e, "robot.yaml:5:17: geometry.wheel_radius: '37.5 ms': unit 'ms' does not fit");
}

TEST(RobotFile, InvalidValuesAreErrors) {
  EXPECT_CONTAINS(error_of(replaced(kMinimal, "37.5 mm", "-37.5 mm")),
                  "robot.yaml:5:17: geometry.wheel_radius: '-37.5 mm' is out of range; write a "
                  "value > 0");
  EXPECT_CONTAINS(error_of(replaced(kMinimal, "mecanum", "tank")),
                  "robot.yaml:3:13: drivetrain: 'tank' is not one of: differential, mecanum");
  EXPECT_CONTAINS(error_of(replaced(kMinimal, "inverted: true,", "inverted: yes please,")),
                  "motors.front_right.inverted: 'yes please' is not a boolean");
  EXPECT_CONTAINS(error_of(replaced(kMinimal, "{port: 0,", "{port: 7,")),
                  "motors.front_left.port: '7' is not a whole number in [0, 3]");
  EXPECT_CONTAINS(
      error_of(std::string(kMinimal) + "encoder: {velocity_alpha: 1.5}\n"),
      "robot.yaml:13:27: encoder.velocity_alpha: '1.5' is out of range; write a value in (0, 1]");
  EXPECT_CONTAINS(error_of(std::string(kMinimal) + "encoder: {velocity_alpha: 0.5 rad}\n"),
                  "is not a plain number; this key takes a number without unit");
  EXPECT_CONTAINS(error_of(replaced(kMinimal, "{port: 0,", "{port: 0, bemf_offset: 2.5 counts,")),
                  "motors.front_left.bemf_offset: '2.5 counts' is not a whole number of counts");
}

TEST(RobotFile, FormatVersionIsChecked) {
  EXPECT_CONTAINS(error_of(replaced(kMinimal, "format: 1", "format: 2")),
                  "robot.yaml:1:9: format: format 2 is not supported; this build reads format: 1");
  EXPECT_CONTAINS(error_of(replaced(kMinimal, "format: 1\n", "")),
                  "missing required key 'format'");
}

TEST(RobotFile, MotorsMustMatchTheDrivetrain) {
  const std::string missing = error_of(replaced(
      kMinimal, "  back_right: {port: 3, inverted: true, ticks_to_rad: 0.0031 rad/tick}\n", ""));
  EXPECT_CONTAINS(missing, "robot.yaml:9:");
  EXPECT_CONTAINS(missing, "motors.back_right: missing motor 'back_right'");
  EXPECT_CONTAINS(error_of(replaced(kMinimal, "{port: 2,", "{port: 1,")),
                  "motors.back_left.port: port 1 is already used by motor 'front_right'");
}

TEST(RobotFile, TrackWidthIsOnlyForMecanum) {
  std::string differential = replaced(kMinimal, "drivetrain: mecanum", "drivetrain: differential");
  EXPECT_CONTAINS(error_of(differential), "unknown key 'geometry.track_width'");
}

TEST(RobotFile, YamlSyntaxErrorHasItsLine) {
  EXPECT_CONTAINS(error_of(replaced(kMinimal, "  wheelbase: 120 mm", "  wheelbase: [120 mm")),
                  "robot.yaml:");
  EXPECT_CONTAINS(error_of("format: 1\nname: [\n"), "YAML syntax error");
}

TEST(RobotFile, MissingFileSaysSo) {
  try {
    (void)load_robot_file("/nonexistent/robot.yaml");
    FAIL() << "no error";
  } catch (const config::FileError& error) {
    EXPECT_CONTAINS(error.what(), "/nonexistent/robot.yaml: cannot open the robot file");
  }
}

// Keys in the first column of the reference's tables: | `key` | ...
std::set<std::string> documented_keys() {
  std::ifstream in(kRoot + "/docs/robot-file.md");
  EXPECT_TRUE(in.good()) << "docs/robot-file.md missing";
  const std::regex row(R"(^\| `([^`]+)` \|)");
  std::set<std::string> keys;
  std::string line;
  std::smatch match;
  while (std::getline(in, line)) {
    if (std::regex_search(line, match, row)) keys.insert(match[1]);
  }
  return keys;
}

std::set<std::string> accepted_keys() {
  std::set<std::string> keys;
  for (const char* robot : {"mecanum.yaml", "differential.yaml", "differential_v17.yaml"}) {
    for (const std::string& key :
         load_robot_file(kRoot + "/fixtures/robots/" + robot).accepted_keys) {
      keys.insert(key);
    }
  }
  return keys;
}

TEST(RobotFileReference, EveryAcceptedKeyIsDocumented) {
  const std::set<std::string> documented = documented_keys();
  const std::set<std::string> accepted = accepted_keys();
  ASSERT_GT(accepted.size(), 50U);  // sanity: the loader really reported its keys
  for (const std::string& key : accepted) {
    EXPECT_TRUE(documented.count(key)) << "the loader accepts '" << key
                                       << "' but docs/robot-file.md does not document it";
  }
}

TEST(RobotFileReference, EveryDocumentedKeyIsAccepted) {
  const std::set<std::string> accepted = accepted_keys();
  for (const std::string& key : documented_keys()) {
    EXPECT_TRUE(accepted.count(key)) << "docs/robot-file.md documents '" << key
                                     << "' but the loader does not accept it";
  }
}

}  // namespace
}  // namespace hil::stack
