#include "hil/emulator/plant/map.hpp"

#include "yaml_section.hpp"

namespace hil::emulator::plant {
namespace {

void read_start(YamlSection section, MapConfig& map) {
  section.read_number("x_m", map.start.x_m);
  section.read_number("y_m", map.start.y_m);
  section.read_angle_deg("heading_deg", map.start_heading_rad);
  section.finish();
}

WallSegment read_wall(YamlSection& section) {
  section.require({"from_m", "to_m"});
  WallSegment wall;
  section.read_point("from_m", wall.from.x_m, wall.from.y_m);
  section.read_point("to_m", wall.to.x_m, wall.to.y_m);
  return wall;
}

BoxObstacle read_box(YamlSection& section) {
  section.require({"center_m", "size_m"});
  BoxObstacle box;
  section.read_point("center_m", box.center.x_m, box.center.y_m);
  section.read_point("size_m", box.length_x_m, box.width_y_m);
  if (!(box.length_x_m > 0.0 && box.width_y_m > 0.0)) {
    section.fail(section.node("size_m"), "a box needs a positive size", "give size_m as [length_x, width_y] > 0");
  }
  section.read_angle_deg("angle_deg", box.angle_rad);
  return box;
}

FrictionPatch read_patch(YamlSection& section) {
  section.require({"min_m", "max_m", "friction_scale"});
  FrictionPatch patch;
  section.read_point("min_m", patch.min.x_m, patch.min.y_m);
  section.read_point("max_m", patch.max.x_m, patch.max.y_m);
  if (!(patch.min.x_m < patch.max.x_m && patch.min.y_m < patch.max.y_m)) {
    section.fail(section.node("max_m"), "max_m must lie above and right of min_m",
                 "give the lower-left corner as min_m and the upper-right as max_m");
  }
  section.read_fraction("friction_scale", patch.friction_scale);
  return patch;
}

TapeLine read_tape(YamlSection& section) {
  section.require({"from_m", "to_m", "width_m"});
  TapeLine line;
  section.read_point("from_m", line.from.x_m, line.from.y_m);
  section.read_point("to_m", line.to.x_m, line.to.y_m);
  section.read_positive("width_m", line.width_m);
  return line;
}

template <typename Item, typename Reader>
void read_list(YamlSection& root, const char* key, std::vector<Item>& out, Reader reader) {
  for (YamlSection& section : root.list(key)) {
    out.push_back(reader(section));
    section.finish();
  }
}

}  // namespace

MapConfig load_map_config(const std::string& path) {
  YamlSection root(load_yaml_file(path), path, "");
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
