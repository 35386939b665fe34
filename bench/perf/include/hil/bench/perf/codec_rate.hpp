#pragma once
// Encode+decode rate of the codec on one core (the calling thread), serial and CAN, with the
// workload of codec_workload.hpp.
#include <cstdint>

namespace hil::bench::perf {

enum class CodecKind : std::uint8_t { kSerial, kCan };

struct CodecRate {
  std::uint64_t frames = 0;      // frames encoded and decoded back
  std::uint64_t mismatches = 0;  // frames that did not come back as sent (must be 0)
  double wall_s = 0.0;
  double cpu_s = 0.0;  // this thread's CPU time over the same interval
  [[nodiscard]] double frames_per_s() const { return wall_s > 0.0 ? static_cast<double>(frames) / wall_s : 0.0; }
  [[nodiscard]] double frames_per_cpu_s() const { return cpu_s > 0.0 ? static_cast<double>(frames) / cpu_s : 0.0; }
};

// Repeats batches until at least min_wall_s has passed.
[[nodiscard]] CodecRate measure_codec(CodecKind kind, double min_wall_s);

}  // namespace hil::bench::perf
