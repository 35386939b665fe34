#pragma once
// Comparing a run against a fixture recording (a trace directory, read_trace_directory) with
// two-sided tolerance bands. A band is an absolute +- tolerance on one samples.csv column; with a
// time shift tolerance tau the run's value at t may match the recording anywhere in
// [t - tau, t + tau], so a run that is a few milliseconds early or late still passes while a
// different shape does not:
//   lower(t) = min over |s| <= tau of recording(t + s) - tolerance
//   upper(t) = max over |s| <= tau of recording(t + s) + tolerance
// The recording is linearly interpolated between its samples. The run's duration must match the
// recording's within tau plus one sample period.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "hil/bench/trace/result.hpp"
#include "hil/bench/trace/trace.hpp"

namespace hil::bench::trace {

// The pseudo-signal a duration mismatch is reported on.
inline constexpr const char* kDurationSignal = "duration_s";

struct SignalBand {
  std::string column;      // a numeric column of samples.csv, e.g. truth_x_m
  double tolerance = 0.0;  // absolute, in the column's unit, on both sides
};

struct ComparisonSpec {
  std::vector<SignalBand> bands;
  std::uint64_t time_shift_tolerance_us = 0;
};

struct BandViolation {
  std::uint64_t time_us = 0;  // the run's sample time
  std::string signal;         // the column, or kDurationSignal
  double value = 0.0;         // the run's value
  double lower = 0.0;         // the band at that time
  double upper = 0.0;
};

struct ComparisonOutcome {
  std::size_t samples_compared = 0;
  std::optional<BandViolation> first_violation;  // the earliest, bands in spec order at a time
};

// "at t=1.250000 s truth_x_m = 0.532 is above the band [0.49, 0.51] of the recording"
[[nodiscard]] std::string describe(const BandViolation& violation);

// kBadComparison when a band names a column missing from either trace, a mode or time column,
// or a negative or non-finite tolerance, or when the recording has no samples.
[[nodiscard]] Result<ComparisonOutcome> compare_to_recording(const Trace& run,
                                                             const Trace& recording,
                                                             const ComparisonSpec& spec);

}  // namespace hil::bench::trace
