// Plant and map files: the fixtures load, and every kind of mistake is refused with file:line
// and a fix.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <stdexcept>

#include "plant_test_support.hpp"

namespace hil::emulator {
namespace {

using ::testing::HasSubstr;

class PlantFileErrors : public ::testing::Test {
 protected:
  std::string write(const std::string& name, const std::string& text) {
    const std::string path = std::string(HIL_BINARY_DIR) + "/plant_test_" + name + ".yaml";
    std::ofstream(path) << text;
    return path;
  }

  std::string load_error(const std::string& text) {
    const std::string path = write(::testing::UnitTest::GetInstance()->current_test_info()->name(), text);
    try {
      load_plant_config(path);
    } catch (const std::runtime_error& error) {
      return error.what();
    }
    ADD_FAILURE() << "accepted:\n" << text;
    return {};
  }
};

TEST(PlantFiles, FixturesLoadWithTheirMaps) {
  const PlantConfig mecanum = load_plant_config(plant_test::fixture("plants/mecanum.yaml"));
  EXPECT_EQ(mecanum.chassis.kind, plant::DriveKind::kMecanum);
  EXPECT_EQ(mecanum.map.walls.size(), 4U);
  EXPECT_EQ(mecanum.map.tape_lines.size(), 1U);
  EXPECT_TRUE(mecanum.wiring[3].connected);
  EXPECT_EQ(mecanum.wiring[3].wheel, 3);
  const PlantConfig differential = load_plant_config(plant_test::fixture("plants/differential.yaml"));
  EXPECT_EQ(differential.chassis.kind, plant::DriveKind::kDifferential);
  EXPECT_FALSE(differential.wiring[2].connected);
  EXPECT_DOUBLE_EQ(differential.chassis.mass_kg, 1.5);
}

TEST_F(PlantFileErrors, UnknownKeyNamesLineAndAcceptedKeys) {
  const std::string error = load_error("chassis:\n  kind: mecanum\n  colour: red\n");
  EXPECT_THAT(error, HasSubstr(":3:3: unknown key 'chassis.colour'"));
  EXPECT_THAT(error, HasSubstr("; the keys here: kind, mass, length"));
}

TEST_F(PlantFileErrors, MisspeltKeySuggestsTheNearestOne) {
  const std::string error = load_error("chassis:\n  kind: mecanum\nmotor:\n  resistence: 4 ohm\n");
  EXPECT_THAT(error, HasSubstr(":4:3: unknown key 'motor.resistence' (did you mean 'resistance'?)"));
}

TEST_F(PlantFileErrors, ValuesCarryTheirUnits) {
  EXPECT_THAT(load_error("chassis:\n  kind: mecanum\nmotor:\n  resistance: 4\n"),
              HasSubstr(":4:15: motor.resistance: '4' has no unit; write e.g. '1.5 ohm' (units: ohm)"));
  EXPECT_THAT(load_error("chassis:\n  kind: mecanum\n  wheel_radius: 3 s\n"),
              HasSubstr(":3:17: chassis.wheel_radius: '3 s': unit 's' does not fit here (a length); "
                        "use one of: m, cm, mm"));
  // 37.5 mm is the very double 0.0375 m is: decimal units scale exactly.
  const std::string path = write("millimetres", "chassis:\n  kind: mecanum\n  slip_speed: 5 cm/s\n  wheel_radius: 37.5 mm\n");
  EXPECT_EQ(load_plant_config(path).chassis.wheel_radius_m, 0.0375);
}

TEST_F(PlantFileErrors, TheOldFormIsRefusedWithItsReplacementLine) {
  EXPECT_THAT(load_error("chassis:\n  kind: mecanum\n  wheel_radius_m: 0.0375\n"),
              HasSubstr(":3:3: 'wheel_radius_m' is the old form; write 'wheel_radius: 0.0375 m'"));
  EXPECT_THAT(load_error("physics_step_us: 500\nchassis:\n  kind: mecanum\n"),
              HasSubstr(":1:1: 'physics_step_us' is the old form; write 'physics_step: 500 us'"));
  EXPECT_THAT(load_error("chassis:\n  kind: mecanum\nimu:\n  bias_walk_dps_per_sqrt_s: 0.005\n"),
              HasSubstr(":4:3: 'bias_walk_dps_per_sqrt_s' is the old form; write "
                        "'bias_walk: 0.005 deg/s/sqrt(s)'"));
}

TEST_F(PlantFileErrors, BadValuesAreRefused) {
  EXPECT_THAT(load_error("chassis:\n  kind: mecanum\n  mass: heavy\n"),
              HasSubstr(":3:9: chassis.mass: 'heavy' is not a number with a unit"));
  EXPECT_THAT(load_error("chassis:\n  kind: mecanum\n  mass: -2 kg\n"),
              HasSubstr(":3:9: chassis.mass: '-2 kg' is out of range; write a value > 0"));
  EXPECT_THAT(load_error("chassis:\n  kind: tank\n"),
              HasSubstr(":2:9: chassis.kind: 'tank' is not one of: differential, mecanum"));
  EXPECT_THAT(load_error("motor:\n  gear_ratio: 30\n"),
              HasSubstr("missing required key 'chassis.kind'; add it (see docs/plant-file.md)"));
  EXPECT_THAT(load_error("chassis: [1, 2\n"), HasSubstr("YAML syntax error"));
  // A fuzzer found a width of 2e22 m, which overflowed Box2D's floats within 50 ms of driving.
  EXPECT_THAT(load_error("chassis:\n  kind: mecanum\n  width: 2.0e22 m\n"),
              HasSubstr("outside the small mobile robots this plant simulates"));
  EXPECT_THAT(load_error("chassis:\n  kind: mecanum\n  mass: 80 kg\n"),
              HasSubstr("a mass above 50 kg"));
}

TEST_F(PlantFileErrors, WiringMistakesAreRefused) {
  const std::string base = "chassis:\n  kind: differential\nwiring:\n";
  EXPECT_THAT(load_error(base + "  - {port: 0, wheel: front_left}\n"),
              HasSubstr(":4:22: wiring[0].wheel: 'front_left' is not one of: left, right"));
  EXPECT_THAT(load_error(base + "  - {port: 0, wheel: left}\n  - {port: 1, wheel: left}\n"),
              HasSubstr(":5:22: wiring[1].wheel: wheel left is driven by two ports"));
  EXPECT_THAT(load_error(base + "  - {port: 4, wheel: left}\n"),
              HasSubstr(":4:12: wiring[0].port: '4' is not a whole number in [0, 3]"));
}

TEST_F(PlantFileErrors, UnstablePhysicsStepIsRefusedWithTheLimit) {
  const std::string error =
      load_error("chassis:\n  kind: mecanum\n  mass: 0.3 kg\n  slip_speed: 0.005 m/s\n");
  EXPECT_THAT(error, HasSubstr("too coarse"));
  EXPECT_THAT(error, HasSubstr("lower physics_step to at most"));
}

TEST_F(PlantFileErrors, ControlCharactersInAPathAreRefusedWithTheLine) {
  // A NUL inside the map path used to cut the whole error message short at the NUL.
  const std::string error =
      load_error(std::string("chassis:\n  kind: mecanum\nmap: \"arena\\0.yaml\"\n"));
  EXPECT_THAT(error, HasSubstr(":3:6: map: contains a control character"));
}

TEST_F(PlantFileErrors, MapErrorsNameTheMapFile) {
  const std::string map = write("bad_map", "walls:\n  - {from: [0 m, 0 m]}\n");
  const std::string error = load_error("chassis:\n  kind: mecanum\nmap: " + map + "\n");
  EXPECT_THAT(error, HasSubstr("plant_test_bad_map.yaml:2:5: missing required key 'walls[0].to'"));
  const std::string old = write("old_map", "start: {x_m: 0.3, y_m: 0.6, heading_deg: 0}\n");
  EXPECT_THAT(load_error("chassis:\n  kind: mecanum\nmap: " + old + "\n"),
              HasSubstr("plant_test_old_map.yaml:1:9: 'x_m' is the old form; write 'x: 0.3 m'"));
  const std::string old_wall = write("old_wall", "walls:\n  - {from_m: [0.0, 1.2], to_m: [2, 1.2]}\n");
  EXPECT_THAT(load_error("chassis:\n  kind: mecanum\nmap: " + old_wall + "\n"),
              HasSubstr("plant_test_old_wall.yaml:2:6: 'from_m' is the old form; write "
                        "'from: [0.0 m, 1.2 m]'"));
}

TEST_F(PlantFileErrors, AMapThatIsNotAFileIsRefusedAtTheMapLine) {
  // Found by fuzzing: yaml-cpp threw out of its reader (and leaked) when handed a directory,
  // and a missing map was reported without the plant file's line that names it.
  const std::string directory =
      load_error("chassis:\n  kind: mecanum\nmap: " + std::string(HIL_BINARY_DIR) + "\n");
  EXPECT_THAT(directory, HasSubstr(":3:6: map: '"));
  EXPECT_THAT(directory, HasSubstr("which is a directory, not a map file"));
  const std::string missing = load_error("chassis:\n  kind: mecanum\nmap: ../ mmaps/arena.yaml\n");
  EXPECT_THAT(missing, HasSubstr(":3:6: map: '../ mmaps/arena.yaml' resolves to"));
  EXPECT_THAT(missing, HasSubstr("which is not a file that exists"));
}

TEST(PlantConfigValidation, DefaultWiringDrivesEveryWheelOnce) {
  PlantConfig config;
  config.chassis.kind = plant::DriveKind::kDifferential;
  config.wiring = plant::default_wiring(config.chassis.kind);
  EXPECT_TRUE(config.wiring[1].connected);
  EXPECT_EQ(config.wiring[1].wheel, 1);
  EXPECT_FALSE(config.wiring[2].connected);
  EXPECT_NO_THROW(Plant(config, 1));
  config.wiring[2] = {true, 0, 1};  // a second port on the left wheel
  EXPECT_THROW(Plant(config, 1), std::invalid_argument);
}

TEST(PlantConfigValidation, CodeBuiltConfigIsCheckedToo) {
  PlantConfig config;
  config.imu.mounting = {{{1, 0, 0}, {1, 0, 0}, {0, 0, 1}}};
  EXPECT_THROW(Plant(config, 1), std::invalid_argument);
}

}  // namespace
}  // namespace hil::emulator
