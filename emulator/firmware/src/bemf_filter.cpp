#include "hil/emulator/firmware/bemf_filter.hpp"

#include <cmath>

namespace hil::emulator::firmware {
namespace {

std::int32_t median_of_three(std::int32_t a, std::int32_t b, std::int32_t c) {
  if (a > b) {
    const std::int32_t t = a;
    a = b;
    b = t;
  }
  if (b > c) {
    b = c;
  }
  return a > b ? a : b;
}

}  // namespace

bool BemfFilter::accept(const std::int32_t (&raw_counts)[3]) {
  const auto median = static_cast<float>(median_of_three(raw_counts[0], raw_counts[1], raw_counts[2]));
  const float candidate = (1.0F - kBemfIirAlpha) * filtered_counts_ + kBemfIirAlpha * median;
  if (std::fabs(candidate) > kBemfGuardCounts) {
    return false;
  }
  filtered_counts_ = candidate;
  return true;
}

std::int32_t BemfFilter::corrected_counts(std::int32_t offset_counts) const {
  const std::int32_t corrected = static_cast<std::int32_t>(std::lround(filtered_counts_)) - offset_counts;
  return (corrected >= -kBemfDeadZoneCounts && corrected <= kBemfDeadZoneCounts) ? 0 : corrected;
}

}  // namespace hil::emulator::firmware
