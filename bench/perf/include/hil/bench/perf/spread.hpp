#pragma once
// Median and 99th percentile of measured samples (latencies, periods), nearest-rank.
#include <cstddef>
#include <vector>

namespace hil::bench::perf {

struct Spread {
  std::size_t count = 0;
  double median = 0.0;
  double p99 = 0.0;
  double max = 0.0;
};

// Nothing measured gives count 0 and zeros.
[[nodiscard]] Spread spread_of(std::vector<double> samples);

}  // namespace hil::bench::perf
