// The expectation sections: `expect` of the whole run and `expect` of each mission step, and
// `compare` (the run against a fixture recording).
#include <cmath>
#include <filesystem>
#include <optional>
#include <string>

#include "firmware_flags.hpp"
#include "hil/bench/trace/trace.hpp"
#include "parse.hpp"

namespace hil::bench::scenario::detail {
namespace {

// The file writes a reason as the stack names it, with '_' for ' ' (distance_reached).
std::string reason_key(stack::TerminationReason reason) {
  std::string key(stack::to_string(reason));
  for (char& c : key) c = c == ' ' ? '_' : c;
  return key;
}

stack::TerminationReason parse_reason(Fields& fields, const std::string& key) {
  const std::string text = fields.text(key);
  std::string listed;
  for (int i = 0; i <= static_cast<int>(stack::TerminationReason::cancelled); ++i) {
    const auto reason = static_cast<stack::TerminationReason>(i);
    if (text == reason_key(reason)) return reason;
    listed += (listed.empty() ? "" : ", ") + reason_key(reason);
  }
  fields.fail(key, "'" + text + "' is not a termination reason; use one of " + listed);
}

Bounds parse_time_bounds(Fields& fields) {
  Bounds bounds;
  if (fields.has("min")) bounds.min = fields.quantity("min", "s", Range::non_negative);
  if (fields.has("max")) bounds.max = fields.quantity("max", "s", Range::non_negative);
  fields.accept("min");
  fields.accept("max");
  if (bounds.min && bounds.max && *bounds.min > *bounds.max) {
    fields.fail("min", "is larger than max; swap them");
  }
  fields.finish();
  return bounds;
}

Bounds parse_count_bounds(Fields& fields) {
  Bounds bounds;
  constexpr std::int64_t kMax = 1'000'000'000'000;
  if (fields.has("min")) bounds.min = static_cast<double>(fields.integer("min", 0, kMax));
  if (fields.has("max")) bounds.max = static_cast<double>(fields.integer("max", 0, kMax));
  fields.accept("min");
  fields.accept("max");
  if (bounds.min && bounds.max && *bounds.min > *bounds.max) {
    fields.fail("min", "is larger than max; swap them");
  }
  fields.finish();
  return bounds;
}

std::vector<FirmwareFlag> parse_flag_list(Fields& fields, const std::string& key) {
  std::vector<FirmwareFlag> out;
  for (const config::ListText& item : fields.texts(key)) {
    const std::optional<FirmwareFlag> flag = firmware_flag(item.text);
    if (!flag) {
      fields.fail_at(item.at, fields.full(key) + ": '" + item.text +
                                  "' is not a firmware flag; use one of " + firmware_flag_names_text());
    }
    out.push_back(*flag);
  }
  return out;
}

PoseExpectation parse_pose(Fields& pose) {
  PoseExpectation out;
  out.x_m = pose.quantity("x", "m", Range::any);
  out.y_m = pose.quantity("y", "m", Range::any);
  out.heading_rad = pose.quantity("heading", "rad", Range::any);
  out.position_tolerance_m = pose.quantity("position_tolerance", "m", Range::positive);
  out.heading_tolerance_rad = pose.quantity("heading_tolerance", "rad", Range::positive);
  pose.finish();
  return out;
}

// The `compare.bands` keys, each tolerance in the unit of its trace column.
struct BandKey {
  const char* key;
  trace::SampleField field;
  std::string_view unit;
};
constexpr BandKey kBandKeys[] = {
    {"truth_x", trace::SampleField::kTruthX, "m"},
    {"truth_y", trace::SampleField::kTruthY, "m"},
    {"truth_heading", trace::SampleField::kTruthHeading, "rad"},
    {"wheel_speed", trace::SampleField::kWheelSpeed, "rad/s"},
    {"port_target", trace::SampleField::kPortTarget, "counts"},
    {"port_bemf", trace::SampleField::kPortBemf, "counts"},
};

// Every key is recorded even when `compare` is absent, so the documentation test sees them.
std::optional<RecordingComparison> parse_compare(Fields& root) {
  const bool present = root.has("compare");
  Fields compare = root.child("compare");
  RecordingComparison out;
  if (present) {
    out.recording = compare.text("recording");
    const std::filesystem::path folder = std::filesystem::path(compare.file()).parent_path();
    out.recording_path = (folder / out.recording).lexically_normal().string();
  } else {
    compare.accept("recording");
  }
  out.time_shift_us = static_cast<std::uint64_t>(
      std::llround(compare.quantity("time_shift", "s", Range::non_negative, 0.0) * 1e6));
  Fields bands = compare.child("bands");
  for (const BandKey& band : kBandKeys) {
    if (!bands.has(band.key)) {
      bands.accept(band.key);
      continue;
    }
    const double tolerance = bands.quantity(band.key, band.unit, Range::non_negative);
    out.bands.push_back({band.field, tolerance});
  }
  bands.finish();
  compare.finish();
  if (!present) return std::nullopt;
  if (out.bands.empty()) {
    compare.fail("bands", "give at least one band, e.g. bands: {truth_x: 1 mm, truth_y: 1 mm}");
  }
  return out;
}

}  // namespace

StepExpectation parse_step_expectation(Fields& expect, const Scenario& scenario) {
  StepExpectation out;
  if (expect.has("reason")) out.reason = parse_reason(expect, "reason");
  expect.accept("reason");

  const std::vector<std::string> names = wheel_names(scenario.plant.chassis.kind);
  out.wheels.resize(names.size());
  Fields wheels = expect.child("wheels");
  for (std::size_t i = 0; i < names.size(); ++i) {
    wheels.accept(names[i]);
    if (!wheels.has(names[i])) continue;
    const std::string direction = wheels.choice(names[i], {"forward", "backward", "still"});
    out.wheels[i] = direction == "forward"    ? WheelDirection::forward
                    : direction == "backward" ? WheelDirection::backward
                                              : WheelDirection::still;
  }
  wheels.finish();

  Fields commands = expect.child("commands");
  for (std::size_t port = 0; port < kPorts; ++port) {
    const std::string key = "port" + std::to_string(port);
    commands.accept(key);
    if (!commands.has(key)) continue;
    const std::string sign = commands.choice(key, {"positive", "negative", "zero"});
    out.command_signs[port] = sign == "positive"   ? CommandSign::positive
                              : sign == "negative" ? CommandSign::negative
                                                   : CommandSign::zero;
  }
  commands.finish();

  Fields duration = expect.child("duration");
  out.duration_s = parse_time_bounds(duration);
  if (expect.has("message")) out.message_contains = expect.text("message");
  expect.accept("message");
  return out;
}

Expectations parse_expectations(Fields& root) {
  Fields expect = root.child("expect");
  Expectations out;
  out.mission_succeeds =
      expect.choice("mission", {"succeeded", "failed"}, std::string("succeeded")) == "succeeded";
  if (expect.has("final_pose")) {
    Fields pose = expect.child("final_pose");
    out.final_pose = parse_pose(pose);
  } else {
    expect.accept("final_pose");
  }
  Fields odometry = expect.child("odometry_error");
  if (odometry.has("position")) {
    out.odometry_error.emplace().position_m =
        odometry.quantity("position", "m", Range::positive);
  }
  if (odometry.has("heading")) {
    if (!out.odometry_error) out.odometry_error.emplace();
    out.odometry_error->heading_rad = odometry.quantity("heading", "rad", Range::positive);
  }
  odometry.accept("position");
  odometry.accept("heading");
  odometry.finish();

  Fields duration = expect.child("duration");
  out.duration_s = parse_time_bounds(duration);

  Fields link = expect.child("link");
  for (const trace::LinkStatisticField& field : trace::link_statistic_fields()) {
    constexpr const char* kDocumented = "expect.link.<counter>";
    if (link.has(field.name)) {
      Fields bounds = link.child_as(field.name, kDocumented);
      out.link.push_back({field, parse_count_bounds(bounds)});
    } else {
      link.accept_as(field.name, kDocumented);
    }
  }
  link.finish();

  Fields flags = expect.child("firmware_flags");
  out.firmware_flags_set = parse_flag_list(flags, "set");
  out.firmware_flags_clear = parse_flag_list(flags, "clear");
  flags.finish();

  if (expect.has("rejection")) out.rejection_contains = expect.text("rejection");
  expect.accept("rejection");
  expect.finish();
  out.compare = parse_compare(root);
  return out;
}

}  // namespace hil::bench::scenario::detail
