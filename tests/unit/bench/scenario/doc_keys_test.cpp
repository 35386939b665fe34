// docs/scenario-file.md is the reference for every key: this test fails when the loader
// accepts a key the reference does not list.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "hil/bench/scenario/scenario_file.hpp"
#include "scenario_text.hpp"

namespace hil::bench::scenario {
namespace {

// The first column of the Keys table: rows "| `key` | ...".
std::set<std::string> documented_keys() {
  std::ifstream in(std::string(HIL_SOURCE_DIR) + "/docs/scenario-file.md");
  std::set<std::string> keys;
  const std::regex row(R"(^\| `([^`]+)` \|)");
  std::string line;
  std::smatch match;
  while (std::getline(in, line)) {
    if (std::regex_search(line, match, row)) keys.insert(match[1]);
  }
  return keys;
}

// A scenario using every section, conditions and optional key the loader knows.
const char* kEverySection = R"(format: 1
description: every section
robot: ../../robots/mecanum.yaml
plant: ../../plants/mecanum.yaml
map: ../../maps/open_floor.yaml
wiring:
  - {port: 0, wheel: front_left, polarity: normal}
emulator: {seed: 3, noise_scale: 1.5, firmware_link: can, speed_mode_at_boot: false}
link: inproc
max_duration: 5 s
sample_period: 10 ms
faults:
  - {kind: delay, direction: both, delay: 100 us, at_step: a, offset: 1 s, duration: 1 s}
mission:
  - drive_angle: {direction: 30 deg, distance: 5 cm, speed: 0.5, heading: 0 deg, name: a}
    timeout: 3 s
    expect:
      reason: distance_reached
      message: ""
      duration: {min: 0 s, max: 3 s}
      wheels: {front_left: forward}
      commands: {port0: positive}
  - turn_left: {angle: 10 deg, until: {all: [{after_angle: 5 deg}, {analog_above: {port: 0, counts: 10}}, {digital: {port: 1, level: true}}]}}
  - wait_until: {until: {then: [{analog_below: {port: 0, counts: 10}}, {after: 1 s}]}, name: w}
  - wait: {duration: 1 s}
  - set_speed_mode: {enabled: false}
expect:
  mission: succeeded
  final_pose: {x: 0 m, y: 0 m, heading: 0 rad, position_tolerance: 1 m, heading_tolerance: 1 rad}
  odometry_error: {position: 1 m, heading: 1 rad}
  duration: {min: 0 s, max: 10 s}
  link: {frames_sent: {min: 0, max: 10}}
  firmware_flags: {set: [speed_mode_active], clear: [invalid_command]}
  rejection: x
)";

TEST(ScenarioDocs, EveryAcceptedKeyIsDocumented) {
  const std::set<std::string> documented = documented_keys();
  ASSERT_GT(documented.size(), 50U) << "the Keys table of docs/scenario-file.md did not parse";
  std::set<std::string> accepted;
  const ScenarioFile every = test::parse(kEverySection);
  accepted.insert(every.accepted_keys.begin(), every.accepted_keys.end());
  for (const auto& entry : std::filesystem::recursive_directory_iterator(test::fixture_dir())) {
    if (entry.path().extension() != ".yaml") continue;
    const ScenarioFile file = load_scenario_file(entry.path().string(), "bundled");
    accepted.insert(file.accepted_keys.begin(), file.accepted_keys.end());
  }
  for (const std::string& key : accepted) {
    EXPECT_TRUE(documented.count(key) == 1) << "the loader accepts '" << key
                                            << "' but docs/scenario-file.md does not document it";
  }
}

TEST(ScenarioDocs, EveryDocumentedKeyIsOneTheLoaderKnows) {
  std::set<std::string> accepted;
  const ScenarioFile every = test::parse(kEverySection);
  accepted.insert(every.accepted_keys.begin(), every.accepted_keys.end());
  std::string text = kEverySection;
  for (const auto& [from, to] : {std::pair{"robots/mecanum", "robots/differential"},
                                 std::pair{"plants/mecanum", "plants/differential"},
                                 std::pair{"wheel: front_left", "wheel: left"},
                                 std::pair{"{front_left: forward}", "{left: forward}"}}) {
    text = test::replaced(text, from, to);
  }
  const ScenarioFile differential = test::parse(text);
  accepted.insert(differential.accepted_keys.begin(), differential.accepted_keys.end());
  for (const std::string& key : documented_keys()) {
    EXPECT_TRUE(accepted.count(key) == 1) << "docs/scenario-file.md documents '" << key
                                          << "' but the loader never reads it";
  }
}

}  // namespace
}  // namespace hil::bench::scenario
