#include "hil/bench/trace/recording.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "hil/bench/trace/number_text.hpp"
#include "hil/bench/trace/sample_columns.hpp"

namespace hil::bench::trace {

namespace {

constexpr double kMicrosPerSecond = 1e6;

struct ResolvedBand {
  SampleColumn run_column;
  SampleColumn recording_column;
  double tolerance = 0.0;
};

std::optional<SampleColumn> find_column(const TraceHeader& header, const std::string& name) {
  for (SampleColumn& column : sample_columns(header)) {
    if (column.name == name) {
      return column;
    }
  }
  return std::nullopt;
}

Error bad_band(const SignalBand& band, const std::string& what) {
  return {ErrorCode::kBadComparison,
          "recording band on '" + band.column + "': " + what +
              "; bands take a numeric samples.csv column (docs/trace-format.md) and a "
              "tolerance >= 0"};
}

Result<std::vector<ResolvedBand>> resolve(const Trace& run, const Trace& recording,
                                          const ComparisonSpec& spec) {
  std::vector<ResolvedBand> resolved;
  for (const SignalBand& band : spec.bands) {
    if (!std::isfinite(band.tolerance) || band.tolerance < 0.0) {
      return bad_band(band, "tolerance " + format_number(band.tolerance) + " is not >= 0");
    }
    const auto run_column = find_column(run.header, band.column);
    const auto recording_column = find_column(recording.header, band.column);
    if (!run_column || !recording_column) {
      return bad_band(band, std::string("no such column in the ") +
                                (run_column ? "recording" : "run"));
    }
    if (!is_numeric_signal(*run_column)) {
      return bad_band(band, "time and mode columns cannot take a band; band the port's target");
    }
    resolved.push_back({*run_column, *recording_column, band.tolerance});
  }
  return resolved;
}

// The first sample strictly after t.
std::vector<Sample>::const_iterator first_after(const std::vector<Sample>& samples, double t_us) {
  return std::upper_bound(
      samples.begin(), samples.end(), t_us,
      [](double t, const Sample& sample) { return t < static_cast<double>(sample.time_us); });
}

// The recording's value of `column` at time t, linear between samples, clamped at the ends.
double interpolate(const std::vector<Sample>& samples, const SampleColumn& column, double t_us) {
  const auto after = first_after(samples, t_us);
  if (after == samples.begin()) {
    return column_value(column, samples.front());
  }
  if (after == samples.end()) {
    return column_value(column, samples.back());
  }
  const Sample& before = *(after - 1);
  const double t0 = static_cast<double>(before.time_us);
  const double fraction = (t_us - t0) / (static_cast<double>(after->time_us) - t0);
  const double v0 = column_value(column, before);
  return v0 + fraction * (column_value(column, *after) - v0);
}

struct Envelope {
  double low = std::numeric_limits<double>::infinity();
  double high = -std::numeric_limits<double>::infinity();
  bool saw_nan = false;  // a signal the recording did not have (NaN) matches only NaN

  void add(double value) {
    if (std::isnan(value)) {
      saw_nan = true;
      return;
    }
    low = std::min(low, value);
    high = std::max(high, value);
  }
};

Envelope envelope(const std::vector<Sample>& samples, const SampleColumn& column, double from_us,
                  double to_us) {
  Envelope result;
  result.add(interpolate(samples, column, from_us));
  result.add(interpolate(samples, column, to_us));
  for (auto inside = first_after(samples, from_us); inside != samples.end() && static_cast<double>(inside->time_us) < to_us; ++inside) {
    result.add(column_value(column, *inside));
  }
  return result;
}

std::optional<BandViolation> check_sample(const Sample& sample, const Trace& recording,
                                          const std::vector<ResolvedBand>& bands,
                                          double from_us, double to_us) {
  for (const ResolvedBand& band : bands) {
    const double value = column_value(band.run_column, sample);
    const Envelope reference = envelope(recording.samples, band.recording_column, from_us, to_us);
    const double lower = reference.low - band.tolerance;
    const double upper = reference.high + band.tolerance;
    const bool inside = std::isnan(value) ? reference.saw_nan : (value >= lower && value <= upper);
    if (!inside) {
      return BandViolation{sample.time_us, band.run_column.name, value, lower, upper};
    }
  }
  return std::nullopt;
}

std::optional<BandViolation> check_duration(const Trace& run, const Trace& recording,
                                            std::uint64_t shift_us) {
  const std::uint64_t run_end_us = run.samples.empty() ? 0 : run.samples.back().time_us;
  const std::uint64_t recording_end_us = recording.samples.back().time_us;
  const std::uint64_t allowed_us =
      shift_us + std::max(run.header.sample_period_us, recording.header.sample_period_us);
  // Judged in whole microseconds: in seconds, 0.86 - 0.84 > 0.02 and an end exactly on the
  // band's edge would fail while the message shows it inside.
  const std::uint64_t apart_us = run_end_us > recording_end_us ? run_end_us - recording_end_us
                                                               : recording_end_us - run_end_us;
  if (apart_us <= allowed_us) {
    return std::nullopt;
  }
  const double allowed_s = static_cast<double>(allowed_us) / kMicrosPerSecond;
  const double run_s = static_cast<double>(run_end_us) / kMicrosPerSecond;
  const double recording_s = static_cast<double>(recording_end_us) / kMicrosPerSecond;
  return BandViolation{std::min(run_end_us, recording_end_us), kDurationSignal, run_s,
                       recording_s - allowed_s, recording_s + allowed_s};
}

}  // namespace

std::string describe(const BandViolation& violation) {
  const char* side = violation.value > violation.upper   ? "above"
                     : violation.value < violation.lower ? "below"
                                                         : "outside";
  return "at t=" + format_time_s(violation.time_us) + " s " + violation.signal + " = " +
         format_number(violation.value) + " is " + side + " the band [" +
         format_number(violation.lower) + ", " + format_number(violation.upper) +
         "] of the recording";
}

Result<ComparisonOutcome> compare_to_recording(const Trace& run, const Trace& recording,
                                               const ComparisonSpec& spec) {
  if (recording.samples.empty()) {
    return Error{ErrorCode::kBadComparison,
                 "the recording of " + recording.header.scenario +
                     " has no samples; re-record it with hilbench record"};
  }
  auto bands = resolve(run, recording, spec);
  if (!bands) {
    return bands.error();
  }
  const auto shift_us = static_cast<double>(spec.time_shift_tolerance_us);
  const auto first_us = static_cast<double>(recording.samples.front().time_us);
  const auto last_us = static_cast<double>(recording.samples.back().time_us);
  ComparisonOutcome outcome;
  for (const Sample& sample : run.samples) {
    const auto t_us = static_cast<double>(sample.time_us);
    const double from_us = std::max(first_us, t_us - shift_us);
    const double to_us = std::min(last_us, t_us + shift_us);
    if (from_us > to_us) {
      continue;  // outside the recording: the duration check reports it
    }
    ++outcome.samples_compared;
    outcome.first_violation = check_sample(sample, recording, *bands, from_us, to_us);
    if (outcome.first_violation) {
      return outcome;
    }
  }
  outcome.first_violation = check_duration(run, recording, spec.time_shift_tolerance_us);
  return outcome;
}

}  // namespace hil::bench::trace
