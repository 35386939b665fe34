#pragma once
// The project's one seeded generator, shared by the plant's noise sources and the bench's fault
// engine. std:: engines' distributions (std::normal_distribution, ...) are implemented
// differently by each standard library, so the same seed would give different draws across
// toolchains; this generator and its Gaussian are fully specified here, integer arithmetic up to
// the final scaling.
#include <bit>
#include <cmath>
#include <cstdint>

namespace hil::emulator {

// splitmix64 step: spreads one seed into well-mixed words (the generator's state, or the inputs
// of a stream derivation).
inline std::uint64_t splitmix64(std::uint64_t& state) {
  state += 0x9E3779B97F4A7C15ULL;
  std::uint64_t z = state;
  z = (z ^ (z >> 30U)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27U)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31U);
}

// xoshiro256** generator (Blackman and Vigna), its state filled from the seed by splitmix64.
// Callers keep one instance per independent source so that an extra draw in one source does not
// shift every other source's draws.
class Rng {
 public:
  explicit Rng(std::uint64_t seed) {
    for (auto& word : state_) {
      word = splitmix64(seed);
    }
  }

  // Stream `stream` of `seed`: the plant's numbered noise sources. Stream 0 is Rng(seed).
  Rng(std::uint64_t seed, std::uint64_t stream) : Rng(seed ^ (stream * 0xD1B54A32D192ED03ULL)) {}

  std::uint64_t next_u64() {
    const std::uint64_t result = std::rotl(state_[1] * 5U, 7) * 9U;
    const std::uint64_t t = state_[1] << 17U;
    state_[2] ^= state_[0];
    state_[3] ^= state_[1];
    state_[1] ^= state_[2];
    state_[0] ^= state_[3];
    state_[2] ^= t;
    state_[3] = std::rotl(state_[3], 45);
    return result;
  }

  // Uniform in [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(next_u64() >> 11U) * 0x1.0p-53; }

  // Uniform integer in [0, bound) without modulo bias; bound 0 returns 0 without a draw.
  std::uint64_t below(std::uint64_t bound) {
    if (bound == 0) {
      return 0;
    }
    // Rejection of the incomplete top block keeps every value equally likely.
    const std::uint64_t limit = UINT64_MAX - UINT64_MAX % bound;
    std::uint64_t x = next_u64();
    while (x >= limit) {
      x = next_u64();
    }
    return x % bound;
  }

  // True with `probability`; a certain outcome (<= 0 or >= 1) costs no draw.
  bool chance(double probability) {
    if (probability <= 0.0) {
      return false;
    }
    if (probability >= 1.0) {
      return true;
    }
    return uniform() < probability;
  }

  // Standard normal by the Marsaglia polar method; the spare value is kept (and hashed).
  double gaussian() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    double u = 0.0;
    double v = 0.0;
    double s = 0.0;
    do {
      u = 2.0 * uniform() - 1.0;
      v = 2.0 * uniform() - 1.0;
      s = u * u + v * v;
    } while (s >= 1.0 || s == 0.0);
    const double scale = std::sqrt(-2.0 * std::log(s) / s);
    spare_ = v * scale;
    has_spare_ = true;
    return u * scale;
  }

  template <typename Hasher>
  void hash_into(Hasher& hasher) const {
    for (const auto word : state_) {
      hasher.add(word);
    }
    hasher.add(has_spare_);
    hasher.add(spare_);
  }

 private:
  std::uint64_t state_[4] = {};
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace hil::emulator
