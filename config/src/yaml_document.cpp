#include "yaml_document.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

namespace hil::config::detail {

YAML::Node parse_document(std::string_view text, const std::string& source) {
  try {
    return YAML::Load(std::string(text));
  } catch (const YAML::Exception& error) {
    const std::string where = error.mark.is_null()
                                  ? source
                                  : source + ":" + std::to_string(error.mark.line + 1) + ":" +
                                        std::to_string(error.mark.column + 1);
    throw FileError(where + ": YAML syntax error: " + error.msg +
                    "; fix the indentation or quoting there");
  }
}

YAML::Node to_node(const Value& value) {
  struct Convert {
    YAML::Node operator()(std::monostate) const { return YAML::Node(YAML::NodeType::Null); }
    YAML::Node operator()(bool flag) const { return YAML::Node(flag); }
    YAML::Node operator()(std::int64_t number) const { return YAML::Node(number); }
    YAML::Node operator()(double number) const { return YAML::Node(number); }
    YAML::Node operator()(const std::string& text) const { return YAML::Node(text); }
    YAML::Node operator()(const Value::List& list) const {
      YAML::Node node(YAML::NodeType::Sequence);
      for (const Value& item : list) node.push_back(to_node(item));
      return node;
    }
    YAML::Node operator()(const Value::Map& map) const {
      YAML::Node node(YAML::NodeType::Map);
      for (const auto& [key, item] : map) node[key] = to_node(item);
      return node;
    }
  };
  return std::visit(Convert{}, value.data);
}

std::string read_file(const std::string& path, std::string_view noun) {
  std::error_code ignored;  // a path that cannot be looked up is reported by the open below
  if (std::filesystem::is_directory(path, ignored)) {
    throw FileError(path + ": is a directory, not a " + std::string(noun) + "; name the file itself");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw FileError(path + ": cannot open the " + std::string(noun) +
                    "; check the path (a relative path is resolved against the current directory "
                    "or the file that names it)");
  }
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

Position position_of(const YAML::Node& node) {
  if (!node.IsDefined()) return {};
  const YAML::Mark mark = node.Mark();
  if (mark.is_null() || mark.line < 0) return {};
  return {mark.line + 1, mark.column + 1};
}

}  // namespace hil::config::detail
