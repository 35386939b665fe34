#pragma once
// What `hilbench run` prints: one progress line per finished run, a summary table at the end and
// the closing line, which CI and users grep for:
//   [ 3/41] PASS wheel_order/mecanum_forward  0.84 s
//   40 passed, 1 failed
#include <cstddef>
#include <optional>
#include <span>
#include <string>

#include "hil/bench/report/run_record.hpp"

namespace hil::bench::report {

// `index` counts from 1; it is right-aligned to the width of `total`. The time is wall time.
[[nodiscard]] std::string progress_line(std::size_t index, std::size_t total, const RunSummary& run);

// One row per run, columns aligned: result, run, steps passed/total, simulated s, wall s, and the
// first failure; every further failure of a run follows on its own indented line.
[[nodiscard]] std::string summary_table(std::span<const RunSummary> runs);

// The corruption audit summed over the audited runs, without a line end, e.g.
//   corruption audit, host to firmware, 9 runs with link faults: 3800 frames sent, 61 corrupted,
//   58 rejected, 95 lost, 0 accepted corrupted
// Nothing when no run was audited.
[[nodiscard]] std::optional<std::string> audit_totals_line(std::span<const RunSummary> runs);

// Exactly "N passed, N failed", without a line end; ", N inconclusive" follows when a run was.
[[nodiscard]] std::string closing_line(std::span<const RunSummary> runs);

}  // namespace hil::bench::report
