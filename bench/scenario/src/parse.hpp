#pragma once
// The parts of the scenario loader, one per section of the file (docs/scenario-file.md).
#include <vector>

#include "hil/bench/scenario/scenario.hpp"
#include "hil/config/fields.hpp"

namespace hil::bench::scenario::detail {

using config::Fields;
using config::Range;

// The physical wheel names of a plant, in its wheel order (left, right / front_left ...).
[[nodiscard]] std::vector<std::string> wheel_names(emulator::plant::DriveKind kind);

[[nodiscard]] std::vector<MissionStep> parse_mission(Fields& root, const Scenario& scenario);
[[nodiscard]] faults::FaultTimeline parse_faults(Fields& root);
[[nodiscard]] Expectations parse_expectations(Fields& root);
[[nodiscard]] StepExpectation parse_step_expectation(Fields& expect, const Scenario& scenario);
void parse_wiring(Fields& root, emulator::PlantConfig& plant);

}  // namespace hil::bench::scenario::detail
