#include "hil/bench/report/run_record.hpp"

#include <algorithm>

namespace hil::bench::report {

namespace {

bool is_safe_path_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' ||
         c == '_' || c == '-';
}

// One path segment that cannot climb out of the report directory or be hidden.
std::string safe_segment(std::string segment) {
  std::replace_if(segment.begin(), segment.end(), [](char c) { return !is_safe_path_char(c); },
                  '_');
  if (segment.empty() || segment.front() == '.') {
    segment.insert(segment.begin(), '_');
  }
  return segment;
}

std::uint64_t simulated_duration_us(const trace::Trace& trace) {
  std::uint64_t end_us = trace.samples.empty() ? 0 : trace.samples.back().time_us;
  for (const trace::StepResult& step : trace.steps) {
    end_us = std::max(end_us, step.end_us);
  }
  return end_us;
}

}  // namespace

std::string run_label(const trace::TraceHeader& header, bool several_seeds) {
  return several_seeds ? header.scenario + " seed=" + std::to_string(header.seed) : header.scenario;
}

std::string run_page_path(const trace::TraceHeader& header, bool several_seeds) {
  std::string path;
  std::size_t start = 0;
  while (start <= header.scenario.size()) {
    const std::size_t slash = std::min(header.scenario.find('/', start), header.scenario.size());
    const std::string segment = header.scenario.substr(start, slash - start);
    if (!segment.empty()) {
      path += (path.empty() ? "" : "/") + safe_segment(segment);
    }
    start = slash + 1;
  }
  if (path.empty()) {
    path = "_";
  }
  if (several_seeds) {
    path += ".seed-" + std::to_string(header.seed);
  }
  return path + ".html";
}

RunSummary summarize(const RunRecord& record) {
  const trace::Trace& trace = record.trace;
  return RunSummary{run_label(trace.header, record.several_seeds),
                    trace.header.scenario,
                    trace.header.seed,
                    trace.header.link_spec,
                    trace.verdict.passed,
                    trace.verdict.failures,
                    trace.verdict.inconclusive,
                    trace.steps,
                    simulated_duration_us(trace),
                    record.wall_time_s,
                    run_page_path(trace.header, record.several_seeds),
                    trace.audit};
}

std::size_t count_passed(std::span<const RunSummary> runs) {
  return static_cast<std::size_t>(
      std::count_if(runs.begin(), runs.end(), [](const RunSummary& run) { return run.passed; }));
}

std::size_t count_inconclusive(std::span<const RunSummary> runs) {
  return static_cast<std::size_t>(std::count_if(
      runs.begin(), runs.end(), [](const RunSummary& run) { return !run.inconclusive.empty(); }));
}

std::size_t count_failed(std::span<const RunSummary> runs) {
  return runs.size() - count_passed(runs) - count_inconclusive(runs);
}

const char* result_word(const RunSummary& run) {
  if (!run.inconclusive.empty()) return "INCONCLUSIVE";
  return run.passed ? "PASS" : "FAIL";
}

std::string first_reason(const RunSummary& run) {
  if (!run.inconclusive.empty()) return run.inconclusive;
  return run.failures.empty() ? std::string() : run.failures.front();
}

std::size_t count_passed_steps(const RunSummary& run) {
  return static_cast<std::size_t>(std::count_if(run.steps.begin(), run.steps.end(),
                                                [](const trace::StepResult& step) {
                                                  return step.passed;
                                                }));
}

}  // namespace hil::bench::report
