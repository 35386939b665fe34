// The scenario's wiring override: the plant file's `wiring` list format, replacing the plant's
// wiring as a whole, so a scenario can mis-wire a correct plant without a plant file of its own.
#include <array>

#include "parse.hpp"

namespace hil::bench::scenario::detail {

std::vector<std::string> wheel_names(emulator::plant::DriveKind kind) {
  if (kind == emulator::plant::DriveKind::kDifferential) return {"left", "right"};
  return {"front_left", "front_right", "back_left", "back_right"};
}

void parse_wiring(Fields& root, emulator::PlantConfig& plant) {
  std::vector<Fields> entries = root.items("wiring");
  if (entries.empty()) return;
  const std::vector<std::string> names = wheel_names(plant.chassis.kind);
  std::array<emulator::plant::PortWiring, emulator::firmware::kMotorPorts> wiring{};
  std::array<bool, emulator::plant::kMaxWheels> wheel_taken{};
  for (Fields& entry : entries) {
    const auto port = static_cast<std::size_t>(entry.integer("port", 0, kPorts - 1));
    if (wiring[port].connected) {
      entry.fail("port", "port " + std::to_string(port) + " is wired twice; give each port one entry");
    }
    const std::string wheel = entry.text("wheel");
    std::size_t index = names.size();
    std::string listed;
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (names[i] == wheel) index = i;
      listed += (listed.empty() ? "" : ", ") + names[i];
    }
    if (index == names.size()) {
      entry.fail("wheel", "'" + wheel + "' is not a wheel of this plant; use one of " + listed);
    }
    if (wheel_taken[index]) {
      entry.fail("wheel", "wheel " + wheel + " is driven by two ports; wire each wheel to one port");
    }
    wheel_taken[index] = true;
    const bool reversed =
        entry.choice("polarity", {"normal", "reversed"}, std::string("normal")) == "reversed";
    wiring[port] = {true, static_cast<std::uint8_t>(index), reversed ? -1 : 1};
    entry.finish();
  }
  plant.wiring = wiring;
  try {
    emulator::plant::validate_plant_config(plant);
  } catch (const std::exception& e) {
    root.fail("wiring", std::string("the plant rejects this wiring: ") + e.what());
  }
}

}  // namespace hil::bench::scenario::detail
