#include "floor_sensors.hpp"

#include <algorithm>

namespace hil::emulator::plant {
namespace {

double squared_distance_to_segment(const Point2& point, const Point2& from, const Point2& to) {
  const double dx = to.x_m - from.x_m;
  const double dy = to.y_m - from.y_m;
  const double length_sq = dx * dx + dy * dy;
  double t = 0.0;
  if (length_sq > 0.0) {
    t = std::clamp(((point.x_m - from.x_m) * dx + (point.y_m - from.y_m) * dy) / length_sq, 0.0, 1.0);
  }
  const double ex = point.x_m - (from.x_m + t * dx);
  const double ey = point.y_m - (from.y_m + t * dy);
  return ex * ex + ey * ey;
}

}  // namespace

bool on_tape(const MapConfig& map, const Point2& point_world) {
  return std::any_of(map.tape_lines.begin(), map.tape_lines.end(), [&](const TapeLine& line) {
    const double half_width_m = line.width_m / 2.0;
    return squared_distance_to_segment(point_world, line.from, line.to) <= half_width_m * half_width_m;
  });
}

}  // namespace hil::emulator::plant
