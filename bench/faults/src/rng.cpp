#include "hil/bench/faults/rng.hpp"

#include <bit>
#include <cmath>
#include <limits>

namespace hil::bench::faults {

FaultRng FaultRng::for_fault(std::uint64_t scenario_seed, std::uint64_t fault_index,
                             std::uint64_t stream_tag) {
  // Each input goes through its own SplitMix round so neighbouring indices or tags give
  // unrelated streams (a plain XOR of small integers would collide: 1^2 == 0^3).
  using hil::emulator::splitmix64;
  std::uint64_t a = scenario_seed;
  std::uint64_t b = fault_index ^ 0xD1B54A32D192ED03ULL;
  std::uint64_t c = stream_tag ^ 0x8CB92BA72F3D8DD7ULL;
  const std::uint64_t mixed =
      splitmix64(a) ^ std::rotl(splitmix64(b), 21) ^ std::rotl(splitmix64(c), 42);
  return FaultRng(mixed);
}

std::uint64_t FaultRng::geometric_gap(double probability) {
  constexpr auto kNever = std::numeric_limits<std::uint64_t>::max();
  if (probability <= 0.0) {
    return kNever;
  }
  if (probability >= 1.0) {
    return 0;
  }
  // Inversion: floor(ln U / ln(1 - p)) with U in (0, 1]; 1 - uniform() is never 0.
  const double u = 1.0 - uniform();
  const double gap = std::floor(std::log(u) / std::log1p(-probability));
  if (!(gap < 1.8e19)) {
    return kNever;
  }
  return static_cast<std::uint64_t>(gap);
}

}  // namespace hil::bench::faults
