#pragma once
// One run of a scenario with what it leaves behind, made the same way for `hilbench run` and for
// the Python package: the run, its trace directory (with wire.pcapng) and trace hash, a pcapng
// capture, its HTML page, and the summary
// that console lines, JUnit and the report index are made from.
#include <filesystem>
#include <optional>
#include <string>

#include "hil/bench/report/run_record.hpp"
#include "hil/bench/scenario/runner.hpp"
#include "hil/bench/scenario/scenario.hpp"
#include "hil/transport/link_spec.hpp"

namespace hil::bench::job {

struct JobOptions {
  scenario::RunOptions run;
  // DIR: the trace directory goes to DIR/<the run's page path without .html>/. Empty: none is
  // written, and the trace hash is computed all the same.
  std::filesystem::path trace_dir;
  // DIR: the run's HTML page goes there (report::write_run_page). Empty: none.
  std::filesystem::path report_dir;
  // FILE: the run's wire traffic as pcapng (docs/wireshark.md). Empty: none.
  std::filesystem::path pcap;
  bool several_seeds = false;  // the scenario runs with several seeds: runs are named by seed too
};

struct JobOutcome {
  // Nothing when the run could not happen at all (then `error` says why).
  std::optional<report::RunRecord> record;
  std::optional<report::RunSummary> summary;
  std::optional<scenario::RunFacts> facts;
  std::filesystem::path trace_directory;  // where the trace went; empty: not written
  // A configuration error, or a file that could not be written (the run itself is kept).
  std::string error;
};

// Why runs on `link` cannot go in parallel, or nothing: in process and over spawned ptys every
// run has its own emulator, while one device or bus serves one run at a time. The caller says
// what asked for parallel runs and what to do instead.
[[nodiscard]] std::optional<std::string> parallel_obstacle(const transport::LinkSpec& link);

[[nodiscard]] JobOutcome run_job(const scenario::Scenario& scenario, const JobOptions& options);

}  // namespace hil::bench::job
