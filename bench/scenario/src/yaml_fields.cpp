#include "yaml_fields.hpp"

#include <charconv>
#include <cmath>
#include <span>
#include <vector>

#include "hil/bench/scenario/scenario_file.hpp"
#include "hil/stack/frames.hpp"

namespace hil::bench::scenario::detail {
namespace {

// The value at key, or a valid undefined node: yaml-cpp's own "zombie" for a missing key throws
// on most further calls.
YAML::Node lookup(const YAML::Node& map, const std::string& key) {
  if (!map.IsDefined() || !map.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
  const YAML::Node& constant = map;  // const access never inserts the key
  YAML::Node value = constant[key];
  return value.IsDefined() ? value : YAML::Node(YAML::NodeType::Undefined);
}

YAML::Mark mark_of(const YAML::Node& node) {
  return node.IsDefined() ? node.Mark() : YAML::Mark::null_mark();
}

struct UnitFactor {
  const char* symbol;
  double factor;
};

constexpr UnitFactor kLengthUnits[] = {{"m", 1.0}, {"cm", 0.01}, {"mm", 0.001}};
constexpr UnitFactor kAngleUnits[] = {{"deg", stack::deg_to_rad(1.0)}, {"rad", 1.0}};
constexpr UnitFactor kTimeUnits[] = {{"s", 1.0}, {"ms", 1.0e-3}, {"us", 1.0e-6}};

std::span<const UnitFactor> units_of(Unit unit) {
  switch (unit) {
    case Unit::length: return kLengthUnits;
    case Unit::angle: return kAngleUnits;
    case Unit::time: return kTimeUnits;
  }
  return {};
}

bool in_range(double value, Range range) {
  switch (range) {
    case Range::any: return true;
    case Range::positive: return value > 0.0;
    case Range::non_negative: return value >= 0.0;
    case Range::unit_interval: return value > 0.0 && value <= 1.0;
  }
  return false;
}

const char* range_text(Range range) {
  switch (range) {
    case Range::any: return "any value";
    case Range::positive: return "a value > 0";
    case Range::non_negative: return "a value >= 0";
    case Range::unit_interval: return "a value in (0, 1]";
  }
  return "";
}

std::optional<double> parse_number(std::string_view text) {
  double value = 0.0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ec != std::errc{} || ptr != end || !std::isfinite(value)) return std::nullopt;
  return value;
}

std::string trim(std::string_view text) {
  const auto first = text.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  const auto last = text.find_last_not_of(" \t");
  return std::string(text.substr(first, last - first + 1));
}

}  // namespace

std::string location(const std::string& file, const YAML::Mark& mark) {
  if (mark.is_null()) return file;
  return file + ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1);
}

const char* accepted_units(Unit unit) {
  switch (unit) {
    case Unit::length: return "m, cm, mm";
    case Unit::angle: return "deg, rad";
    case Unit::time: return "s, ms, us";
  }
  return "";
}

Quantity parse_quantity(const std::string& text, Unit unit) {
  const std::string trimmed = trim(text);
  const auto space = trimmed.find_last_of(" \t");
  const std::string example = std::string("e.g. \"1.5 ") + units_of(unit).front().symbol + "\"";
  if (space == std::string::npos) {
    const bool bare_number = parse_number(trimmed).has_value();
    return {std::nullopt, bare_number ? "'" + trimmed + "' has no unit; write the unit after the "
                                            "number (" + accepted_units(unit) + "), " + example
                                      : "'" + trimmed + "' is not '<number> <unit>'; " + example};
  }
  const std::optional<double> number = parse_number(trim(trimmed.substr(0, space)));
  const std::string symbol = trimmed.substr(space + 1);
  if (!number) {
    return {std::nullopt, "'" + trimmed + "' does not start with a number; " + example};
  }
  for (const UnitFactor& candidate : units_of(unit)) {
    if (symbol == candidate.symbol) return {*number * candidate.factor, {}};
  }
  return {std::nullopt, "unit '" + symbol + "' is not accepted here; use one of " +
                            accepted_units(unit) + ", " + example};
}

Fields::Fields(YAML::Node node, std::string file, KeySet accepted, std::string path,
               std::string doc_path)
    : node_(std::move(node)),
      file_(std::move(file)),
      accepted_(std::move(accepted)),
      path_(std::move(path)),
      doc_path_(std::move(doc_path)) {
  if (node_.IsDefined() && !node_.IsNull() && !node_.IsMap()) {
    throw ScenarioFileError(location(file_, node_.Mark()) + ": '" +
                            (path_.empty() ? std::string("the file") : path_) +
                            "' must be a mapping of keys (key: value); indent its keys under it");
  }
}

std::string Fields::full(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

std::string Fields::documented(const std::string& key) const {
  return doc_path_.empty() ? key : doc_path_ + "." + key;
}

void Fields::accept(const std::string& key) {
  used_.insert(key);
  accepted_->insert(documented(key));
}

void Fields::document(const std::string& key) { accepted_->insert(documented(key)); }

bool Fields::has(const std::string& key) const { return lookup(node_, key).IsDefined(); }

YAML::Node Fields::node(const std::string& key) {
  accept(key);
  return lookup(node_, key);
}

Fields Fields::child(const std::string& key) {
  return Fields(node(key), file_, accepted_, full(key), documented(key));
}

void Fields::accept_as(const std::string& key, const std::string& doc_key) {
  used_.insert(key);
  accepted_->insert(doc_key);
}

Fields Fields::child_as(const std::string& key, const std::string& doc_path) {
  accept_as(key, doc_path);
  return Fields(lookup(node_, key), file_, accepted_, full(key), doc_path);
}

std::vector<Fields> Fields::items(const std::string& key) {
  const YAML::Node list = node(key);
  std::vector<Fields> out;
  if (!list.IsDefined() || list.IsNull()) return out;
  if (!list.IsSequence()) fail(key, "must be a list; write each entry on its own '- ' line");
  for (std::size_t i = 0; i < list.size(); ++i) {
    if (!list[i].IsMap()) {
      throw ScenarioFileError(location(file_, list[i].Mark()) + ": " + full(key) + "[" +
                              std::to_string(i) + "] must be a mapping (key: value)");
    }
    out.emplace_back(list[i], file_, accepted_, full(key) + "[" + std::to_string(i) + "]",
                     documented(key) + "[]");
  }
  return out;
}

std::optional<std::string> Fields::scalar(const std::string& key, bool has_fallback) {
  const YAML::Node value = node(key);
  if (!value.IsDefined() || value.IsNull()) {
    if (has_fallback) return std::nullopt;
    fail_here("missing key '" + full(key) + "'; add it (see docs/scenario-file.md)");
  }
  if (!value.IsScalar()) fail(key, "must be a single value, not a list or mapping");
  return value.Scalar();
}

double Fields::quantity(const std::string& key, Unit unit, Range range,
                        std::optional<double> fallback) {
  const std::optional<std::string> text = scalar(key, fallback.has_value());
  if (!text) return *fallback;
  const Quantity parsed = parse_quantity(*text, unit);
  if (!parsed.value) fail(key, parsed.problem);
  if (!in_range(*parsed.value, range)) {
    fail(key, "'" + *text + "' is out of range; give " + range_text(range));
  }
  return *parsed.value;
}

double Fields::number(const std::string& key, Range range, std::optional<double> fallback) {
  const std::optional<std::string> text = scalar(key, fallback.has_value());
  if (!text) return *fallback;
  const std::optional<double> value = parse_number(trim(*text));
  if (!value) fail(key, "'" + *text + "' is not a plain number (no unit here)");
  if (!in_range(*value, range)) {
    fail(key, "'" + *text + "' is out of range; give " + range_text(range));
  }
  return *value;
}

std::int64_t Fields::integer(const std::string& key, std::int64_t min, std::int64_t max,
                             std::optional<std::int64_t> fallback) {
  const std::optional<std::string> text = scalar(key, fallback.has_value());
  if (!text) return *fallback;
  const std::string trimmed = trim(*text);
  std::int64_t value = 0;
  const char* end = trimmed.data() + trimmed.size();
  const auto [ptr, ec] = std::from_chars(trimmed.data(), end, value);
  if (ec != std::errc{} || ptr != end || value < min || value > max) {
    fail(key, "'" + *text + "' must be a whole number from " + std::to_string(min) + " to " +
                  std::to_string(max));
  }
  return value;
}

bool Fields::boolean(const std::string& key, std::optional<bool> fallback) {
  const std::optional<std::string> text = scalar(key, fallback.has_value());
  if (!text) return *fallback;
  if (*text == "true") return true;
  if (*text == "false") return false;
  fail(key, "'" + *text + "' must be true or false");
}

std::string Fields::text(const std::string& key, std::optional<std::string> fallback) {
  const std::optional<std::string> value = scalar(key, fallback.has_value());
  return value ? *value : *fallback;
}

std::string Fields::choice(const std::string& key, std::initializer_list<const char*> options,
                           std::optional<std::string> fallback) {
  const std::string value = text(key, std::move(fallback));
  std::string listed;
  for (const char* option : options) {
    if (value == option) return value;
    listed += (listed.empty() ? "" : ", ") + std::string(option);
  }
  fail(key, "'" + value + "' is not one of " + listed);
}

void Fields::finish() const {
  if (!node_.IsDefined() || !node_.IsMap()) return;
  for (const auto& entry : node_) {
    const std::string key = key_text(entry.first);
    if (used_.count(key) == 0) {
      throw ScenarioFileError(location(file_, entry.first.Mark()) + ": unknown key '" +
                              full(key) +
                              "'; check its spelling against docs/scenario-file.md or remove it");
    }
  }
}

void Fields::fail(const std::string& key, const std::string& problem) const {
  const YAML::Node value = lookup(node_, key);
  const YAML::Mark mark = value.IsDefined() ? value.Mark() : mark_of(node_);
  throw ScenarioFileError(location(file_, mark) + ": " + full(key) + ": " + problem);
}

void Fields::fail_at(const YAML::Mark& mark, const std::string& problem) const {
  throw ScenarioFileError(location(file_, mark) + ": " + problem);
}

std::string Fields::key_text(const YAML::Node& key) const {
  if (!key.IsScalar()) {
    fail_at(key.Mark(), "a key must be a plain name, not a list or a mapping");
  }
  return key.Scalar();
}

void Fields::fail_here(const std::string& problem) const {
  throw ScenarioFileError(location(file_, mark_of(node_)) + ": " + problem);
}

}  // namespace hil::bench::scenario::detail
