#include "hil/config/fields.hpp"
#include "hil/emulator/plant/map.hpp"

namespace hil::emulator::plant {
namespace {

using config::Fields;
using config::Range;

// The keys whose name carried the unit before values did, and the unit their numbers were in.
constexpr config::OldForm kOldForms[] = {
    {"x_m", "x", "m"},           {"y_m", "y", "m"},           {"heading_deg", "heading", "deg"},
    {"from_m", "from", "m"},     {"to_m", "to", "m"},         {"center_m", "center", "m"},
    {"size_m", "size", "m"},     {"angle_deg", "angle", "deg"}, {"min_m", "min", "m"},
    {"max_m", "max", "m"},       {"width_m", "width", "m"},
};
constexpr config::FileKind kMapFile{"map file", "docs/plant-file.md", kOldForms};

Point2 point(Fields& f, const std::string& key) {
  const std::vector<double> xy = f.quantities(key, "m", 2);
  return {xy[0], xy[1]};
}

void read_start(Fields f, MapConfig& map) {
  map.start.x_m = f.quantity("x", "m", Range::any, map.start.x_m);
  map.start.y_m = f.quantity("y", "m", Range::any, map.start.y_m);
  map.start_heading_rad = f.quantity("heading", "rad", Range::any, map.start_heading_rad);
  f.finish();
}

WallSegment read_wall(Fields& f) { return {point(f, "from"), point(f, "to")}; }

BoxObstacle read_box(Fields& f) {
  BoxObstacle box;
  box.center = point(f, "center");
  const Point2 size = point(f, "size");
  if (!(size.x_m > 0.0 && size.y_m > 0.0)) {
    f.fail("size", "a box needs a positive size; give it as [length_x, width_y], both > 0");
  }
  box.length_x_m = size.x_m;
  box.width_y_m = size.y_m;
  box.angle_rad = f.quantity("angle", "rad", Range::any, box.angle_rad);
  return box;
}

FrictionPatch read_patch(Fields& f) {
  FrictionPatch patch;
  patch.min = point(f, "min");
  patch.max = point(f, "max");
  if (!(patch.min.x_m < patch.max.x_m && patch.min.y_m < patch.max.y_m)) {
    f.fail("max", "must lie above and right of min; give the lower-left corner as min and the "
                  "upper-right as max");
  }
  patch.friction_scale = f.number("friction_scale", Range::fraction);
  return patch;
}

TapeLine read_tape(Fields& f) {
  TapeLine line;
  line.from = point(f, "from");
  line.to = point(f, "to");
  line.width_m = f.quantity("width", "m", Range::positive);
  return line;
}

template <typename Item, typename Reader>
void read_list(Fields& root, const char* key, std::vector<Item>& out, Reader reader) {
  for (Fields& entry : root.items(key)) {
    out.push_back(reader(entry));
    entry.finish();
  }
}

}  // namespace

MapConfig load_map_config(const std::string& path) {
  Fields root = Fields::load(path, kMapFile);
  MapConfig map;
  read_start(root.child("start"), map);
  read_list(root, "walls", map.walls, read_wall);
  read_list(root, "boxes", map.boxes, read_box);
  read_list(root, "friction_patches", map.friction_patches, read_patch);
  read_list(root, "tape_lines", map.tape_lines, read_tape);
  root.finish();
  return map;
}

}  // namespace hil::emulator::plant
