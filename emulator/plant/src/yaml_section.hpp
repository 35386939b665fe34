#pragma once
// Reading one YAML mapping of a plant or map file strictly: every key must be known, every
// value well-typed and in range, and every error names file:line and what to do. Keys carry
// their unit in the name (resistance_ohm, mass_kg), so a value without a unit cannot be written.
#include <cstdint>
#include <initializer_list>
#include <set>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace hil::emulator::plant {

class YamlSection {
 public:
  YamlSection(YAML::Node node, std::string file, std::string name);

  // Each read leaves `value` untouched (the default) when the key is absent.
  void read_positive(const char* key, double& value);
  void read_non_negative(const char* key, double& value);
  void read_fraction(const char* key, double& value);   // 0..1
  void read_number(const char* key, double& value);
  void read_angle_deg(const char* key, double& value_rad);
  void read_bool(const char* key, bool& value);
  void read_uint(const char* key, std::uint32_t& value, std::uint32_t min, std::uint32_t max);
  void read_point(const char* key, double& x_m, double& y_m);
  // One of the allowed words; returns its index in `words`, or -1 when the key is absent.
  int read_word(const char* key, std::initializer_list<const char*> words);
  std::string read_string(const char* key, bool required);

  bool has(const char* key) const;
  // Fails naming the first of `keys` that is absent.
  void require(std::initializer_list<const char*> keys) const;
  YamlSection child(const char* key);
  // The elements of a sequence, each a mapping.
  std::vector<YamlSection> list(const char* key);
  YAML::Node node(const char* key);

  // Rejects keys no read asked for, listing the accepted ones. Call after all reads.
  void finish() const;

  [[noreturn]] void fail(const YAML::Node& at, const std::string& what, const std::string& fix) const;
  std::string where(const YAML::Node& at) const;
  const std::string& file() const { return file_; }

 private:
  YAML::Node value_node(const char* key, double& out);
  std::string qualified(const char* key) const;

  YAML::Node node_;
  std::string file_;
  std::string name_;
  std::set<std::string> known_;
};

// Parses a whole file; a syntax error becomes a file:line message.
YAML::Node load_yaml_file(const std::string& path);

}  // namespace hil::emulator::plant
