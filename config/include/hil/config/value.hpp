#pragma once
// A document built in code rather than read from a file (the Python package's dicts, lists and
// strings), for Fields::from_value: the same reader, rules and messages as a file, which start
// with the given source name and carry no line. Scalars are read as their text, so `"30 cm"`
// reads as a file's `30 cm` does.
#include <cstdint>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace hil::config {

struct Value {
  using List = std::vector<Value>;
  using Map = std::vector<std::pair<std::string, Value>>;  // in the order the code gave them
  std::variant<std::monostate, bool, std::int64_t, double, std::string, List, Map> data;
};

}  // namespace hil::config
