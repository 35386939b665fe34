#include "hil/bench/trace/sample_columns.hpp"

#include <array>

#include "hil/bench/trace/number_text.hpp"

namespace hil::bench::trace {

namespace {

struct FixedColumn {
  const char* name;
  SampleField field;
};

constexpr std::array<FixedColumn, 13> kFixedColumns{{
    {"t_s", SampleField::kTime},
    {"truth_x_m", SampleField::kTruthX},
    {"truth_y_m", SampleField::kTruthY},
    {"truth_heading_rad", SampleField::kTruthHeading},
    {"odom_x_m", SampleField::kOdometryX},
    {"odom_y_m", SampleField::kOdometryY},
    {"odom_heading_rad", SampleField::kOdometryHeading},
    {"plan_x_m", SampleField::kPlanX},
    {"plan_y_m", SampleField::kPlanY},
    {"plan_heading_rad", SampleField::kPlanHeading},
    {"setpoint_vx_m_s", SampleField::kSetpointVx},
    {"setpoint_vy_m_s", SampleField::kSetpointVy},
    {"setpoint_wz_rad_s", SampleField::kSetpointWz},
}};

struct PortColumn {
  const char* suffix;
  SampleField field;
};

constexpr std::array<PortColumn, 4> kPortColumns{{
    {"_mode", SampleField::kPortMode},
    {"_target", SampleField::kPortTarget},
    {"_bemf_counts", SampleField::kPortBemf},
    {"_position_ticks", SampleField::kPortPosition},
}};

// The double a numeric column reads and writes; nullptr for t_s and the mode columns. Callers
// have checked the wheel/port index against the header (validate_trace) before.
template <typename SampleT>
auto numeric_slot(const SampleColumn& column, SampleT& sample) -> decltype(&sample.truth_world.x_m) {
  switch (column.field) {
    case SampleField::kTruthX: return &sample.truth_world.x_m;
    case SampleField::kTruthY: return &sample.truth_world.y_m;
    case SampleField::kTruthHeading: return &sample.truth_world.heading_rad;
    case SampleField::kOdometryX: return &sample.odometry_world.x_m;
    case SampleField::kOdometryY: return &sample.odometry_world.y_m;
    case SampleField::kOdometryHeading: return &sample.odometry_world.heading_rad;
    case SampleField::kPlanX: return &sample.plan_world.x_m;
    case SampleField::kPlanY: return &sample.plan_world.y_m;
    case SampleField::kPlanHeading: return &sample.plan_world.heading_rad;
    case SampleField::kSetpointVx: return &sample.setpoint_body.vx_m_s;
    case SampleField::kSetpointVy: return &sample.setpoint_body.vy_m_s;
    case SampleField::kSetpointWz: return &sample.setpoint_body.wz_rad_s;
    case SampleField::kWheelSpeed: return &sample.wheel_speed_rad_s.at(column.index);
    case SampleField::kPortTarget: return &sample.ports.at(column.index).target;
    case SampleField::kPortBemf: return &sample.ports.at(column.index).bemf_counts;
    case SampleField::kPortPosition: return &sample.ports.at(column.index).position_ticks;
    case SampleField::kTime:
    case SampleField::kPortMode: return nullptr;
  }
  return nullptr;
}

constexpr double kMicrosPerSecond = 1e6;

}  // namespace

bool is_valid_wheel_name(std::string_view name) {
  if (name.empty()) {
    return false;
  }
  for (const char c : name) {
    if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_')) {
      return false;
    }
  }
  return true;
}

std::vector<SampleColumn> sample_columns(const TraceHeader& header) {
  std::vector<SampleColumn> columns;
  columns.reserve(kFixedColumns.size() + header.wheel_names.size() +
                  kPortColumns.size() * header.ports.size());
  for (const FixedColumn& fixed : kFixedColumns) {
    columns.push_back({fixed.name, fixed.field, 0});
  }
  for (std::size_t wheel = 0; wheel < header.wheel_names.size(); ++wheel) {
    columns.push_back(
        {"wheel_" + header.wheel_names[wheel] + "_speed_rad_s", SampleField::kWheelSpeed, wheel});
  }
  for (std::size_t port = 0; port < header.ports.size(); ++port) {
    const std::string prefix = "port" + std::to_string(header.ports[port]);
    for (const PortColumn& port_column : kPortColumns) {
      columns.push_back({prefix + port_column.suffix, port_column.field, port});
    }
  }
  return columns;
}

bool is_numeric_signal(const SampleColumn& column) {
  return column.field != SampleField::kTime && column.field != SampleField::kPortMode;
}

double column_value(const SampleColumn& column, const Sample& sample) {
  if (column.field == SampleField::kTime) {
    return static_cast<double>(sample.time_us) / kMicrosPerSecond;
  }
  if (column.field == SampleField::kPortMode) {
    return static_cast<double>(sample.ports.at(column.index).mode);
  }
  const double* slot = numeric_slot(column, sample);
  return slot != nullptr ? *slot : 0.0;
}

std::string column_text(const SampleColumn& column, const Sample& sample) {
  if (column.field == SampleField::kTime) {
    return format_time_s(sample.time_us);
  }
  if (column.field == SampleField::kPortMode) {
    return to_string(sample.ports.at(column.index).mode);
  }
  const double* slot = numeric_slot(column, sample);
  return format_number(slot != nullptr ? *slot : 0.0);
}

bool parse_column_text(const SampleColumn& column, std::string_view text, Sample& sample) {
  if (column.field == SampleField::kTime) {
    const auto time_us = parse_time_s(text);
    sample.time_us = time_us.value_or(0);
    return time_us.has_value();
  }
  if (column.field == SampleField::kPortMode) {
    const auto mode = parse_port_mode(text);
    sample.ports.at(column.index).mode = mode.value_or(PortMode::kOff);
    return mode.has_value();
  }
  const auto value = parse_number(text);
  double* slot = numeric_slot(column, sample);
  if (slot == nullptr || !value) {
    return false;
  }
  *slot = *value;
  return true;
}

}  // namespace hil::bench::trace
