#include "hil/bench/perf/spread.hpp"

#include <algorithm>
#include <cmath>

namespace hil::bench::perf {
namespace {

// Nearest rank: the smallest sample with at least fraction of all samples at or below it.
double rank(const std::vector<double>& sorted, double fraction) {
  const auto n = static_cast<double>(sorted.size());
  const auto index = static_cast<std::size_t>(std::max(1.0, std::ceil(fraction * n))) - 1U;
  return sorted[std::min(index, sorted.size() - 1U)];
}

}  // namespace

Spread spread_of(std::vector<double> samples) {
  Spread spread;
  spread.count = samples.size();
  if (samples.empty()) return spread;
  std::sort(samples.begin(), samples.end());
  spread.median = rank(samples, 0.5);
  spread.p99 = rank(samples, 0.99);
  spread.max = samples.back();
  return spread;
}

}  // namespace hil::bench::perf
