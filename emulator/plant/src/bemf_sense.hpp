#pragma once
// What the firmware's ADC sees on a port's two motor terminals: the lead voltages through the
// divider, with per-port gain and standstill offset (drawn once from the seed), Gaussian noise
// per sample and optional glitch samples.
#include <array>
#include <cstdint>

#include "drive_unit.hpp"
#include "hil/emulator/firmware/hardware.hpp"
#include "hil/emulator/plant/config.hpp"
#include "hil/emulator/rng.hpp"

namespace hil::emulator::plant {

class BemfSense {
 public:
  BemfSense(const BemfSenseConfig& config, std::uint64_t seed);

  firmware::TerminalSample sample(std::uint8_t port, const LeadVoltages& leads,
                                  double noise_scale, double extra_glitch_probability);

  double gain(std::uint8_t port) const { return gain_[port]; }
  double offset_counts(std::uint8_t port) const { return offset_counts_[port]; }

  template <typename Hasher>
  void hash_into(Hasher& hasher) const {
    rng_.hash_into(hasher);
  }

 private:
  std::uint16_t terminal_counts(double lead_v, std::uint8_t port, double offset, double sigma);

  BemfSenseConfig config_;
  Rng rng_;
  std::array<double, firmware::kMotorPorts> gain_{};
  std::array<double, firmware::kMotorPorts> offset_counts_{};
};

}  // namespace hil::emulator::plant
