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
  // A key and its value. Defined below, where Value is complete: a std::pair<std::string, Value>
  // named here would be instantiated while Value is not (clang refuses it; GCC lets it pass).
  struct Entry;
  using List = std::vector<Value>;
  using Map = std::vector<Entry>;  // in the order the code gave them
  std::variant<std::monostate, bool, std::int64_t, double, std::string, List, Map> data;
};

struct Value::Entry {
  Entry(std::string key_in, Value value_in) : key(std::move(key_in)), value(std::move(value_in)) {}
  std::string key;
  Value value;
};

}  // namespace hil::config
