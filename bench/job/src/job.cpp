#include "hil/bench/job/job.hpp"

#include <chrono>
#include <string_view>

#include "hil/bench/report/html.hpp"
#include "hil/bench/trace/candump_codec.hpp"
#include "hil/bench/trace/trace_files.hpp"
#include "hil/bench/trace/wire_pcapng.hpp"

namespace hil::bench::job {
namespace {

// Writes what the options ask for, fills the record's trace hash and names the trace directory
// written; an error text when a file could not be written.
std::string write_outputs(const JobOptions& options, report::RunRecord& record,
                          report::RunSummary& summary, std::filesystem::path& trace_directory) {
  const trace::CandumpCodec codec = trace::candump_codec();
  if (!options.trace_dir.empty()) {
    std::string page = report::run_page_path(record.trace.header, record.several_seeds);
    page.resize(page.size() - std::string_view(".html").size());
    trace_directory = options.trace_dir / page;
    auto written = trace::write_trace_directory_with_capture(trace_directory, record.trace, codec);
    if (!written.ok()) return written.error().message;
    record.trace_hash = written.value();
  } else if (auto hash = trace::trace_hash(record.trace, codec); hash.ok()) {
    record.trace_hash = hash.value();
  }
  if (!options.pcap.empty()) {
    if (auto captured = trace::write_wire_pcapng(options.pcap, record.trace); !captured.ok()) {
      return captured.error().message;
    }
  }
  if (!options.report_dir.empty()) {
    auto page = report::write_run_page(options.report_dir, record);
    if (!page.ok()) return page.error().message;
    summary = page.value();
  }
  return {};
}

}  // namespace

std::optional<std::string> parallel_obstacle(const transport::LinkSpec& link) {
  if (std::holds_alternative<transport::InprocLink>(link) ||
      std::holds_alternative<transport::PtySpawnLink>(link)) {
    return std::nullopt;
  }
  if (std::holds_alternative<transport::CanLink>(link)) {
    return "every spawned hilemu is board node 1 on the same bus, so parallel runs would drive "
           "each other's robots";
  }
  return "one device serves one run at a time";
}

JobOutcome run_job(const scenario::Scenario& scenario, const JobOptions& options) {
  const auto started = std::chrono::steady_clock::now();
  scenario::RunResult result = scenario::run_scenario(scenario, options.run);
  JobOutcome outcome;
  if (!result.ok()) {
    outcome.error = result.error().message;
    return outcome;
  }
  outcome.facts = result.facts();
  report::RunRecord& record = outcome.record.emplace();
  record.trace = std::move(result.trace());
  record.several_seeds = options.several_seeds;
  record.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  report::RunSummary summary = report::summarize(record);
  outcome.error = write_outputs(options, record, summary, outcome.trace_directory);
  summary.wall_time_s = record.wall_time_s;
  outcome.summary = std::move(summary);
  return outcome;
}

}  // namespace hil::bench::job
