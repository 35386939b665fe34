#pragma once
// What a run observed, in the form the expectations are checked against: per mission step its
// window, how it ended and what the wheels and ports did; for the run the final pose, the
// odometry error, link counters and the firmware flags seen.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "hil/bench/scenario/scenario.hpp"
#include "hil/bench/trace/trace.hpp"

namespace hil::bench::scenario::detail {

// The name of the sequence that holds the mission's steps.
inline constexpr const char* kMissionStepName = "mission";

struct StepObservation {
  bool started = false;
  std::optional<stack::StepResult> result;  // nothing: never started or never ended
  std::uint64_t start_us = 0;               // since the mission started
  std::uint64_t end_us = 0;
  std::vector<double> wheel_rotation_rad;        // ground truth, per plant wheel
  double truth_path_m = 0.0;                     // ground-truth distance driven (NaN: no truth)
  std::array<double, kPorts> command_integral{};  // wire units x s, per port
};

struct RunObservation {
  bool connected = false;
  bool has_truth = true;  // false over a link the bench did not spawn: truth fields are NaN
  std::string connect_error;
  std::vector<StepObservation> steps;  // one per mission entry
  std::optional<stack::StepResult> mission;
  std::vector<stack::StepResult> all_results;  // every step that ended, children included
  std::uint64_t duration_us = 0;               // mission start to end (or to the time limit)
  bool timed_out = false;                      // the scenario's max_duration ended it
  // Ground truth relative to the start pose: x forward, y left, heading CCW.
  trace::PoseWorld final_relative;
  double max_odometry_position_error_m = 0.0;
  double max_odometry_heading_error_rad = 0.0;
  trace::LinkStatistics link;
  std::uint8_t firmware_flags_seen = 0;
};

// How the wheels turned (ground truth) and the ports were commanded over a step, by the rules
// the wheels and commands expectations judge them.
struct StepPatterns {
  std::vector<WheelDirection> wheels;  // per plant wheel
  std::vector<CommandSign> commands;   // per port
};
[[nodiscard]] StepPatterns step_patterns(const StepObservation& observed);

// Every failed expectation, in the order checked; per-step failures also go to step_failures
// (indexed like the mission).
[[nodiscard]] std::vector<std::string> check_expectations(
    const Scenario& scenario, const RunObservation& run,
    std::vector<std::vector<std::string>>& step_failures);

}  // namespace hil::bench::scenario::detail
