// `hilbench record` and `hilbench replay` as a user runs them: exit codes 0/1/2, what they write
// and what they print.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "../hilbench_cli.hpp"
#include "recording_fixture.hpp"
#include "temp_dir.hpp"

namespace hil::bench::test {
namespace {

using ::testing::HasSubstr;

CliRun hilbench(const std::string& arguments) { return run_hilbench(arguments); }

std::string file_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

TEST(RecordCli, HelpNamesEveryOption) {
  const CliRun run = hilbench("record --help");
  EXPECT_EQ(run.exit_code, 0);
  for (const char* option : {"--out", "--seed", "--force", "--allow-failing", "--pcap", "Exit 0"}) {
    EXPECT_THAT(run.output, HasSubstr(option));
  }
}

TEST(ReplayCli, HelpNamesEveryOption) {
  const CliRun run = hilbench("replay --help");
  EXPECT_EQ(run.exit_code, 0);
  for (const char* option : {"--plant", "--seed", "--band", "--trace", "Exit 0"}) {
    EXPECT_THAT(run.output, HasSubstr(option));
  }
}

TEST(RecordCli, WritesARecordingAndRefusesToOverwriteItWithoutForce) {
  TempDir dir("record-cli");
  const auto scenario = write_mecanum_forward(dir.path() / "s.yaml", "");
  const std::string out = (dir.path() / "rec").string();
  const CliRun first = hilbench("record " + scenario.string() + " --out " + out + " --seed 3");
  ASSERT_EQ(first.exit_code, 0) << first.output;
  EXPECT_THAT(first.output, HasSubstr("recorded s (seed 3, passed) into " + out));
  const std::string provenance = file_text(dir.path() / "rec" / "recording.json");
  EXPECT_THAT(provenance, HasSubstr(R"("scenario_file": "../s.yaml")"));
  EXPECT_THAT(provenance, HasSubstr(R"("seed": 3)"));
  EXPECT_THAT(provenance, HasSubstr("--seed 3 --force"));

  const CliRun again = hilbench("record " + scenario.string() + " --out " + out);
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_THAT(again.output, HasSubstr("pass --force"));
  EXPECT_EQ(hilbench("record " + scenario.string() + " --out " + out + " --force").exit_code, 0);
}

TEST(RecordCli, RefusesAFailingRunUnlessAllowed) {
  TempDir dir("record-cli-failing");
  const auto scenario = write_mecanum_forward(
      dir.path() / "s.yaml",
      "expect:\n  final_pose: {x: 50 cm, y: 0 cm, heading: 0 deg, position_tolerance: 1 cm, "
      "heading_tolerance: 1 deg}\n");
  const std::string out = (dir.path() / "rec").string();
  const CliRun refused = hilbench("record " + scenario.string() + " --out " + out);
  EXPECT_EQ(refused.exit_code, 1);
  EXPECT_THAT(refused.output, HasSubstr("final position"));
  EXPECT_THAT(refused.output, HasSubstr("nothing was recorded"));
  EXPECT_FALSE(std::filesystem::exists(out));
  const CliRun allowed =
      hilbench("record " + scenario.string() + " --out " + out + " --allow-failing");
  EXPECT_EQ(allowed.exit_code, 0) << allowed.output;
  EXPECT_THAT(allowed.output, HasSubstr("FAILED, recorded with --allow-failing"));
}

TEST(RecordCli, ABadScenarioIsExit2) {
  TempDir dir("record-cli-bad");
  const CliRun run = hilbench("record " + (dir.path() / "missing.yaml").string() + " --out " +
                              (dir.path() / "rec").string());
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_THAT(run.output, HasSubstr("missing.yaml"));
}

class ReplayCliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto scenario = write_mecanum_forward(dir_.path() / "s.yaml", "");
    const CliRun recorded = hilbench("record " + scenario.string() + " --out " + recording_);
    ASSERT_EQ(recorded.exit_code, 0) << recorded.output;
  }
  TempDir dir_{"replay-cli"};
  std::string recording_ = (dir_.path() / "rec").string();
};

TEST_F(ReplayCliTest, TheSamePlantStaysInsideItsBandsAndWritesItsTrace) {
  const auto trace_dir = dir_.path() / "replay-trace";
  const CliRun run =
      hilbench("replay " + recording_ + " --band truth_x_m=0.0001 --band truth_y_m=0.0001" +
               " --trace " + trace_dir.string());
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_THAT(run.output, HasSubstr("0.00 cm apart"));
  EXPECT_THAT(run.output, HasSubstr("wheel_front_left_speed_rad_s"));
  EXPECT_THAT(run.output, HasSubstr("2 bands checked, 0 left their band"));
  EXPECT_THAT(file_text(trace_dir / "samples.csv"), HasSubstr("t_s,truth_x_m"));
  EXPECT_THAT(file_text(trace_dir / "wire.log"), HasSubstr(" H>F "));
}

// The golden recordings stay replayable: their own plant, firmware and seed inside the bands of
// their scenarios' compare keys (fixtures/recordings/README.md).
TEST(ReplayCli, TheBundledRecordingsReplayInsideTheirBands) {
  for (const char* name : {"differential_turn_left", "mecanum_strafe_right", "mecanum_until_bumper",
                           "mecanum_wheels_blocked", "mecanum_forward_can"}) {
    const CliRun run =
        hilbench("replay " + source_path(std::string("fixtures/recordings/") + name));
    EXPECT_EQ(run.exit_code, 0) << name << ":\n" << run.output;
    EXPECT_THAT(run.output, HasSubstr(", 0 left their band")) << name;
  }
}

TEST_F(ReplayCliTest, AChangedPlantLeavesItsBandsWithExit1) {
  const CliRun run = hilbench("replay " + recording_ + " --plant " +
                              write_larger_wheel_plant(dir_.path() / "plant.yaml").string() +
                              " --band truth_x_m=0.001");
  EXPECT_EQ(run.exit_code, 1) << run.output;
  EXPECT_THAT(run.output, HasSubstr("FAIL at t="));
  EXPECT_THAT(run.output, HasSubstr("truth_x_m = "));
}

TEST_F(ReplayCliTest, MistakesAreExit2WithWhatToDo) {
  const CliRun no_bands = hilbench("replay " + recording_);
  EXPECT_EQ(no_bands.exit_code, 2);
  EXPECT_THAT(no_bands.output, HasSubstr("--band truth_x_m=0.001"));
  const CliRun bad_column = hilbench("replay " + recording_ + " --band port0_target=1");
  EXPECT_EQ(bad_column.exit_code, 2);
  EXPECT_THAT(bad_column.output, HasSubstr("use one of truth_x_m"));
  const CliRun missing =
      hilbench("replay " + (dir_.path() / "nothing").string() + " --band truth_x_m=1");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_THAT(missing.output, HasSubstr("recording.json"));
}

}  // namespace
}  // namespace hil::bench::test
