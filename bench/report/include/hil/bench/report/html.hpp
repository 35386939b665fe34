#pragma once
// `--report DIR`: one self-contained HTML page per run (inline CSS and SVG, no scripts, no
// external resources, so it opens offline and can be attached to a CI job) and an index.html
// linking them. A run's page shows its facts, the failed expectations, the step results, the XY
// path (ground truth, odometry, plan) at equal axis scaling, wheel speeds, the commands on the
// wire and the BEMF readback over time with faults shaded and step boundaries marked, and the
// fault, link and firmware tables.
#include <filesystem>
#include <span>
#include <string>

#include "hil/bench/report/run_record.hpp"
#include "hil/bench/trace/result.hpp"

namespace hil::bench::report {

inline constexpr const char* kIndexPageName = "index.html";

[[nodiscard]] std::string render_run_page(const RunRecord& record);
[[nodiscard]] std::string render_index_page(std::span<const RunSummary> runs);

// Writes DIR/<run_page_path> and returns the run's summary, so the caller can drop the trace.
[[nodiscard]] trace::Result<RunSummary> write_run_page(const std::filesystem::path& report_dir,
                                                       const RunRecord& record);
[[nodiscard]] trace::Status write_index_page(const std::filesystem::path& report_dir,
                                             std::span<const RunSummary> runs);

}  // namespace hil::bench::report
