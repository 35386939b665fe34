// The mission section: each list entry is one DSL step (drive_forward, turn_left, ...) with its
// options, plus optional `timeout` and `expect` keys. The stack's DSL builds and checks the
// steps; its std::invalid_argument becomes a file:line error here.
#include <stdexcept>

#include "hil/bench/scenario/scenario_file.hpp"
#include "hil/stack/dsl.hpp"
#include "parse.hpp"

namespace hil::bench::scenario::detail {
namespace {

namespace dsl = stack::dsl;

constexpr const char* kConditionKinds[] = {"after",   "after_distance", "after_angle",
                                           "digital", "analog_above",   "analog_below",
                                           "any",     "all",            "then"};

constexpr const char* kStepKinds[] = {"drive_forward", "drive_backward", "strafe_left",
                                      "strafe_right",  "drive_angle",    "turn_left",
                                      "turn_right",    "wait",           "wait_until",
                                      "set_speed_mode"};

// The one key of `fields` that is in `kinds`; every kind is recorded as documented.
template <std::size_t N>
std::string single_kind(Fields& fields, const char* const (&kinds)[N], const char* what) {
  std::string found;
  for (const char* kind : kinds) {
    if (!fields.has(kind)) continue;
    if (!found.empty()) {
      fields.fail(kind, std::string("one ") + what + " per entry, but this one also has '" +
                            found + "'; split them into separate entries");
    }
    found = kind;
  }
  for (const char* kind : kinds) fields.accept(kind);
  if (found.empty()) {
    std::string listed;
    for (const char* kind : kinds) listed += (listed.empty() ? "" : ", ") + std::string(kind);
    for (const std::string& key : fields.keys()) {
      if (key == "expect" || key == "timeout") continue;
      const std::optional<std::string> old = fields.old_form_problem(key);
      fields.fail_at_key(key, old ? *old : "'" + key + "' is not a " + what + "; write one of " + listed);
    }
    fields.fail_here(std::string("no ") + what + " here; write one of " + listed);
  }
  return found;
}

stack::Condition parse_condition(Fields& fields);

std::vector<stack::Condition> parse_condition_list(Fields& fields, const std::string& kind) {
  std::vector<Fields> items = fields.items_as(kind, "condition");
  if (items.empty()) {
    fields.fail(kind, "must be a list of conditions, e.g. [{after: 2 s}, {after_distance: 20 cm}]");
  }
  std::vector<stack::Condition> out;
  for (Fields& item : items) out.push_back(parse_condition(item));
  return out;
}

stack::Condition parse_condition(Fields& fields) {
  const std::string kind = single_kind(fields, kConditionKinds, "condition");
  std::optional<stack::Condition> condition;
  if (kind == "after") {
    condition = dsl::after_seconds(fields.quantity(kind, "s", Range::positive));
  } else if (kind == "after_distance") {
    condition = dsl::after_cm(fields.quantity(kind, "cm", Range::positive));
  } else if (kind == "after_angle") {
    condition = dsl::after_degrees(fields.quantity(kind, "deg", Range::positive));
  } else if (kind == "digital") {
    Fields input = fields.child(kind);
    const auto port = static_cast<std::uint8_t>(input.integer("port", 0, 15));
    condition = dsl::digital_is(port, input.boolean("level"));
    input.finish();
  } else if (kind == "analog_above" || kind == "analog_below") {
    Fields input = fields.child(kind);
    const auto port = static_cast<std::uint8_t>(input.integer("port", 0, 15));
    const auto counts = static_cast<std::int32_t>(input.integer("counts", 0, 4095));
    condition = kind == "analog_above" ? dsl::analog_above(port, counts)
                                       : dsl::analog_below(port, counts);
    input.finish();
  } else {
    std::vector<stack::Condition> children = parse_condition_list(fields, kind);
    if (kind == "any") {
      condition = dsl::any(std::move(children));
    } else if (kind == "all") {
      condition = dsl::all(std::move(children));
    } else {
      if (children.size() != 2) {
        fields.fail(kind, "needs exactly two conditions: [first, then second]");
      }
      condition = dsl::then(std::move(children[0]), std::move(children[1]));
    }
  }
  fields.finish();
  return std::move(*condition);
}

std::optional<stack::Condition> optional_until(Fields& options) {
  if (!options.has("until")) {
    options.accept("until");
    return std::nullopt;
  }
  options.accept("until");
  Fields until = options.child_as("until", "condition");
  return parse_condition(until);
}

stack::Step build_drive(const std::string& kind, Fields& options) {
  dsl::DriveOptions drive;
  // The DSL counts in cm and degrees; reading in those units keeps every value as written.
  if (options.has("distance")) drive.cm = options.quantity("distance", "cm", Range::positive);
  options.accept("distance");
  drive.speed = options.number("speed", Range::unit_interval, 1.0);
  drive.until = optional_until(options);
  if (options.has("heading")) drive.heading_deg = options.quantity("heading", "deg", Range::any);
  options.accept("heading");
  drive.name = options.text("name", std::string());
  if (kind == "drive_angle") {
    const double direction_deg = options.quantity("direction", "deg", Range::any);
    return dsl::drive_angle(direction_deg, std::move(drive));
  }
  options.accept("direction");
  if (kind == "drive_forward") return dsl::drive_forward(std::move(drive));
  if (kind == "drive_backward") return dsl::drive_backward(std::move(drive));
  if (kind == "strafe_left") return dsl::strafe_left(std::move(drive));
  return dsl::strafe_right(std::move(drive));
}

stack::Step build_turn(const std::string& kind, Fields& options) {
  dsl::TurnOptions turn;
  if (options.has("angle")) turn.degrees = options.quantity("angle", "deg", Range::positive);
  options.accept("angle");
  turn.speed = options.number("speed", Range::unit_interval, 1.0);
  turn.until = optional_until(options);
  turn.name = options.text("name", std::string());
  return kind == "turn_left" ? dsl::turn_left(std::move(turn)) : dsl::turn_right(std::move(turn));
}

stack::Step build_step(const std::string& kind, Fields& options) {
  if (kind == "turn_left" || kind == "turn_right") return build_turn(kind, options);
  if (kind == "wait") return dsl::wait_seconds(options.quantity("duration", "s", Range::positive));
  if (kind == "wait_until") {
    options.accept("until");
    Fields until = options.child_as("until", "condition");
    stack::Condition condition = parse_condition(until);
    return dsl::wait_until(std::move(condition), options.text("name", std::string()));
  }
  if (kind == "set_speed_mode") return dsl::set_speed_mode(options.boolean("enabled"));
  return build_drive(kind, options);
}

MissionStep parse_entry(Fields& entry, const Scenario& scenario) {
  const std::string kind = single_kind(entry, kStepKinds, "mission step");
  Fields options = entry.child_as(kind, "step");
  MissionStep out{[&] {
                    try {
                      return build_step(kind, options);
                    } catch (const std::invalid_argument& e) {
                      options.finish();  // a misspelt or old-form option explains a missing goal
                      entry.fail(kind, std::string(e.what()) +
                                           "; fix the step's options (docs/scenario-file.md)");
                    }
                  }(),
                  kind, {}, entry.position().line};
  options.finish();
  if (entry.has("timeout")) {
    out.step = stack::dsl::timeout(std::move(out.step),
                                   entry.quantity("timeout", "s", Range::positive));
  }
  entry.accept("timeout");
  Fields expect = entry.child("expect");
  out.expect = parse_step_expectation(expect, scenario);
  expect.finish();
  entry.finish();
  return out;
}

}  // namespace

std::vector<MissionStep> parse_mission(Fields& root, const Scenario& scenario) {
  std::vector<Fields> entries = root.items("mission");
  if (entries.empty()) {
    root.fail("mission", "the mission needs at least one step, e.g. '- drive_forward: {distance: 30 cm}'");
  }
  std::vector<MissionStep> mission;
  for (Fields& entry : entries) mission.push_back(parse_entry(entry, scenario));
  return mission;
}

}  // namespace hil::bench::scenario::detail
