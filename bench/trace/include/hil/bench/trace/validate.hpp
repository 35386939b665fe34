#pragma once
// A trace's internal consistency, checked once before anything is written: every sample has one
// value per header wheel and port, times only move forward, wire events match the link's medium.
// A failure here is a bug in whatever filled the trace, reported with the offending index.
#include "hil/bench/trace/result.hpp"
#include "hil/bench/trace/trace.hpp"

namespace hil::bench::trace {

[[nodiscard]] Status validate_trace(const Trace& trace);

}  // namespace hil::bench::trace
