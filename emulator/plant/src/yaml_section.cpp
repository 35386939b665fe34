#include "yaml_section.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <numbers>
#include <stdexcept>

namespace hil::emulator::plant {

std::string YamlSection::qualified(const char* key) const {
  return name_.empty() ? std::string(key) : name_ + "." + key;
}

YamlSection::YamlSection(YAML::Node node, std::string file, std::string name)
    // An absent section reads as empty, so every key keeps its default. (A missing key yields
    // an invalid node that cannot even be assigned to, hence the choice at construction.)
    : node_(node.IsDefined() ? node : YAML::Node()), file_(std::move(file)), name_(std::move(name)) {
  if (!node_.IsNull() && !node_.IsMap()) {
    fail(node_, (name_.empty() ? std::string("the file") : "'" + name_ + "'") + " must be a mapping of key: value lines",
         "write it as indented 'key: value' lines (see docs/plant-file.md)");
  }
}

std::string YamlSection::where(const YAML::Node& at) const {
  if (!at.IsDefined()) {
    return file_;
  }
  const YAML::Mark mark = at.Mark();
  if (mark.line < 0) {
    return file_;
  }
  return file_ + ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1);
}

void YamlSection::fail(const YAML::Node& at, const std::string& what, const std::string& fix) const {
  throw std::runtime_error(where(at) + ": " + what + ". " + fix);
}

bool YamlSection::has(const char* key) const {
  const YAML::Node& node = node_;
  return node.IsMap() && node[key].IsDefined();
}

void YamlSection::require(std::initializer_list<const char*> keys) const {
  for (const char* key : keys) {
    if (!has(key)) {
      fail(node_, (name_.empty() ? std::string("the file") : name_) + " lacks the required key '" + key + "'",
           "add it (see docs/plant-file.md)");
    }
  }
}

YAML::Node YamlSection::node(const char* key) {
  known_.insert(key);
  const YAML::Node& node = node_;
  if (!node.IsMap()) {
    return YAML::Node(YAML::NodeType::Undefined);
  }
  return node[key];
}

YAML::Node YamlSection::value_node(const char* key, double& out) {
  YAML::Node value = node(key);
  if (!value.IsDefined()) {
    return value;
  }
  if (!value.IsScalar()) {
    fail(value, qualified(key) + " must be a single number", "give a plain number; the unit is in the key name");
  }
  try {
    out = value.as<double>();
  } catch (const YAML::Exception&) {
    fail(value, qualified(key) + " must be a number, got '" + value.Scalar() + "'",
         "give a plain number without a unit suffix; the unit is in the key name");
  }
  return value;
}

void YamlSection::read_number(const char* key, double& value) { value_node(key, value); }

void YamlSection::read_positive(const char* key, double& value) {
  double read = value;
  const YAML::Node at = value_node(key, read);
  if (at.IsDefined() && !(read > 0.0)) {
    fail(at, qualified(key) + " must be greater than zero, got " + at.Scalar(), "give a positive value");
  }
  value = read;
}

void YamlSection::read_non_negative(const char* key, double& value) {
  double read = value;
  const YAML::Node at = value_node(key, read);
  if (at.IsDefined() && !(read >= 0.0)) {
    fail(at, qualified(key) + " must not be negative, got " + at.Scalar(), "give zero or a positive value");
  }
  value = read;
}

void YamlSection::read_fraction(const char* key, double& value) {
  double read = value;
  const YAML::Node at = value_node(key, read);
  if (at.IsDefined() && !(read >= 0.0 && read <= 1.0)) {
    fail(at, qualified(key) + " must be between 0 and 1, got " + at.Scalar(), "give a fraction in [0, 1]");
  }
  value = read;
}

void YamlSection::read_angle_deg(const char* key, double& value_rad) {
  double degrees = value_rad * 180.0 / std::numbers::pi;
  if (value_node(key, degrees).IsDefined()) {
    value_rad = degrees * std::numbers::pi / 180.0;
  }
}

void YamlSection::read_bool(const char* key, bool& value) {
  const YAML::Node at = node(key);
  if (!at.IsDefined()) {
    return;
  }
  try {
    value = at.as<bool>();
  } catch (const YAML::Exception&) {
    fail(at, qualified(key) + " must be true or false, got '" + (at.IsScalar() ? at.Scalar() : "?") + "'",
         "write true or false");
  }
}

void YamlSection::read_uint(const char* key, std::uint32_t& value, std::uint32_t min, std::uint32_t max) {
  const YAML::Node at = node(key);
  if (!at.IsDefined()) {
    return;
  }
  const std::string range = "[" + std::to_string(min) + ", " + std::to_string(max) + "]";
  try {
    const long long read = at.as<long long>();
    if (read < static_cast<long long>(min) || read > static_cast<long long>(max)) {
      fail(at, qualified(key) + " must be in " + range + ", got " + at.Scalar(), "give a whole number in range");
    }
    value = static_cast<std::uint32_t>(read);
  } catch (const YAML::Exception&) {
    fail(at, qualified(key) + " must be a whole number in " + range, "give a whole number");
  }
}

void YamlSection::read_point(const char* key, double& x_m, double& y_m) {
  const YAML::Node at = node(key);
  if (!at.IsDefined()) {
    return;
  }
  if (!at.IsSequence() || at.size() != 2) {
    fail(at, qualified(key) + " must be a pair [x, y]", "write it as [x, y] in metres");
  }
  try {
    x_m = at[0].as<double>();
    y_m = at[1].as<double>();
  } catch (const YAML::Exception&) {
    fail(at, qualified(key) + " must hold two numbers", "write it as [x, y] in metres");
  }
}

int YamlSection::read_word(const char* key, std::initializer_list<const char*> words) {
  const YAML::Node at = node(key);
  if (!at.IsDefined()) {
    return -1;
  }
  std::string accepted;
  int index = 0;
  for (const char* word : words) {
    if (at.IsScalar() && at.Scalar() == word) {
      return index;
    }
    accepted += (index == 0 ? "" : ", ") + std::string(word);
    ++index;
  }
  fail(at, qualified(key) + " has an unknown value '" + (at.IsScalar() ? at.Scalar() : "?") + "'",
       "use one of: " + accepted);
}

std::string YamlSection::read_string(const char* key, bool required) {
  const YAML::Node at = node(key);
  if (!at.IsDefined()) {
    if (required) {
      fail(node_, name_ + " lacks the required key '" + key + "'", "add it (see docs/plant-file.md)");
    }
    return {};
  }
  if (!at.IsScalar()) {
    fail(at, qualified(key) + " must be a single value", "write a plain string");
  }
  // Names and paths never hold control characters; a NUL would also cut every later message.
  const std::string& text = at.Scalar();
  if (std::any_of(text.begin(), text.end(),
                  [](char c) { return std::iscntrl(static_cast<unsigned char>(c)) != 0; })) {
    fail(at, qualified(key) + " contains a control character",
         "write it as plain printable text (check for a stray tab, NUL or carriage return)");
  }
  return text;
}

YamlSection YamlSection::child(const char* key) {
  return {node(key), file_, name_.empty() ? std::string(key) : qualified(key)};
}

std::vector<YamlSection> YamlSection::list(const char* key) {
  const YAML::Node at = node(key);
  std::vector<YamlSection> items;
  if (!at.IsDefined() || at.IsNull()) {
    return items;
  }
  if (!at.IsSequence()) {
    fail(at, qualified(key) + " must be a list", "write one '- key: value' entry per item");
  }
  const std::string prefix = name_.empty() ? std::string(key) : qualified(key);
  for (std::size_t index = 0; index < at.size(); ++index) {
    items.emplace_back(at[index], file_, prefix + "[" + std::to_string(index) + "]");
  }
  return items;
}

void YamlSection::finish() const {
  if (!node_.IsMap()) {
    return;
  }
  for (const auto& entry : node_) {
    const std::string key = entry.first.Scalar();
    if (known_.count(key) != 0) {
      continue;
    }
    std::string hint;
    std::string accepted;
    for (const std::string& candidate : known_) {
      accepted += (accepted.empty() ? "" : ", ") + candidate;
      if (hint.empty() && candidate.rfind(key + "_", 0) == 0) {
        hint = " (did you mean '" + candidate + "'? units are part of the key name)";
      }
    }
    fail(entry.first, "unknown key '" + key + "' in " + (name_.empty() ? "the top level" : name_) + hint,
         "accepted keys: " + accepted);
  }
}

YAML::Node load_yaml_file(const std::string& path) {
  // Checked first because yaml-cpp 0.7 leaks its read buffer when reading throws, as reading a
  // directory does; and "cannot open" would misname the problem.
  std::error_code ignored;  // a path that cannot be looked up is reported by the open below
  if (std::filesystem::is_directory(path, ignored)) {
    throw std::runtime_error(path + ": is a directory, not a YAML file. Name the file itself");
  }
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw std::runtime_error(path + ": cannot open the file. Check the path (relative paths are "
                             "resolved against the current directory or the referring file)");
  } catch (const YAML::ParserException& error) {
    throw std::runtime_error(path + ":" + std::to_string(error.mark.line + 1) + ":" +
                             std::to_string(error.mark.column + 1) + ": YAML syntax error: " + error.msg +
                             ". Fix the syntax at that line");
  }
}

}  // namespace hil::emulator::plant
