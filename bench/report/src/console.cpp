#include "hil/bench/report/console.hpp"

#include <algorithm>
#include <array>
#include <vector>

#include "hil/bench/trace/number_text.hpp"

namespace hil::bench::report {

namespace {

constexpr double kMicrosPerSecond = 1e6;
constexpr int kWallDecimals = 2;
constexpr int kSimulatedDecimals = 3;
constexpr std::size_t kColumns = 6;
constexpr std::size_t kGap = 2;

std::string pad_right(std::string text, std::size_t width) {
  text.append(width > text.size() ? width - text.size() : 0, ' ');
  return text;
}

std::string pad_left(const std::string& text, std::size_t width) {
  return std::string(width > text.size() ? width - text.size() : 0, ' ') + text;
}

std::string steps_cell(const RunSummary& run) {
  return std::to_string(count_passed_steps(run)) + "/" + std::to_string(run.steps.size());
}

std::array<std::string, kColumns> row_cells(const RunSummary& run) {
  return {result_word(run),
          run.label,
          steps_cell(run),
          trace::format_fixed(static_cast<double>(run.simulated_us) / kMicrosPerSecond,
                              kSimulatedDecimals),
          trace::format_fixed(run.wall_time_s, kWallDecimals),
          first_reason(run)};
}

std::string format_row(const std::array<std::string, kColumns>& cells,
                       const std::array<std::size_t, kColumns>& widths) {
  std::string line;
  for (std::size_t i = 0; i + 1 < kColumns; ++i) {
    // Numbers right-aligned so their decimals line up; text left-aligned.
    line += (i >= 2 ? pad_left(cells.at(i), widths.at(i)) : pad_right(cells.at(i), widths.at(i)));
    line += std::string(kGap, ' ');
  }
  line += cells.back();
  while (!line.empty() && line.back() == ' ') {
    line.pop_back();
  }
  return line;
}

}  // namespace

std::string progress_line(std::size_t index, std::size_t total, const RunSummary& run) {
  const std::size_t width = std::to_string(total).size();
  std::string line = "[";
  line += pad_left(std::to_string(index), width);
  line += "/" + std::to_string(total) + "] ";
  line += result_word(run);
  line += " " + run.label + "  ";
  line += trace::format_fixed(run.wall_time_s, kWallDecimals) + " s";
  return line;
}

std::string summary_table(std::span<const RunSummary> runs) {
  const std::array<std::string, kColumns> heading{"result", "run",    "steps",
                                                  "sim_s",  "wall_s", "first failure"};
  std::vector<std::array<std::string, kColumns>> rows;
  rows.reserve(runs.size());
  std::array<std::size_t, kColumns> widths{};
  for (std::size_t i = 0; i < kColumns; ++i) {
    widths.at(i) = heading.at(i).size();
  }
  for (const RunSummary& run : runs) {
    rows.push_back(row_cells(run));
    for (std::size_t i = 0; i < kColumns; ++i) {
      widths.at(i) = std::max(widths.at(i), rows.back().at(i).size());
    }
  }
  std::size_t failure_column = 0;
  for (std::size_t i = 0; i + 1 < kColumns; ++i) {
    failure_column += widths.at(i) + kGap;
  }
  const std::string indent(failure_column, ' ');
  std::string table = format_row(heading, widths) + "\n";
  for (std::size_t r = 0; r < rows.size(); ++r) {
    table += format_row(rows[r], widths) + "\n";
    // An inconclusive run's reason took the column: its failures follow, none left out.
    for (std::size_t f = runs[r].inconclusive.empty() ? 1 : 0; f < runs[r].failures.size(); ++f) {
      table += indent + runs[r].failures[f] + "\n";
    }
  }
  return table;
}

std::optional<std::string> audit_totals_line(std::span<const RunSummary> runs) {
  trace::CorruptionAudit total;
  std::size_t audited = 0;
  for (const RunSummary& run : runs) {
    if (!run.audit) continue;
    ++audited;
    for (const trace::CorruptionAuditField& field : trace::corruption_audit_fields()) {
      total.*field.member += *run.audit.*field.member;
    }
  }
  if (audited == 0) return std::nullopt;
  std::string line = "corruption audit, host to firmware, " + std::to_string(audited) +
                     (audited == 1 ? " run" : " runs") + " with link faults:";
  const char* separator = " ";
  for (const trace::CorruptionAuditField& field : trace::corruption_audit_fields()) {
    line += separator + std::to_string(total.*field.member) + " " + field.words;
    separator = ", ";
  }
  return line;
}

std::string closing_line(std::span<const RunSummary> runs) {
  const std::size_t inconclusive = count_inconclusive(runs);
  return std::to_string(count_passed(runs)) + " passed, " + std::to_string(count_failed(runs)) +
         " failed" + (inconclusive > 0 ? ", " + std::to_string(inconclusive) + " inconclusive" : "");
}

}  // namespace hil::bench::report
