#pragma once
// Runs of bundled scenarios and scenario files written into a test's directory, for the tests of
// fixture recordings, the `compare` key and replays. Every run is in process and lockstep, so a
// scenario and seed give the same trace each time.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>

#include "hil/bench/scenario/runner.hpp"
#include "hil/bench/scenario/scenario_file.hpp"
#include "hil/bench/trace/trace.hpp"

namespace hil::bench::test {

inline std::string source_path(const std::string& relative) {
  return std::string(HIL_SOURCE_DIR) + "/" + relative;
}

inline scenario::Scenario bundled_scenario(const std::string& name) {
  return scenario::load_scenario_file(source_path("fixtures/scenarios/" + name + ".yaml"), name)
      .scenario;
}

inline trace::Trace run_trace(const scenario::Scenario& scenario,
                              std::optional<std::uint64_t> seed = std::nullopt) {
  scenario::RunOptions options;
  options.seed = seed;
  scenario::RunResult result = scenario::run_scenario(scenario, options);
  EXPECT_TRUE(result.ok()) << (result.ok() ? "" : result.error().message);
  return result.ok() ? result.trace() : trace::Trace{};
}

// fixtures/plants/mecanum.yaml with 40 mm wheels instead of 37.5 mm (a refitted robot whose
// robot file was not updated), written as `file`.
inline std::filesystem::path write_larger_wheel_plant(const std::filesystem::path& file) {
  std::ifstream in(source_path("fixtures/plants/mecanum.yaml"));
  std::ostringstream text;
  text << in.rdbuf();
  std::string plant = text.str();
  const auto replace = [&](const std::string& from, const std::string& to) {
    const auto at = plant.find(from);
    EXPECT_NE(at, std::string::npos) << from << " is no longer in fixtures/plants/mecanum.yaml";
    if (at != std::string::npos) plant.replace(at, from.size(), to);
  };
  replace("wheel_radius: 0.0375 m", "wheel_radius: 0.040 m");
  replace("map: ../maps/", "map: " + source_path("fixtures/maps/"));
  std::ofstream(file) << plant;
  return file;
}

// The bundled mecanum drive-forward scenario with `extra` appended, written as `file`; `plant`
// replaces its plant file.
inline std::filesystem::path write_mecanum_forward(
    const std::filesystem::path& file, const std::string& extra,
    const std::string& plant = source_path("fixtures/plants/mecanum.yaml")) {
  std::ofstream out(file);
  out << "format: 1\n"
      << "robot: " << source_path("fixtures/robots/mecanum.yaml") << "\n"
      << "plant: " << plant << "\n"
      << "map: " << source_path("fixtures/maps/open_floor.yaml") << "\n"
      << "emulator: {seed: 1}\n"
      << "max_duration: 10 s\n"
      << "mission:\n"
      << "  - drive_forward: {distance: 30 cm, speed: 0.6}\n"
      << extra;
  return file;
}

}  // namespace hil::bench::test
