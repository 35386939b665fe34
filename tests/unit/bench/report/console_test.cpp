#include "hil/bench/report/console.hpp"

#include <gtest/gtest.h>

#include <sstream>

namespace hil::bench::report {
namespace {

RunSummary run(std::string label, bool passed, double wall_s, std::vector<std::string> failures = {}) {
  RunSummary summary;
  summary.label = label;
  summary.scenario = label;
  summary.passed = passed;
  summary.wall_time_s = wall_s;
  summary.failures = std::move(failures);
  summary.simulated_us = 4'200'000;
  summary.steps = {{"drive_forward(cm=30)", "goal reached", 0, 2'000'000, true, {}, ""},
                   {"turn_left(degrees=90)", "timeout", 2'000'000, 4'200'000, passed, {}, ""}};
  return summary;
}

TEST(Console, ProgressLineHasTheDocumentedShape) {
  EXPECT_EQ(progress_line(3, 41, run("wheel_order/mecanum_forward", true, 0.8412)),
            "[ 3/41] PASS wheel_order/mecanum_forward  0.84 s");
  EXPECT_EQ(progress_line(12, 41, run("inversion/undeclared", false, 1.005)),
            "[12/41] FAIL inversion/undeclared  1.00 s");
  EXPECT_EQ(progress_line(7, 120, run("a", true, 12.0)), "[  7/120] PASS a  12.00 s");
}

TEST(Console, ClosingLineCountsPassedAndFailed) {
  std::vector<RunSummary> runs(40, run("x", true, 0.1));
  runs.push_back(run("y", false, 0.1));
  EXPECT_EQ(closing_line(runs), "40 passed, 1 failed");
  EXPECT_EQ(closing_line({}), "0 passed, 0 failed");
}

TEST(Console, AnInconclusiveRunIsNeitherPassedNorFailed) {
  RunSummary loaded = run("wheel_order/mecanum_forward", false, 0.84, {"final x is 27.1 cm"});
  loaded.inconclusive = "machine too loaded: 3 of 300 control ticks started more than 30 ms late";
  EXPECT_EQ(progress_line(2, 3, loaded), "[2/3] INCONCLUSIVE wheel_order/mecanum_forward  0.84 s");
  const std::vector<RunSummary> runs{run("a", true, 0.1), loaded, run("b", false, 0.1, {"x"})};
  EXPECT_EQ(closing_line(runs), "1 passed, 1 failed, 1 inconclusive");
  EXPECT_EQ(count_failed(runs), 1U);
  // The reason takes the failure column; what the expectations said follows, nothing dropped.
  const std::string table = summary_table(runs);
  EXPECT_NE(table.find("INCONCLUSIVE  wheel_order/mecanum_forward"), std::string::npos) << table;
  EXPECT_NE(table.find("machine too loaded: 3 of 300"), std::string::npos) << table;
  EXPECT_NE(table.find("final x is 27.1 cm"), std::string::npos) << table;
}

TEST(Console, AuditTotalsSumTheAuditedRunsOnly) {
  std::vector<RunSummary> runs(3, run("x", true, 0.1));
  EXPECT_FALSE(audit_totals_line(runs).has_value());
  runs[0].audit = trace::CorruptionAudit{340, 17, 18, 17, 0};
  runs[2].audit = trace::CorruptionAudit{360, 24, 24, 25, 1};
  EXPECT_EQ(audit_totals_line(runs),
            "corruption audit, host to firmware, 2 runs with link faults: 700 frames sent, "
            "41 corrupted, 42 rejected, 42 lost, 1 accepted corrupted");
}

TEST(Console, SummaryTableAlignsColumnsAndListsEveryFailure) {
  const std::vector<RunSummary> runs{
      run("wheel_order/mecanum_forward", true, 0.84),
      run("inversion/back_left_reversed", false, 1.5,
          {"back-left spins backwards", "final pose 0.31 m from the goal"})};
  const std::string table = summary_table(runs);
  std::istringstream lines(table);
  std::string heading, first, second, extra;
  std::getline(lines, heading);
  std::getline(lines, first);
  std::getline(lines, second);
  std::getline(lines, extra);
  EXPECT_EQ(heading.rfind("result  run", 0), 0U) << table;
  EXPECT_EQ(first.rfind("PASS    wheel_order/mecanum_forward", 0), 0U) << table;
  EXPECT_EQ(second.rfind("FAIL    inversion/back_left_reversed", 0), 0U) << table;
  EXPECT_NE(second.find("1/2"), std::string::npos) << table;
  EXPECT_NE(second.find("4.200"), std::string::npos) << table;
  EXPECT_NE(second.find("1.50"), std::string::npos) << table;
  const std::size_t column = heading.find("first failure");
  EXPECT_EQ(second.find("back-left spins backwards"), column) << table;
  EXPECT_EQ(extra.find("final pose 0.31 m from the goal"), column) << table;
  EXPECT_EQ(heading.find("wall_s") + 6, first.find("0.84") + 4) << "right-aligned numbers\n" << table;
}

}  // namespace
}  // namespace hil::bench::report
