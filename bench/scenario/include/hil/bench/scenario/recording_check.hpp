#pragma once
// A scenario's `compare` key evaluated on a finished run: the recording is read (and checked
// against its manifest) when the run ends, each band of the key becomes one band per samples.csv
// column of its field, and every column that leaves its band gives one failed expectation saying
// when, by how much and against which recording. A recording that cannot be read is a failed
// expectation too, saying how to regenerate it.
#include <string>
#include <vector>

#include "hil/bench/scenario/scenario.hpp"
#include "hil/bench/trace/recording.hpp"
#include "hil/bench/trace/trace.hpp"

namespace hil::bench::scenario {

// The bands of `compare` for the columns both traces have (every wheel, every port).
[[nodiscard]] trace::ComparisonSpec comparison_spec(const RecordingComparison& compare,
                                                    const trace::TraceHeader& header);

// One sentence per column that left its band (the first time it did), and one for a duration
// mismatch; empty when every band held.
[[nodiscard]] std::vector<std::string> band_failures(const trace::Trace& run,
                                                     const trace::Trace& recording,
                                                     const trace::ComparisonSpec& spec);

// Appends the failures of scenario.expect.compare (when it has one) to run.verdict.failures.
void append_recording_failures(const Scenario& scenario, trace::Trace& run);

}  // namespace hil::bench::scenario
