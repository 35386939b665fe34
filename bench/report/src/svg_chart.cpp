#include "svg_chart.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <utility>

#include "hil/bench/trace/number_text.hpp"
#include "markup.hpp"

namespace hil::bench::report {

namespace {

// Page geometry in CSS pixels; the page's stylesheet sets fonts and colours of the classes used.
constexpr double kWidth = 900.0;
constexpr double kLeft = 76.0;
constexpr double kRight = 200.0;  // room for the legend
constexpr double kTop = 34.0;
constexpr double kBottom = 50.0;
constexpr double kTimeHeight = 270.0;
constexpr double kPathHeight = 560.0;
constexpr int kTimeTicksX = 10;
constexpr int kTicksY = 6;
constexpr int kPathTicks = 8;
// More points than pixels only make the file bigger: beyond this, keep each bucket's min and max.
constexpr std::size_t kMaxBuckets = 700;
constexpr std::size_t kMaxPathPoints = 4000;
constexpr double kPadFraction = 0.06;
constexpr double kMinPathSpanM = 0.2;  // a robot standing still still gets a readable 20 cm view
constexpr double kArrowLengthPx = 16.0;
constexpr double kArrowHalfWidthPx = 6.0;
constexpr double kLegendRowPx = 18.0;
constexpr double kLegendSamplePx = 24.0;
constexpr double kMinLabelledBandPx = 48.0;

std::string px(double value) { return trace::format_fixed(value, 1); }

struct Frame {
  double left = 0.0;
  double top = 0.0;
  double width = 0.0;
  double height = 0.0;
  [[nodiscard]] double right() const { return left + width; }
  [[nodiscard]] double bottom() const { return top + height; }
};

struct Axis {
  double low = 0.0;
  double high = 1.0;
  double pixel_low = 0.0;  // where `low` lands
  double pixel_high = 1.0;
  [[nodiscard]] double operator()(double value) const {
    return pixel_low + (value - low) * (pixel_high - pixel_low) / (high - low);
  }
};

// Round tick values (1, 2 or 5 times a power of ten), with enough decimals to tell them apart.
struct Ticks {
  std::vector<double> values;
  int decimals = 0;
};

// The round step that splits `span` into about `target` intervals.
double nice_step(double span, int target) {
  const double raw = span / std::max(target, 1);
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  const double residual = raw / magnitude;
  const double factor = residual <= 1.0 ? 1.0 : residual <= 2.0 ? 2.0 : residual <= 5.0 ? 5.0 : 10.0;
  return factor * magnitude;
}

Ticks ticks_with_step(double low, double high, double step) {
  Ticks ticks;
  ticks.decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
  constexpr double kEpsilon = 1e-9;  // tick positions computed as k * step may miss by rounding
  const auto first = static_cast<long long>(std::ceil(low / step - kEpsilon));
  const auto last = static_cast<long long>(std::floor(high / step + kEpsilon));
  for (long long k = first; k <= last; ++k) {
    const double value = static_cast<double>(k) * step;
    ticks.values.push_back(value == 0.0 ? 0.0 : value);  // no "-0" label
  }
  return ticks;
}

// [low, high] widened to whole steps, with its ticks.
std::pair<std::pair<double, double>, Ticks> nice_domain(double low, double high, int target) {
  if (!(high > low)) {
    const double half = std::max(std::abs(low) * 0.5, 1.0);
    low -= half;
    high += half;
  }
  const double step = nice_step(high - low, target);
  const double domain_low = std::floor(low / step) * step;
  const double domain_high = std::ceil(high / step) * step;
  return {{domain_low, domain_high}, ticks_with_step(domain_low, domain_high, step)};
}

std::vector<ChartPoint> decimate_by_bucket(const std::vector<ChartPoint>& points, double x_low,
                                           double x_high) {
  if (points.size() <= 2 * kMaxBuckets || !(x_high > x_low)) {
    return points;
  }
  std::vector<ChartPoint> kept;
  kept.reserve(2 * kMaxBuckets + 2);
  const double bucket_width = (x_high - x_low) / static_cast<double>(kMaxBuckets);
  std::size_t i = 0;
  while (i < points.size()) {
    const double bucket_end = x_low + (std::floor((points[i].x - x_low) / bucket_width) + 1.0) *
                                          bucket_width;
    ChartPoint low = points[i];
    ChartPoint high = points[i];
    bool gap = false;
    for (; i < points.size() && points[i].x < bucket_end; ++i) {
      gap = gap || std::isnan(points[i].y);
      low = points[i].y < low.y || std::isnan(low.y) ? points[i] : low;
      high = points[i].y > high.y || std::isnan(high.y) ? points[i] : high;
    }
    if (gap) {
      kept.push_back({low.x, std::numeric_limits<double>::quiet_NaN()});
    }
    kept.push_back(low.x <= high.x ? low : high);
    kept.push_back(low.x <= high.x ? high : low);
  }
  return kept;
}

std::vector<ChartPoint> decimate_by_stride(const std::vector<ChartPoint>& points) {
  if (points.size() <= kMaxPathPoints) {
    return points;
  }
  const std::size_t stride = (points.size() + kMaxPathPoints - 1) / kMaxPathPoints;
  std::vector<ChartPoint> kept;
  for (std::size_t i = 0; i < points.size(); i += stride) {
    kept.push_back(points[i]);
  }
  kept.push_back(points.back());
  return kept;
}

std::string path_data(const std::vector<ChartPoint>& points, const Axis& x, const Axis& y) {
  std::string d;
  bool pen_down = false;
  for (const ChartPoint& point : points) {
    if (!std::isfinite(point.x) || !std::isfinite(point.y)) {
      pen_down = false;
      continue;
    }
    d += (pen_down ? "L" : "M") + px(x(point.x)) + " " + px(y(point.y));
    pen_down = true;
  }
  return d;
}

std::string series_path(const ChartSeries& series, const std::vector<ChartPoint>& points,
                        const Axis& x, const Axis& y, const std::string& id) {
  std::string svg = "<path id=\"" + escape_attribute(id) + "\" class=\"series\" fill=\"none\" stroke=\"" +
                    escape_attribute(series.color) + "\"";
  if (!series.dash.empty()) {
    svg += " stroke-dasharray=\"" + escape_attribute(series.dash) + "\"";
  }
  return svg + " d=\"" + path_data(points, x, y) + "\"><title>" + escape_text(series.label) +
         "</title></path>\n";
}

std::string open_svg(const std::string& id, const std::string& title, double height) {
  return "<svg id=\"" + escape_attribute(id) + "\" class=\"chart\" xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 " +
         px(kWidth) + " " + px(height) + "\" width=\"" + px(kWidth) + "\" height=\"" + px(height) +
         "\" role=\"img\" aria-label=\"" + escape_attribute(title) + "\">\n<text class=\"title\" x=\"" +
         px(kLeft) + "\" y=\"20\">" + escape_text(title) + "</text>\n";
}

std::string clip_path(const std::string& id, const Frame& frame) {
  return "<clipPath id=\"" + escape_attribute(id) + "\"><rect x=\"" + px(frame.left) + "\" y=\"" +
         px(frame.top) + "\" width=\"" + px(frame.width) + "\" height=\"" + px(frame.height) +
         "\"/></clipPath>\n";
}

std::string x_grid(const Ticks& ticks, const Axis& x, const Frame& frame, const std::string& label) {
  std::string svg;
  for (const double value : ticks.values) {
    const std::string at = px(x(value));
    svg += "<line class=\"grid\" x1=\"" + at + "\" y1=\"" + px(frame.top) + "\" x2=\"" + at +
           "\" y2=\"" + px(frame.bottom()) + "\"/><text class=\"tick\" text-anchor=\"middle\" x=\"" +
           at + "\" y=\"" + px(frame.bottom() + 16.0) + "\">" +
           trace::format_fixed(value, ticks.decimals) + "</text>\n";
  }
  return svg + "<text class=\"axis-label\" text-anchor=\"middle\" x=\"" +
         px(frame.left + frame.width / 2.0) + "\" y=\"" + px(frame.bottom() + 38.0) + "\">" +
         escape_text(label) + "</text>\n";
}

std::string y_grid(const Ticks& ticks, const Axis& y, const Frame& frame, const std::string& label) {
  std::string svg;
  for (const double value : ticks.values) {
    const std::string at = px(y(value));
    svg += "<line class=\"" + std::string(value == 0.0 ? "grid zero" : "grid") + "\" x1=\"" +
           px(frame.left) + "\" y1=\"" + at + "\" x2=\"" + px(frame.right()) + "\" y2=\"" + at +
           "\"/><text class=\"tick\" text-anchor=\"end\" x=\"" + px(frame.left - 6.0) + "\" y=\"" +
           px(y(value) + 4.0) + "\">" + trace::format_fixed(value, ticks.decimals) + "</text>\n";
  }
  const std::string x_at = px(frame.left - 58.0);
  const std::string y_at = px(frame.top + frame.height / 2.0);
  return svg + "<text class=\"axis-label\" text-anchor=\"middle\" transform=\"rotate(-90 " + x_at +
         " " + y_at + ")\" x=\"" + x_at + "\" y=\"" + y_at + "\">" + escape_text(label) + "</text>\n";
}

std::string frame_border(const Frame& frame) {
  return "<rect class=\"frame\" fill=\"none\" x=\"" + px(frame.left) + "\" y=\"" + px(frame.top) +
         "\" width=\"" + px(frame.width) + "\" height=\"" + px(frame.height) + "\"/>\n";
}

struct LegendEntry {
  std::string label;
  std::string color;
  std::string dash;
  bool swatch = false;  // a filled box (fault shading) instead of a line sample
};

std::string legend(const std::vector<LegendEntry>& entries, const Frame& frame) {
  std::string svg = "<g class=\"legend\">\n";
  const double x = frame.right() + 16.0;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const LegendEntry& entry = entries[i];
    const double y = frame.top + 10.0 + static_cast<double>(i) * kLegendRowPx;
    if (entry.swatch) {
      svg += "<rect class=\"fault\" x=\"" + px(x) + "\" y=\"" + px(y - 6.0) + "\" width=\"" +
             px(kLegendSamplePx) + "\" height=\"12\"/>";
    } else {
      svg += "<line class=\"series\" stroke=\"" + escape_attribute(entry.color) + "\"" +
             (entry.dash.empty() ? "" : " stroke-dasharray=\"" + escape_attribute(entry.dash) + "\"") +
             " x1=\"" + px(x) + "\" y1=\"" + px(y) + "\" x2=\"" + px(x + kLegendSamplePx) +
             "\" y2=\"" + px(y) + "\"/>";
    }
    svg += "<text class=\"legend-label\" x=\"" + px(x + kLegendSamplePx + 6.0) + "\" y=\"" +
           px(y + 4.0) + "\">" + escape_text(entry.label) + "</text>\n";
  }
  return svg + "</g>\n";
}

std::vector<LegendEntry> series_legend(const std::vector<ChartSeries>& series) {
  std::vector<LegendEntry> entries;
  for (const ChartSeries& one : series) {
    entries.push_back({one.label, one.color, one.dash, false});
  }
  return entries;
}

std::pair<double, double> value_range(const std::vector<ChartSeries>& series, bool of_x) {
  double low = std::numeric_limits<double>::infinity();
  double high = -std::numeric_limits<double>::infinity();
  for (const ChartSeries& one : series) {
    for (const ChartPoint& point : one.points) {
      const double value = of_x ? point.x : point.y;
      if (std::isfinite(value)) {
        low = std::min(low, value);
        high = std::max(high, value);
      }
    }
  }
  return {low, high};
}

std::string shaded_intervals(const TimeChart& chart, const Axis& x, const Frame& frame) {
  std::string svg;
  for (const ShadedInterval& interval : chart.shaded) {
    const double left = std::clamp(x(interval.start), frame.left, frame.right());
    const double right = std::clamp(x(interval.end), frame.left, frame.right());
    const double width = std::max(right - left, 2.0);  // an instant fault stays visible
    svg += "<rect class=\"fault\" x=\"" + px(left) + "\" y=\"" + px(frame.top) + "\" width=\"" +
           px(width) + "\" height=\"" + px(frame.height) + "\"><title>" +
           escape_text(interval.label) + "</title></rect>\n";
    if (width >= kMinLabelledBandPx) {
      svg += "<text class=\"fault-label\" x=\"" + px(left + 4.0) + "\" y=\"" +
             px(frame.bottom() - 6.0) + "\">" + escape_text(interval.label) + "</text>\n";
    }
  }
  return svg;
}

std::string vertical_markers(const TimeChart& chart, const Axis& x, const Frame& frame) {
  std::string svg;
  for (const VerticalMarker& marker : chart.markers) {
    const std::string at = px(x(marker.at));
    svg += "<line class=\"step-boundary\" x1=\"" + at + "\" y1=\"" + px(frame.top) + "\" x2=\"" +
           at + "\" y2=\"" + px(frame.bottom()) + "\"/><text class=\"step-label\" x=\"" +
           px(x(marker.at) + 3.0) + "\" y=\"" + px(frame.top + 12.0) + "\">" +
           escape_text(marker.label) + "</text>\n";
  }
  return svg;
}

std::string arrow(const PoseArrow& pose, const Axis& x, const Axis& y) {
  // Screen y grows downwards, so the heading's y component flips.
  const double ux = std::cos(pose.heading_rad);
  const double uy = -std::sin(pose.heading_rad);
  const double cx = x(pose.x_m);
  const double cy = y(pose.y_m);
  const auto corner = [&](double along, double across) {
    return px(cx + along * ux - across * uy) + "," + px(cy + along * uy + across * ux);
  };
  return "<polygon class=\"pose\" fill=\"" + escape_attribute(pose.color) + "\" points=\"" +
         corner(kArrowLengthPx, 0.0) + " " + corner(-kArrowLengthPx / 3.0, kArrowHalfWidthPx) +
         " " + corner(-kArrowLengthPx / 3.0, -kArrowHalfWidthPx) + "\"/>\n";
}

}  // namespace

std::string render_time_chart(const TimeChart& chart) {
  const Frame frame{kLeft, kTop, kWidth - kLeft - kRight, kTimeHeight - kTop - kBottom};
  const auto [time_domain, time_ticks] = nice_domain(0.0, chart.t_end_s, kTimeTicksX);
  auto [value_low, value_high] = value_range(chart.series, false);
  // Zero is always in view: the sign of a wheel speed or a command is what the plots are for.
  value_low = std::min(std::isfinite(value_low) ? value_low : 0.0, 0.0);
  value_high = std::max(std::isfinite(value_high) ? value_high : 0.0, 0.0);
  const double pad = (value_high - value_low) * kPadFraction;
  const auto [value_domain, value_ticks] = nice_domain(value_low - pad, value_high + pad, kTicksY);
  const Axis x{time_domain.first, time_domain.second, frame.left, frame.right()};
  const Axis y{value_domain.first, value_domain.second, frame.bottom(), frame.top};
  const std::string clip = chart.id + "-clip";

  std::string svg = open_svg(chart.id, chart.title, kTimeHeight) + clip_path(clip, frame);
  svg += shaded_intervals(chart, x, frame);
  svg += x_grid(time_ticks, x, frame, "time (s)") + y_grid(value_ticks, y, frame, chart.y_label);
  svg += vertical_markers(chart, x, frame);
  svg += "<g clip-path=\"url(#" + escape_attribute(clip) + ")\">\n";
  for (std::size_t i = 0; i < chart.series.size(); ++i) {
    const ChartSeries& series = chart.series[i];
    svg += series_path(series, decimate_by_bucket(series.points, x.low, x.high), x, y,
                       chart.id + "-series-" + std::to_string(i));
  }
  svg += "</g>\n" + frame_border(frame);
  std::vector<LegendEntry> entries = series_legend(chart.series);
  if (!chart.shaded.empty()) {
    entries.push_back({"fault active", "", "", true});
  }
  if (!chart.markers.empty()) {
    entries.push_back({"step boundary (step #)", "#777", "4 3", false});
  }
  return svg + legend(entries, frame) + "</svg>\n";
}

std::string render_path_chart(const PathChart& chart) {
  const Frame frame{kLeft, kTop, kWidth - kLeft - kRight, kPathHeight - kTop - kBottom};
  auto [x_low, x_high] = value_range(chart.series, true);
  auto [y_low, y_high] = value_range(chart.series, false);
  if (!std::isfinite(x_low) || !std::isfinite(y_low)) {
    x_low = x_high = y_low = y_high = 0.0;
  }
  const double span = std::max({x_high - x_low, y_high - y_low, kMinPathSpanM}) * (1.0 + 2.0 * kPadFraction);
  // Equal scaling: one metre is the same number of pixels on both axes.
  const double metres_per_px = std::max(span / frame.width, span / frame.height);
  const double half_w = frame.width * metres_per_px / 2.0;
  const double half_h = frame.height * metres_per_px / 2.0;
  const double cx = (x_low + x_high) / 2.0;
  const double cy = (y_low + y_high) / 2.0;
  const Axis x{cx - half_w, cx + half_w, frame.left, frame.right()};
  const Axis y{cy - half_h, cy + half_h, frame.bottom(), frame.top};
  const double step = nice_step(std::max(2.0 * half_w, 2.0 * half_h), kPathTicks);
  const std::string clip = chart.id + "-clip";

  std::string svg = open_svg(chart.id, chart.title, kPathHeight) + clip_path(clip, frame);
  svg += x_grid(ticks_with_step(x.low, x.high, step), x, frame, "x (m), world frame, 1:1 scale");
  svg += y_grid(ticks_with_step(y.low, y.high, step), y, frame, "y (m)");
  svg += "<g clip-path=\"url(#" + escape_attribute(clip) + ")\">\n";
  for (std::size_t i = 0; i < chart.series.size(); ++i) {
    svg += series_path(chart.series[i], decimate_by_stride(chart.series[i].points), x, y,
                       chart.id + "-series-" + std::to_string(i));
  }
  for (const PoseArrow& pose : chart.arrows) {
    svg += arrow(pose, x, y);
  }
  svg += "</g>\n" + frame_border(frame);
  return svg + legend(series_legend(chart.series), frame) + "</svg>\n";
}

}  // namespace hil::bench::report
