#include "plant_overrides.hpp"

#include <array>
#include <charconv>
#include <stdexcept>
#include <string_view>

namespace hil::emulator::app {
namespace {

bool parse_index(std::string_view text, unsigned limit, std::uint8_t& out) {
  unsigned value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size() || value >= limit) return false;
  out = static_cast<std::uint8_t>(value);
  return true;
}

plant::PortWiring parse_wire(const std::string& wire, std::uint8_t& port, unsigned wheels) {
  const auto fail = [&](const std::string& why) {
    return std::runtime_error("--wire '" + wire + "': " + why +
                              "; write PORT:WHEEL or PORT:WHEEL:reversed, e.g. --wire 0:1:reversed");
  };
  const std::string_view text(wire);
  const std::size_t first = text.find(':');
  if (first == std::string_view::npos) throw fail("no wheel given");
  const std::size_t second = text.find(':', first + 1);
  const std::string_view wheel_text =
      text.substr(first + 1, second == std::string_view::npos ? std::string_view::npos : second - first - 1);
  plant::PortWiring wiring{true, 0, 1};
  if (!parse_index(text.substr(0, first), firmware::kMotorPorts, port)) {
    throw fail("the port must be 0.." + std::to_string(firmware::kMotorPorts - 1));
  }
  if (!parse_index(wheel_text, wheels, wiring.wheel)) {
    throw fail("this plant's wheels are 0.." + std::to_string(wheels - 1));
  }
  if (second != std::string_view::npos) {
    if (text.substr(second + 1) != "reversed") throw fail("the polarity can only be 'reversed'");
    wiring.polarity = -1;
  }
  return wiring;
}

}  // namespace

void apply_overrides(const PlantOverrides& overrides, PlantConfig& plant) {
  if (!overrides.map_file.empty()) plant.map = plant::load_map_config(overrides.map_file);
  if (overrides.wires.empty()) return;
  std::array<plant::PortWiring, firmware::kMotorPorts> wiring{};
  for (const std::string& wire : overrides.wires) {
    std::uint8_t port = 0;
    const plant::PortWiring parsed = parse_wire(wire, port, plant::wheel_count(plant.chassis.kind));
    if (wiring[port].connected) {
      throw std::runtime_error("--wire: port " + std::to_string(port) +
                               " is wired twice; give each port one --wire");
    }
    wiring[port] = parsed;
  }
  plant.wiring = wiring;
  try {
    plant::validate_plant_config(plant);
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string("--wire: the plant rejects this wiring: ") + e.what());
  }
}

}  // namespace hil::emulator::app
