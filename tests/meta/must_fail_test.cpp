// The meta-test of the fixture library: the bench must fail every mis-wired robot of
// fixtures/must_fail/ and say why in words a user can act on, and it must pass the correctly
// declared robots of fixtures/must_fail/controls/. The expected explanations are the table
// below (docs/scenario-file.md, "Must-fail fixtures"); a fixture without an entry fails the test.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "hil/bench/scenario/runner.hpp"
#include "hil/bench/scenario/scenario_file.hpp"

namespace hil::bench::scenario {
namespace {

namespace fs = std::filesystem;
using ::testing::AllOfArray;
using ::testing::Contains;
using ::testing::HasSubstr;
using ::testing::Matcher;

const std::string kMustFailDir = std::string(HIL_SOURCE_DIR) + "/fixtures/must_fail";

// Every must-fail run is repeated over these seeds: the seed drives sensor noise and per-port
// spreads, and the bench must not pass a mis-wired robot on a lucky draw. Eight runs of a few
// simulated seconds each take well under a second of wall time in process.
constexpr std::uint64_t kFirstSeed = 1;
constexpr std::uint64_t kSeeds = 8;

struct MustFail {
  const char* file;                      // below fixtures/must_fail/
  std::vector<std::string> explanation;  // each must appear in one failure sentence
};

void PrintTo(const MustFail& entry, std::ostream* out) { *out << entry.file; }

// The percentages of the geometry findings move by a point between seeds (noise in the IMU and
// the settle), so the table names the key and the direction, not the number.
const std::vector<MustFail>& must_fail_table() {
  static const std::vector<MustFail> table = {
      {"mecanum_right_swapped_strafe_right.yaml",
       {"front-right and back-right look swapped", "check the wiring or the robot file's motor ports"}},
      {"mecanum_back_left_reversed_forward.yaml",
       {"back-left turned backward while port 2 was commanded positive", "that motor runs reversed"}},
      {"mecanum_wheel_radius_forward.yaml",
       {"by ground truth for", "the robot file's wheel_radius (37.5 mm) looks", "% too large"}},
      {"mecanum_wheel_radius_there_and_back.yaml",
       {"by ground truth for", "the robot file's wheel_radius (37.5 mm) looks", "% too large"}},
      {"mecanum_wheelbase_turn_left.yaml",
       {"the IMU", "the robot file's wheelbase + track_width (340.0 mm) looks", "% too small"}},
      {"differential_swapped_turn_left.yaml",
       {"left and right look swapped", "check the wiring or the robot file's motor ports"}},
      {"differential_right_reversed_forward.yaml",
       {"right turned backward while port 1 was commanded positive", "that motor runs reversed"}},
      {"differential_wheel_radius_forward.yaml",
       {"by ground truth for", "the robot file's wheel_radius (37.5 mm) looks", "% too small"}},
      {"differential_track_width_turn_left.yaml",
       {"the IMU", "the robot file's wheelbase (160.0 mm) looks", "% too small"}},
  };
  return table;
}

std::vector<std::string> yaml_files_in(const std::string& dir) {
  std::vector<std::string> out;
  for (const fs::directory_entry& entry : fs::directory_iterator(dir)) {
    if (entry.is_regular_file() && entry.path().extension() == ".yaml") {
      out.push_back(entry.path().filename().string());
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::string joined(const std::vector<std::string>& lines) {
  std::string out;
  for (const std::string& line : lines) out += "  " + line + "\n";
  return out;
}

Scenario load(const std::string& dir, const std::string& file) {
  return load_scenario_file(dir + "/" + file, file).scenario;
}

TEST(MustFailTable, NamesEveryFixtureExactlyOnce) {
  std::vector<std::string> listed;
  for (const MustFail& entry : must_fail_table()) listed.emplace_back(entry.file);
  std::sort(listed.begin(), listed.end());
  EXPECT_EQ(listed, yaml_files_in(kMustFailDir))
      << "every fixtures/must_fail/*.yaml needs its expected explanation in this test's table";
}

class MustFailFixture : public ::testing::TestWithParam<MustFail> {};

TEST_P(MustFailFixture, FailsOnEverySeedWithItsExplanation) {
  const MustFail& entry = GetParam();
  const Scenario scenario = load(kMustFailDir, entry.file);
  std::vector<Matcher<std::string>> parts;
  for (const std::string& part : entry.explanation) parts.push_back(HasSubstr(part));
  for (std::uint64_t seed = kFirstSeed; seed < kFirstSeed + kSeeds; ++seed) {
    const RunResult result = run_scenario(scenario, RunOptions{seed, std::nullopt});
    ASSERT_TRUE(result.ok()) << result.error().message;
    const std::vector<std::string>& failures = result.trace().verdict.failures;
    EXPECT_FALSE(result.trace().verdict.passed) << entry.file << " passed with seed " << seed;
    EXPECT_THAT(failures, Contains(AllOfArray(parts)))
        << entry.file << " seed " << seed << " did not explain itself as expected";
  }
}

INSTANTIATE_TEST_SUITE_P(Fixtures, MustFailFixture, ::testing::ValuesIn(must_fail_table()),
                         [](const ::testing::TestParamInfo<MustFail>& param_info) {
                           const std::string file = param_info.param.file;
                           return file.substr(0, file.find('.'));
                         });

class ControlFixture : public ::testing::TestWithParam<std::string> {};

TEST_P(ControlFixture, PassesOnEverySeed) {
  const Scenario scenario = load(kMustFailDir + "/controls", GetParam());
  for (std::uint64_t seed = kFirstSeed; seed < kFirstSeed + kSeeds; ++seed) {
    const RunResult result = run_scenario(scenario, RunOptions{seed, std::nullopt});
    ASSERT_TRUE(result.ok()) << result.error().message;
    EXPECT_TRUE(result.trace().verdict.passed)
        << GetParam() << " seed " << seed << " failed:\n" << joined(result.trace().verdict.failures);
  }
}

INSTANTIATE_TEST_SUITE_P(Controls, ControlFixture,
                         ::testing::ValuesIn(yaml_files_in(kMustFailDir + "/controls")),
                         [](const ::testing::TestParamInfo<std::string>& param_info) {
                           return param_info.param.substr(0, param_info.param.find('.'));
                         });

}  // namespace
}  // namespace hil::bench::scenario
