#pragma once
// The emulated robot the firmware core drives: DC gear motors behind H-bridges, a battery, BEMF
// and IMU sensing, floor and bumper sensors, and a Box2D chassis in a walled arena.
//
// Time only moves in advance(): motors and wheels are integrated over exactly the requested
// interval (so a 544 us coast window is seen as such), the chassis at a fixed physics step.
// The same configuration, seed and sequence of calls give bit-identical states.
#include <cstdint>
#include <memory>
#include <string>

#include "hil/emulator/firmware/hardware.hpp"
#include "hil/emulator/plant/config.hpp"
#include "hil/emulator/plant/faults.hpp"
#include "hil/emulator/plant/ground_truth.hpp"

namespace hil::emulator {

using plant::GroundTruth;
using plant::PlantConfig;
using plant::PlantFaults;
using plant::load_plant_config;

class Plant {
 public:
  Plant(const PlantConfig& config, std::uint64_t seed);
  ~Plant();
  Plant(Plant&&) noexcept;
  Plant& operator=(Plant&&) noexcept;
  Plant(const Plant&) = delete;
  Plant& operator=(const Plant&) = delete;

  // Firmware-facing hardware: what the H-bridges, ADCs and IMU of the board see.
  // Unwired ports ignore commands and read as floating inputs (noise around zero).
  void set_bridge(std::uint8_t port, firmware::BridgeState state, std::int16_t duty_counts);
  firmware::TerminalSample read_terminals(std::uint8_t port);
  std::uint16_t read_battery_adc();
  firmware::ImuSample read_imu();
  std::uint16_t read_analog(std::uint8_t channel);   // unconfigured channel: 0
  bool read_digital(std::uint8_t channel);           // unconfigured channel: false

  // Moves simulated time forward; no allocation.
  void advance(std::uint32_t dt_us);

  GroundTruth ground_truth() const;
  std::uint64_t state_hash() const;
  PlantFaults& faults();
  const PlantConfig& config() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hil::emulator
