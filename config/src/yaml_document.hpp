#pragma once
// Turning a file into its YAML tree, with the file's errors as FileErrors.
#include <yaml-cpp/yaml.h>

#include <string>
#include <string_view>

#include "hil/config/fields.hpp"

namespace hil::config::detail {

// The whole text as one YAML document; a syntax error is "source:line:column: YAML syntax error".
[[nodiscard]] YAML::Node parse_document(std::string_view text, const std::string& source);
// A document built in code as a YAML tree without marks; each scalar as its text.
[[nodiscard]] YAML::Node to_node(const Value& value);
// The bytes of a file; a directory or a file that cannot be opened is an error naming `noun`.
[[nodiscard]] std::string read_file(const std::string& path, std::string_view noun);
// Where a node stands (1-based), or {} when yaml-cpp has no mark for it.
[[nodiscard]] Position position_of(const YAML::Node& node);

}  // namespace hil::config::detail
