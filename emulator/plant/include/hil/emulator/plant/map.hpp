#pragma once
// The arena a robot drives in, as loaded from a map file (fixtures/maps/*.yaml, reference in
// docs/plant-file.md). World frame: x east, y north, metres, heading CCW from +x.
#include <string>
#include <vector>

namespace hil::emulator::plant {

struct Point2 {
  double x_m = 0.0;
  double y_m = 0.0;
};

// A thin wall between two points; a robot hitting it stops.
struct WallSegment {
  Point2 from;
  Point2 to;
};

// A solid rectangular obstacle, rotated by angle_rad about its centre.
struct BoxObstacle {
  Point2 center;
  double length_x_m = 0.0;
  double width_y_m = 0.0;
  double angle_rad = 0.0;
};

// An axis-aligned floor area where wheel friction is scaled; the fault injector switches it.
struct FrictionPatch {
  Point2 min;
  Point2 max;
  double friction_scale = 1.0;
};

// A strip of tape on the floor that a reflectance sensor sees.
struct TapeLine {
  Point2 from;
  Point2 to;
  double width_m = 0.0;
};

struct MapConfig {
  std::vector<WallSegment> walls;
  std::vector<BoxObstacle> boxes;
  std::vector<FrictionPatch> friction_patches;
  std::vector<TapeLine> tape_lines;
  Point2 start;
  double start_heading_rad = 0.0;
};

// Throws hil::config::FileError naming file:line and the fix for a missing, mistyped or unknown key.
MapConfig load_map_config(const std::string& path);

}  // namespace hil::emulator::plant
