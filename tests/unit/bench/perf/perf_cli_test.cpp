// `hilbench perf --quick` as a user runs it: every part of the report is there, each threshold
// of issue 7 stands next to its figure, --json is one parseable document, and the exit code
// says whether the thresholds were met. The figures themselves are not checked here: --quick
// measures too briefly for that (the full `hilbench perf` is its own command, like the Google
// Benchmark), and this machine may be loaded.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include <nlohmann/json.hpp>

#include "../hilbench_cli.hpp"

namespace {

using hil::bench::test::CliRun;

// Stdout only: progress goes to stderr.
CliRun hilbench(const std::string& arguments) {
  return hil::bench::test::run_hilbench(arguments, "2>/dev/null");
}

// Two small directories keep the quick run to a few seconds.
const std::string kQuick = std::string("perf --quick --reference ") + HIL_SOURCE_DIR +
                           "/fixtures/perf --suite " + HIL_SOURCE_DIR + "/fixtures/perf";

TEST(HilbenchPerf, JsonHasEveryFigureWithTheIssueThresholds) {
  const CliRun run = hilbench(kQuick + " --json");
  ASSERT_TRUE(run.exit_code == 0 || run.exit_code == 1) << run.exit_code << "\n" << run.output;
  const nlohmann::json doc = nlohmann::json::parse(run.output);
  EXPECT_EQ(doc.at("format"), "hilbench-perf");
  std::set<std::string> sections;
  std::set<std::pair<std::string, double>> thresholds;
  std::size_t missed = 0;
  for (const auto& figure : doc.at("figures")) {
    sections.insert(figure.at("section").get<std::string>().substr(0, 12));
    if (figure.contains("threshold")) {
      const auto& t = figure.at("threshold");
      thresholds.insert({t.at("comparison").get<std::string>(), t.at("limit").get<double>()});
      missed += t.at("passed").get<bool>() ? 0U : 1U;
      if (!figure.at("value").is_null() && t.at("comparison") == ">=") {
        EXPECT_EQ(t.at("passed").get<bool>(), figure.at("value").get<double>() >= t.at("limit").get<double>());
      }
    }
  }
  for (const char* part : {"lockstep (in", "suite throug", "codec (encod", "link budget ", "command -> a",
                           "100 Hz contr", "cost growth:"}) {
    EXPECT_TRUE(sections.count(part)) << "no section starting '" << part << "'";
  }
  EXPECT_TRUE(thresholds.count({">=", 1000.0})) << "real-time factor threshold";
  EXPECT_TRUE(thresholds.count({">=", 10e6})) << "codec threshold";
  EXPECT_TRUE(thresholds.count({"<", 1.0})) << "round-trip threshold";
  EXPECT_TRUE(thresholds.count({"<", 2.0})) << "jitter threshold";
  EXPECT_EQ(doc.at("thresholds_missed").get<std::size_t>(), missed);
  EXPECT_EQ(run.exit_code, missed == 0 ? 0 : 1);
}

TEST(HilbenchPerf, TextShowsPassOrFailNextToEachThreshold) {
  const CliRun run = hilbench(kQuick);
  ASSERT_TRUE(run.exit_code == 0 || run.exit_code == 1) << run.output;
  for (const char* needle : {"mecanum_10s real-time factor", "differential_10s real-time factor",
                             "serial frames per CPU second", "CAN frames per CPU second",
                             "serial 115200 baud firmware->host", "CAN 500 kbit/s", "round trip median",
                             "period jitter p99"}) {
    const std::size_t at = run.output.find(needle);
    ASSERT_NE(at, std::string::npos) << needle << " missing from:\n" << run.output;
  }
  const std::size_t rtf = run.output.find("mecanum_10s real-time factor");
  const std::string line = run.output.substr(rtf, run.output.find('\n', rtf) - rtf);
  EXPECT_TRUE(line.find("PASS (>= 1000)") != std::string::npos || line.find("FAIL (>= 1000)") != std::string::npos)
      << line;
  EXPECT_NE(run.output.find(run.exit_code == 0 ? "all thresholds met" : "threshold(s) missed"), std::string::npos);
}

TEST(HilbenchPerf, HelpAndBadInput) {
  const CliRun help = hilbench("perf --help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.output.find("--json"), std::string::npos);
  EXPECT_NE(help.output.find("--quick"), std::string::npos);
  const CliRun missing = hilbench("perf --quick --reference /nonexistent/perf");
  EXPECT_EQ(missing.exit_code, 2);
}

}  // namespace
