#pragma once
// Reads one YAML mapping of a scenario file. Every key is fetched by name with its unit and
// range; every key the loader asks for is recorded under its documented path (for the
// documentation test), and finish() turns a key nobody asked for into an error. Every error
// carries file:line:column and says what to write instead.
//
// The stack's robot-file reader is private to stack/ and throws the stack's error type, so the
// scenario loader has its own; see the report on moving one quantity parser to a shared place.
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <initializer_list>
#include <memory>
#include <optional>
#include <set>
#include <vector>
#include <string>

namespace hil::bench::scenario::detail {

enum class Unit : std::uint8_t {
  length,  // m, cm, mm -> m
  angle,   // deg, rad -> rad
  time,    // s, ms, us -> s
};

enum class Range : std::uint8_t { any, positive, non_negative, unit_interval };

// Where a node sits in its file, for messages: "file:line:column".
std::string location(const std::string& file, const YAML::Mark& mark);

class Fields {
 public:
  using KeySet = std::shared_ptr<std::set<std::string>>;

  // `node` must be a mapping (or null: no keys); `path` is its key path ("" for the root) and
  // `doc_path` the same path as the documentation writes it (list items as "[]").
  Fields(YAML::Node node, std::string file, KeySet accepted, std::string path = "",
         std::string doc_path = "");

  [[nodiscard]] bool has(const std::string& key) const;
  // The raw node at key (recorded as read); undefined when absent.
  [[nodiscard]] YAML::Node node(const std::string& key);
  // A nested mapping; absent reads as empty.
  [[nodiscard]] Fields child(const std::string& key);
  // The same, documented under `doc_path` (a full documented key) instead of its real path:
  // mission step options are documented once as `step.*`, conditions as `condition.*`, link
  // counters as `expect.link.<counter>`, wherever they appear.
  [[nodiscard]] Fields child_as(const std::string& key, const std::string& doc_path);
  // Items of a sequence at key (absent: none); each must be a mapping.
  [[nodiscard]] std::vector<Fields> items(const std::string& key);

  [[nodiscard]] double quantity(const std::string& key, Unit unit, Range range,
                                std::optional<double> fallback = std::nullopt);
  [[nodiscard]] double number(const std::string& key, Range range,
                              std::optional<double> fallback = std::nullopt);
  [[nodiscard]] std::int64_t integer(const std::string& key, std::int64_t min, std::int64_t max,
                                     std::optional<std::int64_t> fallback = std::nullopt);
  [[nodiscard]] bool boolean(const std::string& key, std::optional<bool> fallback = std::nullopt);
  [[nodiscard]] std::string text(const std::string& key,
                                 std::optional<std::string> fallback = std::nullopt);
  [[nodiscard]] std::string choice(const std::string& key,
                                   std::initializer_list<const char*> options,
                                   std::optional<std::string> fallback = std::nullopt);

  // Records `key` as documented without reading it (keys read through another node API).
  void accept(const std::string& key);
  // The same, documented as the full documented key `doc_key`.
  void accept_as(const std::string& key, const std::string& doc_key);
  // Records `key` as a documented key of this mapping that this entry may not use (parameters of
  // other fault kinds): the documentation test sees it, finish() still rejects it.
  void document(const std::string& key);
  // Throws for keys present in the file that nothing asked for.
  void finish() const;
  // Throws a ScenarioFileError at key's value (or at this mapping when key is absent).
  [[noreturn]] void fail(const std::string& key, const std::string& problem) const;
  [[noreturn]] void fail_here(const std::string& problem) const;
  [[noreturn]] void fail_at(const YAML::Mark& mark, const std::string& problem) const;
  // The text of a key of this mapping; a key that is itself a list or a mapping (YAML's `? `
  // form) is an error at that key.
  [[nodiscard]] std::string key_text(const YAML::Node& key) const;

  [[nodiscard]] const YAML::Node& yaml() const { return node_; }
  [[nodiscard]] const std::string& file() const { return file_; }
  [[nodiscard]] const KeySet& accepted() const { return accepted_; }
  [[nodiscard]] std::string full(const std::string& key) const;
  [[nodiscard]] int line() const { return node_.IsDefined() ? node_.Mark().line + 1 : 0; }

 private:
  [[nodiscard]] std::optional<std::string> scalar(const std::string& key, bool has_fallback);
  [[nodiscard]] std::string documented(const std::string& key) const;

  YAML::Node node_;
  std::string file_;
  KeySet accepted_;
  std::string path_;
  std::string doc_path_;
  std::set<std::string> used_;
};

// Parses "<number> <unit>" into SI (m, rad, s); problem text when it does not parse.
struct Quantity {
  std::optional<double> value;
  std::string problem;
};
[[nodiscard]] Quantity parse_quantity(const std::string& text, Unit unit);
[[nodiscard]] const char* accepted_units(Unit unit);

}  // namespace hil::bench::scenario::detail
