#pragma once
// What the reports know about a run. A RunRecord holds the whole trace, for the run's HTML page;
// a RunSummary is the small part the console lines, the summary table, JUnit and the HTML index
// need, so a runner with thousands of runs can drop each trace once its page is written.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "hil/bench/trace/trace.hpp"

namespace hil::bench::report {

struct RunRecord {
  trace::Trace trace;
  bool several_seeds = false;  // the scenario runs with several seeds: name runs by seed too
  double wall_time_s = 0.0;    // kept out of the trace, which must not change between runs
  std::optional<std::uint64_t> trace_hash;
};

struct RunSummary {
  std::string label;  // scenario, plus " seed=N" when several seeds run
  std::string scenario;
  std::uint64_t seed = 0;
  std::string link_spec;
  bool passed = false;
  std::vector<std::string> failures;
  std::string inconclusive;  // why the run says nothing about the robot (trace::Verdict)
  std::vector<trace::StepResult> steps;
  std::uint64_t simulated_us = 0;
  double wall_time_s = 0.0;
  std::string page;  // the run's HTML page relative to the report directory
  std::optional<trace::CorruptionAudit> audit;  // audited runs only
};

[[nodiscard]] std::string run_label(const trace::TraceHeader& header, bool several_seeds);
// e.g. wheel_order/mecanum_forward.html or wheel_order/mecanum_forward.seed-3.html; characters
// other than [A-Za-z0-9._-] in a path segment become '_'.
[[nodiscard]] std::string run_page_path(const trace::TraceHeader& header, bool several_seeds);

// The summary of a record; `page` is filled from run_page_path.
[[nodiscard]] RunSummary summarize(const RunRecord& record);

[[nodiscard]] std::size_t count_passed(std::span<const RunSummary> runs);
// Runs that failed the robot: neither passed nor inconclusive.
[[nodiscard]] std::size_t count_failed(std::span<const RunSummary> runs);
[[nodiscard]] std::size_t count_inconclusive(std::span<const RunSummary> runs);
// PASS, FAIL or INCONCLUSIVE, as every report writes a run's result.
[[nodiscard]] const char* result_word(const RunSummary& run);
// The reason a report shows first: the inconclusive run's, else the first failure, else "".
[[nodiscard]] std::string first_reason(const RunSummary& run);
[[nodiscard]] std::size_t count_passed_steps(const RunSummary& run);

}  // namespace hil::bench::report
