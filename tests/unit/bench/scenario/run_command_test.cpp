// `hilbench run` as a user calls it: exit codes, the progress and closing lines, sharding,
// parallel runs and trace files.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "command.hpp"
#include "run_command.hpp"
#include "scenario_text.hpp"

namespace hil::bench::app {
namespace {

namespace fs = std::filesystem;
namespace test = hil::bench::scenario::test;
using ::testing::EndsWith;
using ::testing::Not;
using ::testing::HasSubstr;

struct Outcome {
  int exit_code = -1;
  std::string out;
  std::string err;
};

Outcome run(std::vector<std::string> args) {
  CLI::App cli{"hilbench"};
  int exit_code = kExitOk;
  add_run_command(cli, exit_code);
  args.insert(args.begin(), {"hilbench", "run"});
  std::vector<const char*> argv;
  for (const std::string& a : args) argv.push_back(a.c_str());
  testing::internal::CaptureStdout();
  testing::internal::CaptureStderr();
  try {
    cli.parse(static_cast<int>(argv.size()), argv.data());
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "hilbench: %s\n", e.what());  // as main() reports it
    exit_code = kExitBadInput;
  }
  Outcome outcome;
  outcome.out = testing::internal::GetCapturedStdout();
  outcome.err = testing::internal::GetCapturedStderr();
  outcome.exit_code = exit_code;
  return outcome;
}

TEST(RunCommand, PassingSuiteExitsZeroWithProgressAndClosingLine) {
  const Outcome o = run({test::fixture_dir() + "/wheel_order", "--shard", "1/5", "-j", "2"});
  EXPECT_EQ(o.exit_code, kExitOk) << o.out << o.err;
  EXPECT_THAT(o.out, HasSubstr("PASS "));
  // The closing line comes last; every run of the shard passed.
  EXPECT_THAT(o.out, EndsWith(" passed, 0 failed\n"));
  EXPECT_THAT(o.out, Not(HasSubstr("\n0 passed")));
}

TEST(RunCommand, FailingScenarioExitsOne) {
  const fs::path dir = fs::path(HIL_BINARY_DIR) / "scenario_cli_test_fail";
  fs::create_directories(dir);
  // Absolute paths, since the file lives outside the fixtures; 20 cm cannot take under 0.5 s.
  std::ofstream(dir / "wrong.yaml") << test::replaced_all(test::kValidMecanum, "../../",
                                                          test::fixture_dir() + "/../")
                                    << "expect:\n  duration: {max: 0.5 s}\n";
  const Outcome o = run({(dir / "wrong.yaml").string()});
  EXPECT_EQ(o.exit_code, kExitFailures) << o.out << o.err;
  EXPECT_THAT(o.out, HasSubstr("mission duration was"));
  EXPECT_THAT(o.out, HasSubstr("0 passed, 1 failed"));
}

TEST(RunCommand, BadScenarioFileExitsTwoWithFileLine) {
  const fs::path dir = fs::path(HIL_BINARY_DIR) / "scenario_cli_test_bad";
  fs::create_directories(dir);
  std::ofstream(dir / "bad.yaml") << "format: 1\nrobt: x\n";
  const Outcome o = run({(dir / "bad.yaml").string()});
  EXPECT_EQ(o.exit_code, kExitBadInput);
  EXPECT_THAT(o.err, HasSubstr("bad.yaml:"));
}

TEST(RunCommand, UsageErrorsExitTwo) {
  EXPECT_EQ(run({"/nonexistent"}).exit_code, kExitBadInput);
  EXPECT_EQ(run({test::fixture_dir(), "--shard", "4/3"}).exit_code, kExitBadInput);
  const std::string scenario = test::fixture_dir() + "/wheel_order/mecanum_forward.yaml";
  const Outcome bogus = run({scenario, "--link", "bogus:x"});
  EXPECT_EQ(bogus.exit_code, kExitBadInput);
  EXPECT_THAT(bogus.err, HasSubstr("unknown link kind 'bogus'"));
  // Every spawned hilemu is node 1 on the one bus: parallel CAN runs would drive each other.
  const Outcome can = run({scenario, "--link", "can:vcan0", "-j", "2"});
  EXPECT_EQ(can.exit_code, kExitBadInput);
  EXPECT_THAT(can.err, HasSubstr("use -j 1"));
}

TEST(RunCommand, SameSeedWritesIdenticalTraceFilesAlsoInParallel) {
  const fs::path base = fs::path(HIL_BINARY_DIR) / "scenario_cli_test_trace";
  fs::remove_all(base);
  const std::string scenario = test::fixture_dir() + "/wheel_order/mecanum_turn_left.yaml";
  const std::string other = test::fixture_dir() + "/wheel_order/mecanum_strafe_left.yaml";
  ASSERT_EQ(run({scenario, other, "--trace", (base / "a").string()}).exit_code, kExitOk);
  ASSERT_EQ(run({scenario, other, "-j", "2", "--trace", (base / "b").string()}).exit_code, kExitOk);
  for (const char* run_dir : {"mecanum_turn_left", "mecanum_strafe_left"}) {
    std::ifstream a(base / "a" / run_dir / "manifest.json");
    std::ifstream b(base / "b" / run_dir / "manifest.json");
    std::stringstream ta, tb;
    ta << a.rdbuf();
    tb << b.rdbuf();
    EXPECT_FALSE(ta.str().empty()) << run_dir;
    EXPECT_EQ(ta.str(), tb.str()) << run_dir;
  }
}

TEST(RunCommand, SeveralSeedsRunEachScenarioPerSeedAndWriteJunit) {
  const fs::path junit = fs::path(HIL_BINARY_DIR) / "scenario_cli_test_junit.xml";
  const Outcome o = run({test::fixture_dir() + "/wheel_order/mecanum_forward.yaml", "--seed", "3",
                         "--seeds", "2", "--junit", junit.string()});
  EXPECT_EQ(o.exit_code, kExitOk) << o.out << o.err;
  EXPECT_THAT(o.out, HasSubstr("2 passed, 0 failed"));
  std::ifstream in(junit);
  std::stringstream xml;
  xml << in.rdbuf();
  EXPECT_THAT(xml.str(), HasSubstr("<testsuite"));
  EXPECT_THAT(xml.str(), HasSubstr("seed"));
}

}  // namespace
}  // namespace hil::bench::app
