#pragma once
// Loads a scenario file (YAML, `format: 1`, reference in docs/scenario-file.md): the robot file,
// the plant file, an optional map and wiring override, emulator settings, the link, the fault
// timeline, the mission as DSL steps and the expectations. Paths are relative to the scenario
// file. Unknown keys, missing units and bad values throw ScenarioFileError, the files' one error
// hil::config::FileError, whose message starts with file:line:column and says what to do: this is
// load time, where configuration errors are exceptions.
#include <string>
#include <string_view>
#include <vector>

#include "hil/bench/scenario/scenario.hpp"
#include "hil/config/file_error.hpp"

namespace hil::bench::scenario {

using ScenarioFileError = config::FileError;

inline constexpr int kScenarioFileFormat = 1;

struct ScenarioFile {
  Scenario scenario;
  // Every key path this load read or could have read (list items written as `[]`, mission
  // steps as `mission[].<step>`); the documentation test checks each one is documented.
  std::vector<std::string> accepted_keys;
};

// `name` is what runs and reports call the scenario, e.g. wheel_order/mecanum_forward.
[[nodiscard]] ScenarioFile load_scenario_file(const std::string& path, const std::string& name);
// For tests and fuzzing: `source_name` stands in for the path in messages, relative paths
// resolve against `base_dir`.
[[nodiscard]] ScenarioFile parse_scenario_text(std::string_view yaml_text,
                                               const std::string& source_name,
                                               const std::string& base_dir,
                                               const std::string& name);

}  // namespace hil::bench::scenario
