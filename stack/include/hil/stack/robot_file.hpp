#pragma once

// Loads a robot definition file (YAML, `format: 1`, reference in docs/robot-file.md) into a
// RobotConfig. Physical values carry their unit ("37.5 mm", docs/units.md); unknown keys, missing
// units and invalid values throw hil::config::FileError, the error of every file the project
// reads, whose message starts with file:line:column. This is load time: the only place in the
// stack where exceptions report user errors. Link hil::stack_config.

#include <string>
#include <string_view>
#include <vector>

#include "hil/config/file_error.hpp"
#include "hil/stack/robot_config.hpp"

namespace hil::stack {

struct RobotFile {
  RobotConfig config;
  // Every key path this load read or could have read, motor entries as motors.<wheel>.*; the
  // documentation test checks each one is documented.
  std::vector<std::string> accepted_keys;
};

inline constexpr int kRobotFileFormat = 1;

[[nodiscard]] RobotFile load_robot_file(const std::string& path);
// source_name is used in error locations in place of a path.
[[nodiscard]] RobotFile parse_robot_file(std::string_view yaml_text, const std::string& source_name);

}  // namespace hil::stack
