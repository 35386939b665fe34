#pragma once
// The BEMF "encoder" signal chain of one motor: median of the three conversions of a sampling
// window, IIR low-pass, plausibility guard, then (v21) standstill offset and dead-zone.
#include <cstdint>

namespace hil::emulator::firmware {

inline constexpr float kBemfIirAlpha = 0.2F;           // weight of the new sample
inline constexpr float kBemfGuardCounts = 2000.0F;     // |filtered| above this is a glitch
inline constexpr std::int32_t kBemfDeadZoneCounts = 25;

class BemfFilter {
 public:
  // Feeds one window's three raw differences (V_high - V_low in ADC counts). Returns false when
  // the filtered value fails the guard: then nothing is stored and the caller must not integrate.
  bool accept(const std::int32_t (&raw_counts)[3]);
  void reset() { filtered_counts_ = 0.0F; }

  float filtered_counts() const { return filtered_counts_; }
  // Offset-corrected, dead-zoned BEMF: the value PID, position and telemetry use.
  std::int32_t corrected_counts(std::int32_t offset_counts) const;

 private:
  float filtered_counts_ = 0.0F;
};

}  // namespace hil::emulator::firmware
