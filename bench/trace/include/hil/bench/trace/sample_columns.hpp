#pragma once
// The fixed column set of samples.csv for a given trace header. This table is the single
// definition of the column names and their order: the CSV writer and loader, the recording
// comparison and the reports all go through it (docs/trace-format.md lists it for users).
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "hil/bench/trace/trace.hpp"

namespace hil::bench::trace {

enum class SampleField : std::uint8_t {
  kTime,
  kTruthX, kTruthY, kTruthHeading,
  kOdometryX, kOdometryY, kOdometryHeading,
  kPlanX, kPlanY, kPlanHeading,
  kSetpointVx, kSetpointVy, kSetpointWz,
  kWheelSpeed,     // per physical wheel
  kPortMode,       // per firmware port, text
  kPortTarget,
  kPortBemf,
  kPortPosition,
};

struct SampleColumn {
  std::string name;
  SampleField field = SampleField::kTime;
  std::size_t index = 0;  // wheel or port position in the header, for per-wheel/per-port fields
};

// t_s, truth_*, odom_*, plan_*, setpoint_*, wheel_<name>_speed_rad_s..., port<N>_* ...
[[nodiscard]] std::vector<SampleColumn> sample_columns(const TraceHeader& header);

// Wheel names become column names, so they must be lowercase identifiers.
[[nodiscard]] bool is_valid_wheel_name(std::string_view name);

// The column as a number: seconds for t_s, the firmware's mode number for port<N>_mode.
[[nodiscard]] double column_value(const SampleColumn& column, const Sample& sample);
[[nodiscard]] bool is_numeric_signal(const SampleColumn& column);

// The column's canonical text in samples.csv, and its inverse (false: the text does not parse).
[[nodiscard]] std::string column_text(const SampleColumn& column, const Sample& sample);
[[nodiscard]] bool parse_column_text(const SampleColumn& column, std::string_view text, Sample& sample);

}  // namespace hil::bench::trace
