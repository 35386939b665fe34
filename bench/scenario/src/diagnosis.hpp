#pragma once
// Geometry findings: what the stack measured against what really happened, in words that name
// the robot-file key to fix. A wrong wheel_radius scales every distance the wheels report; a
// wrong wheelbase or track_width scales only the rotation the wheels report, which the IMU (the
// stack's authority on heading) contradicts, so a turn still ends at the right angle.
#include <optional>
#include <string>
#include <vector>

#include "hil/bench/scenario/scenario.hpp"
#include "observation.hpp"

namespace hil::bench::scenario::detail {

// A completed turn whose wheels (ground-truth rotations through the robot file's geometry)
// disagree with the IMU by more than kTurnAgreementTolerance: one sentence, or nothing. Checked
// on every turn step that ended angle_reached and turned at least kTurnCheckMinRad.
[[nodiscard]] std::optional<std::string> check_turn_geometry(const Scenario& scenario,
                                                             const StepObservation& observed);

// Why a run failed (`run_failures` not empty) although every step met its own expectations,
// when the mission's travel steps drove a distance other than their odometry says: odometry
// against the ground-truth path, summed over the travel steps, and the wheel radius that would
// explain it. Nothing without such evidence (no travel step, one that never ended, a failed
// step, no ground truth, or a ratio within kDistanceRatioTolerance).
[[nodiscard]] std::optional<std::string> diagnose_travel_distance(
    const Scenario& scenario, const RunObservation& run,
    const std::vector<std::vector<std::string>>& step_failures,
    const std::vector<std::string>& run_failures);

}  // namespace hil::bench::scenario::detail
