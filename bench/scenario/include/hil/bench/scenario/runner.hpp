#pragma once
// Runs one scenario on the in-process link: builds the InprocSession from the scenario, plays
// the fault timeline, records the trace at the scenario's sample period and evaluates the
// expectations. The trace's verdict lists every failed expectation in words a user can act on.
// Lockstep and single-threaded: the same scenario and seed give the same trace, so several runs
// may go in parallel threads.
#include <cstdint>
#include <optional>
#include <string>
#include <variant>

#include "hil/bench/scenario/scenario.hpp"
#include "hil/bench/trace/trace.hpp"
#include "hil/transport/link_spec.hpp"

namespace hil::bench::scenario {

struct RunOptions {
  std::optional<std::uint64_t> seed;  // overrides the scenario's emulator.seed
  std::optional<transport::LinkSpec> link;  // overrides the scenario's link
};

// A run that could not happen at all (an unsupported link, a fault the in-process link cannot
// apply): a configuration error, not a failed expectation.
struct RunError {
  std::string message;  // what, where and what to do
};

class RunResult {
 public:
  RunResult(trace::Trace trace) : state_(std::move(trace)) {}  // NOLINT: implicit like expected
  RunResult(RunError error) : state_(std::move(error)) {}      // NOLINT

  [[nodiscard]] bool ok() const { return std::holds_alternative<trace::Trace>(state_); }
  [[nodiscard]] const trace::Trace& trace() const { return std::get<trace::Trace>(state_); }
  [[nodiscard]] trace::Trace& trace() { return std::get<trace::Trace>(state_); }
  [[nodiscard]] const RunError& error() const { return std::get<RunError>(state_); }

 private:
  std::variant<trace::Trace, RunError> state_;
};

[[nodiscard]] RunResult run_scenario(const Scenario& scenario, const RunOptions& options = {});

}  // namespace hil::bench::scenario
