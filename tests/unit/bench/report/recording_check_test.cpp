// The scenario key `compare`: its loader, and runs checked against a recording with two-sided
// bands, as failed expectations naming the signal, the time and the excess.
#include "hil/bench/scenario/recording_check.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "hil/bench/trace/candump_codec.hpp"
#include "hil/bench/trace/fixture_recording.hpp"
#include "recording_fixture.hpp"
#include "temp_dir.hpp"

namespace hil::bench::trace {
namespace {

using ::testing::HasSubstr;

// Bands a hundred times below what a second seed changes (see fixtures/recordings/README.md):
// in process the same seed reproduces the trace bit for bit.
constexpr const char* kCompare =
    "compare:\n"
    "  recording: rec\n"
    "  bands: {truth_x: 0.1 mm, truth_y: 0.1 mm, truth_heading: 0.01 deg, wheel_speed: "
    "0.01 rad/s,\n"
    "          port_target: 0.5 counts}\n";

std::string load_error(const std::filesystem::path& file) {
  try {
    (void)scenario::load_scenario_file(file.string(), "t");
  } catch (const scenario::ScenarioFileError& e) {
    return e.what();
  }
  return "";
}

TEST(CompareKey, LoadsBandsInSiUnitsAndThePathRelativeToTheScenario) {
  test::TempDir dir("compare-load");
  const auto file = test::write_mecanum_forward(
      dir.path() / "s.yaml",
      "compare:\n  recording: ../elsewhere/rec\n  time_shift: 20 ms\n"
      "  bands: {truth_x: 1 mm, truth_heading: 0.5 deg, wheel_speed: 0.05 rad/s}\n");
  const scenario::Scenario loaded = scenario::load_scenario_file(file.string(), "t").scenario;
  ASSERT_TRUE(loaded.expect.compare);
  const scenario::RecordingComparison& compare = *loaded.expect.compare;
  EXPECT_EQ(compare.recording, "../elsewhere/rec");
  EXPECT_EQ(compare.recording_path, (dir.path().parent_path() / "elsewhere" / "rec").string());
  EXPECT_EQ(compare.time_shift_us, 20'000U);
  ASSERT_EQ(compare.bands.size(), 3U);
  EXPECT_EQ(compare.bands[0].field, SampleField::kTruthX);
  EXPECT_DOUBLE_EQ(compare.bands[0].tolerance, 0.001);
  EXPECT_EQ(compare.bands[1].field, SampleField::kTruthHeading);
  EXPECT_NEAR(compare.bands[1].tolerance, 0.5 * 3.14159265358979 / 180.0, 1e-12);
  EXPECT_EQ(compare.bands[2].field, SampleField::kWheelSpeed);
  EXPECT_DOUBLE_EQ(compare.bands[2].tolerance, 0.05);
}

TEST(CompareKey, AScenarioWithoutItComparesNothing) {
  test::TempDir dir("compare-none");
  const auto file = test::write_mecanum_forward(dir.path() / "s.yaml", "");
  EXPECT_FALSE(scenario::load_scenario_file(file.string(), "t").scenario.expect.compare);
}

TEST(CompareKey, MistakesAreErrorsWithFileAndLine) {
  test::TempDir dir("compare-errors");
  const auto error_of = [&](const std::string& compare) {
    return load_error(test::write_mecanum_forward(dir.path() / "s.yaml", compare));
  };
  EXPECT_THAT(error_of("compare: {recording: rec}\n"),
              HasSubstr("s.yaml:9:10: compare.bands: give at least one band"));
  EXPECT_THAT(error_of("compare: {bands: {truth_x: 1 mm}}\n"),
              HasSubstr(":9:10: missing required key 'compare.recording'"));
  EXPECT_THAT(error_of("compare: {recording: rec, bands: {truth_x: 1}}\n"),
              HasSubstr("has no unit"));
  EXPECT_THAT(error_of("compare: {recording: rec, bands: {truth_z: 1 mm}}\n"),
              HasSubstr("unknown key 'compare.bands.truth_z'"));
  EXPECT_THAT(error_of("compare: {recording: rec, bands: {wheel_speed: -1 rad/s}}\n"),
              HasSubstr("out of range"));
}

// A recording of the mecanum drive at seed 1 and a scenario comparing against it.
class CompareRun : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto source = test::write_mecanum_forward(dir_.path() / "source.yaml", "");
    const Trace recorded =
        test::run_trace(scenario::load_scenario_file(source.string(), "s").scenario);
    ASSERT_TRUE(recorded.verdict.passed);
    ASSERT_TRUE(write_fixture_recording(dir_.path() / "rec", recorded, trace::candump_codec(),
                                        RecordingProvenance{}, false)
                    .ok());
  }
  scenario::Scenario comparing(
      const std::string& plant = test::source_path("fixtures/plants/mecanum.yaml")) {
    const auto file = test::write_mecanum_forward(dir_.path() / "s.yaml", kCompare, plant);
    return scenario::load_scenario_file(file.string(), "s").scenario;
  }
  test::TempDir dir_{"compare-run"};
};

TEST_F(CompareRun, TheSameSeedStaysInsideEveryBand) {
  const Trace run = test::run_trace(comparing());
  EXPECT_TRUE(run.verdict.passed) << ::testing::PrintToString(run.verdict.failures);
}

TEST_F(CompareRun, ADifferentSeedLeavesABandAndSaysWhichWhenAndByHowMuch) {
  const Trace run = test::run_trace(comparing(), 2);
  ASSERT_FALSE(run.verdict.passed);
  ASSERT_GE(run.verdict.failures.size(), 2U);
  EXPECT_EQ(run.verdict.failures[0],
            "compare with rec: the recording was made with seed 1 and this run uses seed 2; a "
            "recording holds one seed's run, so compare it under that seed");
  EXPECT_THAT(
      run.verdict.failures[1],
      ::testing::MatchesRegex("compare with rec: at t=[0-9.]+ s [a-z0-9_]+ = .* is (above|below) "
                              "the band \\[.*\\] of the recording \\(by .*\\)"));
}

TEST_F(CompareRun, AChangedWheelRadiusLeavesTheTruthBands) {
  const Trace run = test::run_trace(
      comparing(test::write_larger_wheel_plant(dir_.path() / "plant.yaml").string()));
  ASSERT_FALSE(run.verdict.passed);
  std::string all;
  for (const std::string& failure : run.verdict.failures) all += failure + "\n";
  EXPECT_THAT(all, HasSubstr("truth_x_m = ")) << all;
  EXPECT_THAT(all, HasSubstr("wheel_front_left_speed_rad_s = ")) << all;
}

TEST_F(CompareRun, AMissingRecordingFailsWithTheCommandThatRecordsIt) {
  std::filesystem::remove_all(dir_.path() / "rec");
  const Trace run = test::run_trace(comparing());
  ASSERT_EQ(run.verdict.failures.size(), 1U);
  EXPECT_THAT(run.verdict.failures[0], HasSubstr("compare with rec: the recording cannot be read"));
  EXPECT_THAT(run.verdict.failures[0], HasSubstr("hilbench record "));
}

TEST(BandFailures, EachSignalThatLeftItsBandIsOneFailureAndTheDurationOnlyOnce) {
  Trace recording;
  recording.header.sample_period_us = 10'000;
  recording.header.wheel_names = {"left", "right"};
  for (std::uint64_t i = 0; i <= 10; ++i) {
    Sample sample;
    sample.time_us = i * 10'000;
    sample.wheel_speed_rad_s = {1.0, 2.0};
    recording.samples.push_back(sample);
  }
  Trace run = recording;
  run.samples.resize(5);  // ends 60 ms early: beyond one sample period
  run.samples[2].wheel_speed_rad_s = {1.5, 2.0};
  run.samples[3].truth_world.x_m = -0.2;
  const ComparisonSpec spec{
      {{"truth_x_m", 0.1}, {"wheel_left_speed_rad_s", 0.1}, {"wheel_right_speed_rad_s", 0.1}}, 0};
  const std::vector<std::string> failures = scenario::band_failures(run, recording, spec);
  ASSERT_EQ(failures.size(), 3U) << ::testing::PrintToString(failures);
  EXPECT_THAT(failures[0],
              HasSubstr("at t=0.030000 s truth_x_m = -0.2 is below the band [-0.1, 0.1]"));
  EXPECT_THAT(failures[0], HasSubstr("(by 0.1)"));
  EXPECT_THAT(failures[1], HasSubstr("at t=0.020000 s wheel_left_speed_rad_s = 1.5 is above"));
  EXPECT_THAT(failures[2], HasSubstr("duration_s"));
}

}  // namespace
}  // namespace hil::bench::trace
