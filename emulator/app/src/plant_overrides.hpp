#pragma once
// What hilemu's command line changes on top of the plant file, as a scenario does on top of its
// plant: another map (`--map FILE`) and the wiring replaced as a whole (`--wire PORT:WHEEL` or
// `--wire PORT:WHEEL:reversed`, repeated, wheels by index in the stack's wheel order: differential
// left, right; mecanum front-left, front-right, back-left, back-right).
#include <string>
#include <vector>

#include "hil/emulator/plant.hpp"

namespace hil::emulator::app {

struct PlantOverrides {
  std::string map_file;
  std::vector<std::string> wires;
};

// Throws std::runtime_error saying which --wire or --map is wrong and how to write it.
void apply_overrides(const PlantOverrides& overrides, PlantConfig& plant);

}  // namespace hil::emulator::app
