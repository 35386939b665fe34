// The scenario loader: what a correct file becomes, and that every mistake a user can make is
// reported with file:line and what to do.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "hil/bench/scenario/scenario_file.hpp"
#include "hil/protocol/messages.hpp"
#include "scenario_text.hpp"

namespace hil::bench::scenario {
namespace {

using test::kValidMecanum;
using test::load_error;
using test::replaced;
using ::testing::HasSubstr;
using ::testing::StartsWith;

TEST(ScenarioFile, ValidFileLoadsWithUnitsConverted) {
  const Scenario s = test::parse(kValidMecanum).scenario;
  EXPECT_EQ(s.name, "test");
  EXPECT_EQ(s.link, transport::LinkSpec{transport::InprocLink{}});
  EXPECT_EQ(s.seed, 1U);
  EXPECT_DOUBLE_EQ(s.max_duration_s, 10.0);
  EXPECT_EQ(s.sample_period_us, 20'000U);
  ASSERT_EQ(s.mission.size(), 1U);
  EXPECT_EQ(s.mission[0].kind, "strafe_right");
  EXPECT_EQ(s.mission[0].line, 13);
  EXPECT_EQ(s.mission[0].expect.reason, stack::TerminationReason::distance_reached);
  ASSERT_EQ(s.mission[0].expect.wheels.size(), 4U);
  EXPECT_EQ(s.mission[0].expect.wheels[1], WheelDirection::backward);
  EXPECT_EQ(s.mission[0].expect.command_signs[3], CommandSign::negative);
  // The wiring override replaced the plant's: port 1 drives front-right reversed.
  EXPECT_TRUE(s.plant.wiring[1].connected);
  EXPECT_EQ(s.plant.wiring[1].polarity, -1);
  EXPECT_TRUE(s.expect.mission_succeeds.value_or(false));
  // The map as a spawned hilemu is given it: resolved against the scenario's directory.
  EXPECT_EQ(s.map_file,
            (std::filesystem::path(HIL_SOURCE_DIR) / "fixtures/maps/open_floor.yaml").lexically_normal());
}

TEST(ScenarioFile, EveryBundledScenarioLoads) {
  std::size_t loaded = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(test::fixture_dir())) {
    if (entry.path().extension() != ".yaml") continue;
    EXPECT_NO_THROW((void)load_scenario_file(entry.path().string(), "bundled")) << entry.path();
    ++loaded;
  }
  EXPECT_GE(loaded, 20U);
}

TEST(ScenarioFile, TypoedKeyNamesFileLineAndKey) {
  const std::string error = load_error(replaced(kValidMecanum, "max_duration:", "max_durration:"));
  EXPECT_THAT(error, StartsWith("test.yaml:11:1: unknown key 'max_durration' (did you mean 'max_duration'?)"));
  EXPECT_THAT(error, HasSubstr("docs/scenario-file.md"));
}

TEST(ScenarioFile, TypoedNestedKeyNamesItsFullPath) {
  const std::string error = load_error(replaced(kValidMecanum, "reason:", "reasn:"));
  EXPECT_THAT(error, StartsWith("test.yaml:15:"));
  EXPECT_THAT(error, HasSubstr("unknown key 'mission[0].expect.reasn'"));
}

TEST(ScenarioFile, AKeyThatIsAMappingIsRefusedAtIt) {
  // Found by fuzzing: YAML's "? key" form makes a mapping a key, and reading it as a name threw
  // yaml-cpp's conversion error out of the loader.
  const std::string error = load_error(replaced(kValidMecanum, "reason:", "? {a: 1}\n      : x\n      reason:"));
  EXPECT_THAT(error, StartsWith("test.yaml:15:"));
  EXPECT_THAT(error, HasSubstr("a key must be a plain name, not a list or a mapping"));
}

TEST(ScenarioFile, MissingUnitSaysWhichUnitsAreAccepted) {
  const std::string error = load_error(replaced(kValidMecanum, "max_duration: 10 s", "max_duration: 10"));
  EXPECT_THAT(error, StartsWith("test.yaml:11:15: max_duration: '10' has no unit"));
  EXPECT_THAT(error, HasSubstr("s, ms, us"));
}

TEST(ScenarioFile, TheOldFormIsRefusedWithItsReplacementLine) {
  // A step option: the DSL would otherwise refuse the step for having no goal.
  EXPECT_THAT(load_error(replaced(kValidMecanum, "{distance: 20 cm,", "{cm: 20,")),
              StartsWith("test.yaml:13:20: 'cm' is the old form; write 'distance: 20 cm'"));
  EXPECT_THAT(load_error(replaced(kValidMecanum, "{distance: 20 cm, speed: 0.6}",
                                  "{until: {after_cm: 15}, speed: 0.6}")),
              StartsWith("test.yaml:13:28: 'after_cm' is the old form; write 'after_distance: 15 cm'"));
  EXPECT_THAT(load_error(replaced(kValidMecanum, "- strafe_right: {distance: 20 cm, speed: 0.6}",
                                  "- turn_left: {degrees: 90}")),
              StartsWith("test.yaml:13:17: 'degrees' is the old form; write 'angle: 90 deg'"));
}

TEST(ScenarioFile, AFaultParameterOfTheOldFormIsRefusedWithItsReplacementLine) {
  const std::string faulted = replaced(kValidMecanum, "max_duration: 10 s",
                                       "max_duration: 10 s\nfaults:\n  - {kind: delay, delay_us: 30000, at: 0 s}");
  EXPECT_THAT(load_error(faulted), HasSubstr("'delay_us' is the old form; write 'delay: 30000 us'"));
  EXPECT_THAT(load_error(replaced(faulted, "kind: delay, delay_us: 30000", "kind: battery_sag, voltage_drop_v: 1.5")),
              HasSubstr("'voltage_drop_v' is the old form; write 'voltage_drop: 1.5 V'"));
}

TEST(ScenarioFile, DecimalUnitsAreExact) {
  // The DSL counts in cm: 0.2 m is read as the very 20 the old `cm: 20` gave.
  const Scenario metres = test::parse(replaced(kValidMecanum, "20 cm", "0.2 m")).scenario;
  EXPECT_EQ(metres.mission[0].step.name(), "strafe_right(cm=20, speed=0.6)");
}

TEST(ScenarioFile, WrongUnitIsRejected) {
  const std::string error = load_error(replaced(kValidMecanum, "max_duration: 10 s", "max_duration: 10 cm"));
  EXPECT_THAT(error, HasSubstr("test.yaml:11:15: max_duration: '10 cm': unit 'cm' does not fit here (a time); use one of: s, ms, us"));
}

TEST(ScenarioFile, OutOfRangeValueIsRejectedByTheDsl) {
  const std::string error = load_error(replaced(kValidMecanum, "speed: 0.6", "speed: 1.5"));
  EXPECT_THAT(error, StartsWith("test.yaml:13:"));
  EXPECT_THAT(error, HasSubstr("out of range"));
}

TEST(ScenarioFile, UnknownWheelNameIsAnUnknownKey) {
  const std::string error = load_error(replaced(kValidMecanum, "back_right: forward}", "rear_right: forward}"));
  EXPECT_THAT(error, HasSubstr("unknown key 'mission[0].expect.wheels.rear_right'"));
}

TEST(ScenarioFile, BadDirectionWordListsTheChoices) {
  const std::string error = load_error(replaced(kValidMecanum, "front_left: forward", "front_left: ahead"));
  EXPECT_THAT(error, HasSubstr("test.yaml:16:28: mission[0].expect.wheels.front_left: 'ahead' is not one of: forward, backward, still"));
}

TEST(ScenarioFile, StepWithoutGoalOrConditionIsRejected) {
  const std::string error = load_error(replaced(kValidMecanum, "{distance: 20 cm, speed: 0.6}", "{speed: 0.6}"));
  EXPECT_THAT(error, StartsWith("test.yaml:13:"));
  EXPECT_THAT(error, HasSubstr("fix the step's options"));
}

TEST(ScenarioFile, UnknownStepKindListsTheKinds) {
  const std::string error = load_error(replaced(kValidMecanum, "strafe_right:", "strafe_rigth:"));
  EXPECT_THAT(error, HasSubstr("test.yaml:13:5: 'strafe_rigth' is not a mission step; write one of drive_forward"));
}

TEST(ScenarioFile, UnknownReasonListsTheReasons) {
  const std::string error = load_error(replaced(kValidMecanum, "reason: distance_reached", "reason: done"));
  EXPECT_THAT(error, HasSubstr("'done' is not a termination reason; use one of completed, distance_reached"));
}

TEST(ScenarioFile, FaultKindAndParametersAreChecked) {
  const std::string base = replaced(kValidMecanum, "mission:", "faults:\n  - FAULT\nmission:");
  EXPECT_THAT(load_error(replaced(base, "FAULT", "{kind: imu_bais}")),
              HasSubstr("'imu_bais' is not a fault kind; use one of bit_errors"));
  EXPECT_THAT(load_error(replaced(base, "FAULT", "{kind: ports_swapped, port_a: 2, port_b: 2}")),
              HasSubstr("port_a and port_b are both 2"));
  EXPECT_THAT(load_error(replaced(base, "FAULT", "{kind: ports_swapped, probability: 0.1}")),
              HasSubstr("unknown key 'faults[0].probability'"));
  EXPECT_THAT(load_error(replaced(base, "FAULT", "{kind: imu_bias, at: 1 s, at_step: x}")),
              HasSubstr("give either 'at'"));
  const Scenario s =
      test::parse(replaced(base, "FAULT", "{kind: motor_dead, port: 3, at_step: go, offset: 200 ms, duration: 1 s}"))
          .scenario;
  ASSERT_EQ(s.faults.size(), 1U);
  EXPECT_EQ(s.faults[0].start.step, "go");
  EXPECT_EQ(s.faults[0].start.offset_us, 200'000U);
  EXPECT_EQ(s.faults[0].duration_us, 1'000'000U);
}

TEST(ScenarioFile, RobotAndPlantMustShareTheDrivetrain) {
  const std::string error =
      load_error(replaced(kValidMecanum, "../../plants/mecanum.yaml", "../../plants/differential.yaml"));
  EXPECT_THAT(error, HasSubstr("pair the robot with a plant of the same drivetrain"));
}

TEST(ScenarioFile, MissingReferencedFileSaysPathsAreRelative) {
  const std::string error = load_error(replaced(kValidMecanum, "../../robots/mecanum_inverted_right.yaml", "robots/mecanum.yaml"));
  EXPECT_THAT(error, StartsWith("test.yaml:3:8: robot:"));
  EXPECT_THAT(error, HasSubstr("relative to the scenario file"));
}

TEST(ScenarioFile, AReferencedNameTheFileSystemRefusesIsNamedWithItsReason) {
  // 300 bytes: longer than any Linux file-name component (NAME_MAX is 255).
  const std::string too_long = std::string(300, 'x') + "/plant.yaml";
  const std::string error = load_error(replaced(kValidMecanum, "../../plants/mecanum.yaml", too_long));
  EXPECT_THAT(error, StartsWith("test.yaml:4:8: plant:"));
  EXPECT_THAT(error, HasSubstr("cannot be looked up: File name too long"));
}

TEST(ScenarioFile, OtherFormatVersionIsRejected) {
  EXPECT_THAT(load_error(replaced(kValidMecanum, "format: 1", "format: 2")),
              HasSubstr("reads scenario format 1"));
}

TEST(ScenarioFile, WiringOverrideIsChecked) {
  EXPECT_THAT(load_error(replaced(kValidMecanum, "{port: 2, wheel: back_left}", "{port: 2, wheel: front_left}")),
              HasSubstr("wheel front_left is driven by two ports"));
  EXPECT_THAT(load_error(replaced(kValidMecanum, "{port: 2, wheel: back_left}", "{port: 2, wheel: left}")),
              HasSubstr("'left' is not a wheel of this plant"));
}

TEST(ScenarioFile, FlagAndCounterNamesAreResolvedWhenTheFileLoads) {
  const Scenario s = test::parse(std::string(kValidMecanum) +
                                 "expect:\n  firmware_flags: {set: [speed_mode_active], clear: "
                                 "[link_watchdog_tripped]}\n  link: {crc_errors: {max: 3}}\n")
                         .scenario;
  ASSERT_EQ(s.expect.firmware_flags_set.size(), 1U);
  EXPECT_EQ(s.expect.firmware_flags_set[0].bit, protocol::status_flag::kSpeedModeActive);
  ASSERT_EQ(s.expect.firmware_flags_clear.size(), 1U);
  EXPECT_EQ(s.expect.firmware_flags_clear[0].bit, protocol::status_flag::kLinkWatchdogTripped);
  ASSERT_EQ(s.expect.link.size(), 1U);
  EXPECT_EQ(s.expect.link[0].counter.member, &trace::LinkStatistics::crc_errors);
  EXPECT_EQ(s.expect.link[0].bounds.max, 3.0);
}

TEST(ScenarioFile, TheLinkIsParsedWhenTheFileLoads) {
  const std::string can = replaced(kValidMecanum, "max_duration:", "link: can:vcan1\nmax_duration:");
  EXPECT_EQ(test::parse(can).scenario.link, transport::LinkSpec{transport::CanLink{"vcan1"}});
  const std::string bogus = replaced(kValidMecanum, "max_duration:", "link: bogus:x\nmax_duration:");
  EXPECT_THAT(load_error(bogus), StartsWith("test.yaml:11:7: link: link 'bogus:x': unknown link kind"));
}

TEST(ScenarioFile, InvalidYamlNamesTheLine) {
  EXPECT_THAT(load_error(replaced(kValidMecanum, "description: a valid", "description: [a valid")),
              StartsWith("test.yaml:"));
}

TEST(ScenarioFile, ConditionsNestAndFlagNamesAreChecked) {
  const std::string until = replaced(
      kValidMecanum, "{distance: 20 cm, speed: 0.6}",
      "{speed: 0.6, until: {any: [{after: 2 s}, {then: [{digital: {port: 1, level: true}}, {after_distance: 5 cm}]}]}}");
  EXPECT_EQ(load_error(until), "");
  EXPECT_THAT(load_error(replaced(until, "{after: 2 s}", "{after: 2 s, after_distance: 3 cm}")),
              HasSubstr("one condition per entry"));
  const std::string flags = std::string(kValidMecanum) + "expect:\n  firmware_flags: {set: [watchdog]}\n";
  EXPECT_THAT(load_error(flags), HasSubstr("'watchdog' is not a firmware flag; use one of link_watchdog_tripped"));
}

}  // namespace
}  // namespace hil::bench::scenario
