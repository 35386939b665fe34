#pragma once
// A synthetic but plausible run for the tests of traces and reports: a mecanum robot drives
// 0.5 m forward, turns 90 degrees left, drives 0.4 m and strafes 0.3 m right, with two faults,
// over a serial link. Built by hand rather than run, so the trace and report tests control every
// value they check (faults at known times, a known failure) without depending on the physics.
#include <cstdint>

#include "hil/bench/trace/trace.hpp"

namespace hil::bench::test {

[[nodiscard]] trace::Trace make_example_trace(std::uint64_t seed = 7);

}  // namespace hil::bench::test
