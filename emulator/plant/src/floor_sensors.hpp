#pragma once
// Floor geometry queries for the analog reflectance sensors.
#include "hil/emulator/plant/map.hpp"

namespace hil::emulator::plant {

// True when the point lies on any tape line (within half its width of the centre line).
bool on_tape(const MapConfig& map, const Point2& point_world);

}  // namespace hil::emulator::plant
