// `hilbench frame ...` as a user runs it, and the checks every subcommand's numbers go through:
// exit codes, output and error messages.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "hilbench_cli.hpp"

namespace {

using hil::bench::test::CliRun;

CliRun hilbench(const std::string& arguments) { return hil::bench::test::run_hilbench(arguments); }

bool contains(const std::string& haystack, const std::string& needle) {
  return haystack.find(needle) != std::string::npos;
}

TEST(HilbenchCli, HelpListsEveryFrameSubcommand) {
  const CliRun run = hilbench("frame --help");
  EXPECT_EQ(run.exit_code, 0);
  for (const char* sub : {"encode", "decode", "verify", "budget"}) {
    EXPECT_TRUE(contains(run.output, sub)) << sub << " missing from:\n" << run.output;
  }
  const CliRun budget = hilbench("frame budget --help");
  EXPECT_EQ(budget.exit_code, 0);
  EXPECT_TRUE(contains(budget.output, "--baud"));
  EXPECT_TRUE(contains(budget.output, "--can-bitrate"));
}

TEST(HilbenchCli, EncodeThenDecodeGivesTheMessageBack) {
  const CliRun encoded = hilbench("frame encode MotorPwm motor=1 duty_counts=-250 --sequence 7 --counter 9");
  ASSERT_EQ(encoded.exit_code, 0) << encoded.output;
  EXPECT_TRUE(contains(encoded.output, "candump: (0.000000) can0 091#0106FF09")) << encoded.output;
  const std::size_t at = encoded.output.find("serial:  ");
  ASSERT_NE(at, std::string::npos);
  const std::string hex = encoded.output.substr(at + 9, encoded.output.find('\n', at) - at - 9);
  const CliRun decoded = hilbench("frame decode " + hex);
  ASSERT_EQ(decoded.exit_code, 0) << decoded.output;
  EXPECT_TRUE(contains(decoded.output, "sequence 7")) << decoded.output;
  EXPECT_TRUE(contains(decoded.output, "-250 counts")) << decoded.output;
  const CliRun from_can = hilbench("frame decode '(1.500000) vcan0 091#0106FF09'");
  ASSERT_EQ(from_can.exit_code, 0) << from_can.output;
  EXPECT_TRUE(contains(from_can.output, "rolling counter 9"));
  EXPECT_TRUE(contains(from_can.output, "-250 counts"));
}

TEST(HilbenchCli, DecodeShowsUnitsOfRealFields) {
  const CliRun encoded = hilbench("frame encode Battery voltage_v=7.42");
  ASSERT_EQ(encoded.exit_code, 0) << encoded.output;
  EXPECT_TRUE(contains(encoded.output, "7.420 V")) << encoded.output;
}

TEST(HilbenchCli, BadInputExitsTwoWithAMessage) {
  const CliRun out_of_range = hilbench("frame encode MotorPwm motor=1 duty_counts=400");
  EXPECT_EQ(out_of_range.exit_code, 2);
  EXPECT_TRUE(contains(out_of_range.output, "OutOfRange")) << out_of_range.output;
  EXPECT_TRUE(contains(out_of_range.output, "duty_counts=<-399..399")) << out_of_range.output;
  const CliRun unknown = hilbench("frame encode Warp speed=9");
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_TRUE(contains(unknown.output, "known messages")) << unknown.output;
  const CliRun missing = hilbench("frame encode MotorPwm motor=1");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_TRUE(contains(missing.output, "duty_counts missing")) << missing.output;
  const CliRun corrupt = hilbench("frame decode 02010a09030106ffbc3b9a2e00");
  EXPECT_EQ(corrupt.exit_code, 2);
  EXPECT_TRUE(contains(corrupt.output, "BadCrc")) << corrupt.output;
  const CliRun not_hex = hilbench("frame decode xyz");
  EXPECT_EQ(not_hex.exit_code, 2);
  const CliRun bad_can = hilbench("frame decode 'FFFF#00'");
  EXPECT_EQ(bad_can.exit_code, 2);
  EXPECT_TRUE(contains(bad_can.output, "11-bit")) << bad_can.output;
  EXPECT_EQ(hilbench("frame").exit_code, 2);
  EXPECT_EQ(hilbench("frame budget --baud banana").exit_code, 2);
}

TEST(HilbenchCli, VerifyReportsEveryVectorAndTheClosingCount) {
  const CliRun run = hilbench(std::string("frame verify ") + HIL_SOURCE_DIR + "/fixtures/protocol");
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_TRUE(contains(run.output, "PASS MotorTelemetry.max"));
  const std::size_t last_line = run.output.rfind('\n', run.output.size() - 2);
  const std::string closing = run.output.substr(last_line + 1);
  EXPECT_TRUE(closing.find(" passed, 0 failed\n") != std::string::npos) << closing;
  EXPECT_EQ(hilbench("frame verify /nonexistent").exit_code, 2);
}

TEST(HilbenchCli, VerifyFailsWithExitOneOnABrokenVector) {
  const std::string dir = std::string(HIL_BINARY_DIR) + "/hilbench_cli_broken_vectors";
  ASSERT_EQ(std::system(("mkdir -p " + dir).c_str()), 0);
  FILE* file = std::fopen((dir + "/broken.vec").c_str(), "w");
  ASSERT_NE(file, nullptr);
  std::fputs("[Battery.wrong]\nlogical = Battery voltage_v=7.420\nsequence = 0\n"
             "serial = 0201033333020cfc1dd3d700\nnode = 1\ncounter = 0\ncandump = (0.000000) can0 331#FC1C00\n",
             file);
  std::fclose(file);
  const CliRun run = hilbench("frame verify " + dir);
  EXPECT_EQ(run.exit_code, 1) << run.output;
  EXPECT_TRUE(contains(run.output, "FAIL " + dir + "/broken.vec:1")) << run.output;
  EXPECT_TRUE(contains(run.output, "0 passed, 1 failed")) << run.output;
}

TEST(HilbenchCli, BudgetShowsTheDefaultRatesFitHalfOfOneMegabit) {
  const CliRun run = hilbench("frame budget");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_TRUE(contains(run.output, "serial 1000000 baud")) << run.output;
  EXPECT_TRUE(contains(run.output, "serial  115200 baud")) << run.output;
  EXPECT_TRUE(contains(run.output, "needs ")) << "115200 baud cannot carry the defaults:\n" << run.output;
  const std::size_t can_line = run.output.find("CAN    1000000");
  ASSERT_NE(can_line, std::string::npos);
  EXPECT_TRUE(contains(run.output.substr(can_line), "within 50 %"));
  const std::size_t fast = run.output.find("serial 1000000 baud");
  const std::string fast_line = run.output.substr(fast, run.output.find('\n', fast) - fast);
  EXPECT_EQ(fast_line.find("OVER"), std::string::npos) << fast_line;
}

// A negative seed once ran as 2^64 - 3; now nothing runs and the range is named.
TEST(HilbenchCli, ANegativeSeedIsRefusedWithItsRangeBeforeAnythingRuns) {
  const CliRun run = hilbench(std::string("run ") + HIL_SOURCE_DIR +
                              "/fixtures/scenarios --seed -3");
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_TRUE(contains(run.output, "--seed: '-3' is out of range: give a whole number in "
                                   "0..18446744073709551615"))
      << run.output;
  EXPECT_FALSE(contains(run.output, "passed")) << "a scenario ran:\n" << run.output;
}

TEST(HilbenchCli, SeedsThatWouldRunPastTheLastSeedAreRefused) {
  const CliRun run = hilbench(std::string("run ") + HIL_SOURCE_DIR +
                              "/fixtures/scenarios --seed 18446744073709551615 --seeds 2");
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_TRUE(contains(run.output, "would run seeds past 18446744073709551615")) << run.output;
}

TEST(HilbenchCli, ARetiredFlagNamesItsNewName) {
  const CliRun run = hilbench("frame encode MotorPwm motor=1 duty_counts=3 --interface vcan1");
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_TRUE(contains(run.output, "--interface is now --can-interface")) << run.output;
  const CliRun renamed = hilbench("frame encode MotorPwm motor=1 duty_counts=3 --can-interface vcan1");
  ASSERT_EQ(renamed.exit_code, 0) << renamed.output;
  EXPECT_TRUE(contains(renamed.output, "candump: (0.000000) vcan1 091#")) << renamed.output;
}

}  // namespace
