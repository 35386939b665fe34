#pragma once
// run.json: everything about a run that is not a time series (header, verdict, steps, faults,
// link statistics, firmware faults). Times are integer microseconds, keys end in _us.
#include <string>
#include <string_view>

#include "hil/bench/trace/result.hpp"
#include "hil/bench/trace/trace.hpp"

namespace hil::bench::trace {

[[nodiscard]] std::string render_run_json(const Trace& trace);
// The trace without samples and wire events, which live in their own files.
[[nodiscard]] Result<Trace> parse_run_json(std::string_view text, std::string_view source_name);

}  // namespace hil::bench::trace
