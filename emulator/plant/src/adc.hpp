#pragma once
// The board's 12-bit ADC against its 3.3 V reference, shared by every analog input.
#include <cmath>
#include <cstdint>

#include "hil/emulator/firmware/hardware.hpp"

namespace hil::emulator::plant {

inline constexpr double kAdcReferenceV = 3.3;

// noise_counts is added before rounding, as a real converter's input noise would be.
inline std::uint16_t adc_counts(double pin_v, double noise_counts) {
  const double full_scale = static_cast<double>(firmware::kAdcFullScaleCounts);
  const double counts = std::nearbyint(pin_v / kAdcReferenceV * full_scale + noise_counts);
  if (!(counts > 0.0)) {
    return 0;
  }
  return counts >= full_scale ? firmware::kAdcFullScaleCounts : static_cast<std::uint16_t>(counts);
}

}  // namespace hil::emulator::plant
