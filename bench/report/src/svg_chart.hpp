#pragma once
// The two kinds of plot on a run's page, as inline SVG: values over time (wheel speeds, wire
// commands, readbacks) with shaded fault intervals and step boundaries, and the XY path with
// equal axis scaling so a straight line looks straight and a square looks square.
#include <string>
#include <vector>

namespace hil::bench::report {

struct ChartPoint {
  double x = 0.0;
  double y = 0.0;  // NaN breaks the line
};

struct ChartSeries {
  std::string label;
  std::string color;  // CSS colour
  std::string dash;   // SVG stroke-dasharray, empty for solid
  std::vector<ChartPoint> points;
};

struct ShadedInterval {
  double start = 0.0;
  double end = 0.0;
  std::string label;
};

struct VerticalMarker {
  double at = 0.0;
  std::string label;
};

struct TimeChart {
  std::string id;  // unique in the page
  std::string title;
  std::string y_label;  // with its unit, e.g. "wheel speed (rad/s)"
  double t_end_s = 0.0;
  std::vector<ChartSeries> series;
  std::vector<ShadedInterval> shaded;
  std::vector<VerticalMarker> markers;
};

struct PoseArrow {
  double x_m = 0.0;
  double y_m = 0.0;
  double heading_rad = 0.0;
  std::string color;
};

struct PathChart {
  std::string id;
  std::string title;
  std::vector<ChartSeries> series;  // points in metres, world frame
  std::vector<PoseArrow> arrows;
};

[[nodiscard]] std::string render_time_chart(const TimeChart& chart);
[[nodiscard]] std::string render_path_chart(const PathChart& chart);

}  // namespace hil::bench::report
