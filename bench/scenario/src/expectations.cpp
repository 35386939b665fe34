// Checks a run against its scenario's expectations. Each failure is one sentence: what was
// expected, what happened, and where to look.
#include <cmath>
#include <sstream>

#include "diagnosis.hpp"
#include "firmware_flags.hpp"
#include "hil/bench/scenario/wheel_pattern.hpp"
#include "hil/stack/frames.hpp"
#include "observation.hpp"
#include "parse.hpp"

namespace hil::bench::scenario::detail {
namespace {

// A step that moved less than this at every wheel (0.2 rad, 7.5 mm of travel on a 37.5 mm
// wheel) did not move at all: below that a direction is noise.
constexpr double kWheelFloorRad = 0.2;
// Command integrals below this (wire units x s: 10 BEMF counts for 0.1 s) mean no command.
constexpr double kCommandFloor = 1.0;

std::string number(double value, int precision = 3) {
  std::ostringstream out;
  out.precision(precision);
  out << value;
  return out.str();
}

std::string reason_text(stack::TerminationReason reason) { return std::string(stack::to_string(reason)); }

std::string step_label(const MissionStep& step, std::size_t index) {
  return "step " + std::to_string(index + 1) + " (" + step.kind + ", line " +
         std::to_string(step.line) + ")";
}

std::optional<std::string> check_bounds(const Bounds& bounds, double value, const std::string& what,
                                        const std::string& unit) {
  if (bounds.min && value < *bounds.min) {
    return what + " was " + number(value) + " " + unit + ", below the minimum " +
           number(*bounds.min) + " " + unit;
  }
  if (bounds.max && value > *bounds.max) {
    return what + " was " + number(value) + " " + unit + ", above the maximum " +
           number(*bounds.max) + " " + unit;
  }
  return std::nullopt;
}

void check_step(const Scenario& scenario, std::size_t index, const StepObservation& observed,
                std::vector<std::string>& out) {
  const MissionStep& step = scenario.mission[index];
  const StepExpectation& expect = step.expect;
  const std::string label = step_label(step, index);
  const bool expects_something = expect.reason || expect.message_contains ||
                                 expect.duration_s.min || expect.duration_s.max;
  if (!observed.result) {
    bool patterns = false;
    for (const auto& w : expect.wheels) patterns = patterns || w.has_value();
    for (const auto& c : expect.command_signs) patterns = patterns || c.has_value();
    if (expects_something || patterns) {
      out.push_back(label + (observed.started ? " was still running when the run ended"
                                              : " never ran (the mission ended before it)"));
    }
    return;
  }
  const stack::StepResult& result = *observed.result;
  if (expect.reason && result.reason != *expect.reason) {
    out.push_back(label + " ended '" + reason_text(result.reason) + "', expected '" +
                  reason_text(*expect.reason) + "'" +
                  (result.message.empty() ? "" : ": " + result.message));
  }
  if (expect.message_contains && result.message.find(*expect.message_contains) == std::string::npos) {
    out.push_back(label + " message '" + result.message + "' does not contain '" +
                  *expect.message_contains + "'");
  }
  if (auto problem = check_bounds(expect.duration_s, result.duration_s, label + " duration", "s")) {
    out.push_back(*problem);
  }
  const std::vector<std::string> names = wheel_names(scenario.plant.chassis.kind);
  const auto [wheels, commands] = step_patterns(observed);
  const std::vector<std::string> wheel_problems = explain_wheels(expect.wheels, wheels, names);
  const std::vector<std::string> command_problems = explain_commands(expect.command_signs, commands);
  // A wheel turning against its own command names the reversed motor; the command pattern then
  // only shows the stack fighting it, so it gives way.
  const std::optional<std::string> reversed =
      wheel_problems.empty() && command_problems.empty()
          ? std::nullopt
          : explain_polarity(wheels, commands, scenario.robot.motors, names);
  if (reversed) out.push_back(label + ": " + *reversed);
  for (const std::string& problem : wheel_problems) out.push_back(label + ": " + problem);
  if (!reversed) {
    for (const std::string& problem : command_problems) out.push_back(label + ": " + problem);
  }
  // Geometry is judged only where the wheel pattern held: a swapped or reversed wheel explains more.
  if (out.empty()) {
    if (auto problem = check_turn_geometry(scenario, observed)) out.push_back(label + ": " + *problem);
  }
}

void check_final_pose(const PoseExpectation& expect, const trace::PoseWorld& pose,
                      std::vector<std::string>& out) {
  const double dx = pose.x_m - expect.x_m;
  const double dy = pose.y_m - expect.y_m;
  const double off_m = std::hypot(dx, dy);
  if (off_m > expect.position_tolerance_m) {
    out.push_back("final position (ground truth, relative to the start: x forward, y left) was (" +
                  number(pose.x_m * 100) + ", " + number(pose.y_m * 100) + ") cm, expected (" +
                  number(expect.x_m * 100) + ", " + number(expect.y_m * 100) + ") cm +- " +
                  number(expect.position_tolerance_m * 100) + " cm: " + number(off_m * 100) +
                  " cm off");
  }
  const double heading_error = stack::wrap_angle_rad(pose.heading_rad - expect.heading_rad);
  if (std::abs(heading_error) > expect.heading_tolerance_rad) {
    out.push_back("final heading (ground truth, CCW from the start) was " +
                  number(stack::rad_to_deg(pose.heading_rad)) + " deg, expected " +
                  number(stack::rad_to_deg(expect.heading_rad)) + " deg +- " +
                  number(stack::rad_to_deg(expect.heading_tolerance_rad)) + " deg");
  }
}

void check_run(const Scenario& scenario, const RunObservation& run, std::vector<std::string>& out) {
  const Expectations& expect = scenario.expect;
  const bool succeeded = run.mission && run.mission->ok();
  if (expect.mission_succeeds && *expect.mission_succeeds != succeeded) {
    if (run.timed_out) {
      out.push_back("the mission was still running after the scenario's max_duration of " +
                    number(scenario.max_duration_s) + " s; raise max_duration or shorten the mission");
    } else if (*expect.mission_succeeds) {
      out.push_back("the mission failed: " + (run.mission ? reason_text(run.mission->reason) + ": " +
                                                                run.mission->message
                                                          : std::string("it never ended")));
    } else {
      out.push_back("the mission succeeded, but the scenario expects it to fail");
    }
  }
  if (expect.final_pose) check_final_pose(*expect.final_pose, run.final_relative, out);
  if (expect.odometry_error) {
    const OdometryErrorBound& bound = *expect.odometry_error;
    if (bound.position_m && run.max_odometry_position_error_m > *bound.position_m) {
      out.push_back("odometry drifted " + number(run.max_odometry_position_error_m * 100) +
                    " cm from the ground truth, more than the bound of " +
                    number(*bound.position_m * 100) + " cm; suspect wheel_radius or ticks_to_rad");
    }
    if (bound.heading_rad && run.max_odometry_heading_error_rad > *bound.heading_rad) {
      out.push_back("odometry heading drifted " +
                    number(stack::rad_to_deg(run.max_odometry_heading_error_rad)) +
                    " deg from the ground truth, more than the bound of " +
                    number(stack::rad_to_deg(*bound.heading_rad)) +
                    " deg; suspect the IMU or the geometry");
    }
  }
  if (auto problem = check_bounds(expect.duration_s, static_cast<double>(run.duration_us) * 1e-6,
                                  "mission duration", "s")) {
    out.push_back(*problem);
  }
  for (const LinkStatisticBound& bound : expect.link) {
    if (auto problem = check_bounds(bound.bounds, static_cast<double>(run.link.*bound.counter.member),
                                    "link counter " + std::string(bound.counter.name), "")) {
      out.push_back(*problem);
    }
  }
  for (const FirmwareFlag& flag : expect.firmware_flags_set) {
    if ((run.firmware_flags_seen & flag.bit) == 0) {
      out.push_back("the firmware never reported the " + std::string(flag.name) + " flag");
    }
  }
  for (const FirmwareFlag& flag : expect.firmware_flags_clear) {
    if ((run.firmware_flags_seen & flag.bit) != 0) {
      out.push_back("the firmware reported the " + std::string(flag.name) +
                    " flag, expected it never to");
    }
  }
  if (expect.rejection_contains) {
    const stack::StepResult* rejected = nullptr;
    for (const stack::StepResult& result : run.all_results) {
      if (result.reason == stack::TerminationReason::rejected) rejected = &result;
    }
    if (rejected == nullptr) {
      out.push_back("no step was rejected, expected a rejection mentioning '" +
                    *expect.rejection_contains + "'");
    } else if (rejected->message.find(*expect.rejection_contains) == std::string::npos) {
      out.push_back("the rejection message '" + rejected->message + "' does not contain '" +
                    *expect.rejection_contains + "'");
    }
  }
}

}  // namespace

StepPatterns step_patterns(const StepObservation& observed) {
  return {classify_wheels(observed.wheel_rotation_rad, kWheelFloorRad),
          classify_commands(observed.command_integral, kCommandFloor)};
}

std::vector<std::string> check_expectations(const Scenario& scenario, const RunObservation& run,
                                            std::vector<std::vector<std::string>>& step_failures) {
  std::vector<std::string> out;
  if (!run.connected) {
    out.push_back("the bench could not connect to the firmware: " + run.connect_error);
    step_failures.assign(scenario.mission.size(), {});
    return out;
  }
  step_failures.assign(scenario.mission.size(), {});
  for (std::size_t i = 0; i < scenario.mission.size() && i < run.steps.size(); ++i) {
    check_step(scenario, i, run.steps[i], step_failures[i]);
    out.insert(out.end(), step_failures[i].begin(), step_failures[i].end());
  }
  check_run(scenario, run, out);
  if (auto finding = diagnose_travel_distance(scenario, run, step_failures, out)) {
    out.push_back(*finding);
  }
  return out;
}

}  // namespace hil::bench::scenario::detail
