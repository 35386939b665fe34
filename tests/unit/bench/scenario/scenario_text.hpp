#pragma once
// Scenario texts for the tests: a valid mecanum scenario (right motors mirrored and declared
// inverted) to mutate, parsed as if it lived in
// fixtures/scenarios/wheel_order/ (so its relative paths resolve).
#include <string>

#include "hil/bench/scenario/scenario_file.hpp"

namespace hil::bench::scenario::test {

inline std::string fixture_dir() { return std::string(HIL_SOURCE_DIR) + "/fixtures/scenarios"; }

inline const char* kValidMecanum = R"(format: 1
description: a valid scenario the tests mutate
robot: ../../robots/mecanum_inverted_right.yaml
plant: ../../plants/mecanum.yaml
map: ../../maps/open_floor.yaml
wiring:
  - {port: 0, wheel: front_left}
  - {port: 1, wheel: front_right, polarity: reversed}
  - {port: 2, wheel: back_left}
  - {port: 3, wheel: back_right, polarity: reversed}
max_duration: 10 s
mission:
  - strafe_right: {distance: 20 cm, speed: 0.6}
    expect:
      reason: distance_reached
      wheels: {front_left: forward, front_right: backward, back_left: backward, back_right: forward}
      commands: {port0: positive, port1: positive, port2: negative, port3: negative}
)";

inline ScenarioFile parse(const std::string& text) {
  return parse_scenario_text(text, "test.yaml", fixture_dir() + "/wheel_order", "test");
}

// The message parse() throws, or "" when the text loads.
inline std::string load_error(const std::string& text) {
  try {
    (void)parse(text);
  } catch (const ScenarioFileError& e) {
    return e.what();
  }
  return "";
}

inline std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

inline std::string replaced_all(std::string text, const std::string& from, const std::string& to) {
  for (auto at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size())) {
    text.replace(at, from.size(), to);
  }
  return text;
}

}  // namespace hil::bench::scenario::test
