#include "hil/bench/scenario/recording_check.hpp"

#include <cmath>
#include <sstream>

#include "hil/bench/trace/candump_codec.hpp"
#include "hil/bench/trace/number_text.hpp"
#include "hil/bench/trace/sample_columns.hpp"
#include "hil/bench/trace/trace_files.hpp"

namespace hil::bench::scenario {

namespace {

// Three significant digits: enough to see how far out a signal went.
std::string significant(double value) {
  std::ostringstream out;
  out.precision(3);
  out << value;
  return out.str();
}

std::string excess_text(const trace::BandViolation& violation) {
  if (std::isnan(violation.value)) return " (the run has no value there)";
  const double excess = violation.value > violation.upper ? violation.value - violation.upper
                                                          : violation.lower - violation.value;
  return " (by " + significant(excess) + ")";
}

}  // namespace

trace::ComparisonSpec comparison_spec(const RecordingComparison& compare,
                                      const trace::TraceHeader& header) {
  trace::ComparisonSpec spec;
  spec.time_shift_tolerance_us = compare.time_shift_us;
  for (const scenario::CompareBand& band : compare.bands) {
    for (const trace::SampleColumn& column : trace::sample_columns(header)) {
      if (column.field == band.field) spec.bands.push_back({column.name, band.tolerance});
    }
  }
  return spec;
}

std::vector<std::string> band_failures(const trace::Trace& run, const trace::Trace& recording,
                                       const trace::ComparisonSpec& spec) {
  std::vector<std::string> out;
  bool duration_reported = false;
  for (const trace::SignalBand& band : spec.bands) {
    trace::ComparisonSpec one = spec;
    one.bands = {band};
    auto outcome = trace::compare_to_recording(run, recording, one);
    if (!outcome.ok()) {
      out.push_back(outcome.error().message);
      continue;
    }
    const std::optional<trace::BandViolation>& violation = outcome->first_violation;
    if (!violation) continue;
    const bool duration = violation->signal == trace::kDurationSignal;
    if (duration && duration_reported) continue;
    duration_reported = duration_reported || duration;
    out.push_back(describe(*violation) + excess_text(*violation));
  }
  return out;
}

void append_recording_failures(const Scenario& scenario, trace::Trace& run) {
  if (!scenario.expect.compare) return;
  const RecordingComparison& compare = *scenario.expect.compare;
  const std::string prefix = "compare with " + compare.recording + ": ";
  auto recording = trace::read_trace_directory(compare.recording_path, trace::candump_codec());
  if (!recording.ok()) {
    run.verdict.failures.push_back(prefix +
                                   "the recording cannot be read: " + recording.error().message +
                                   "; record it with `hilbench record " + scenario.file +
                                   " --out " + compare.recording_path + "`");
    return;
  }
  // A recording is one seed's run; under another seed (--seeds) every band may be left for that
  // reason alone, so it is said first, before the signals that show it.
  if (run.header.seed != recording->header.seed) {
    run.verdict.failures.push_back(
        prefix + "the recording was made with seed " + std::to_string(recording->header.seed) +
        " and this run uses seed " + std::to_string(run.header.seed) +
        "; a recording holds one seed's run, so compare it under that seed");
  }
  const trace::ComparisonSpec spec = comparison_spec(compare, recording->header);
  for (const std::string& failure : band_failures(run, *recording, spec)) {
    run.verdict.failures.push_back(prefix + failure);
  }
}

}  // namespace hil::bench::scenario
