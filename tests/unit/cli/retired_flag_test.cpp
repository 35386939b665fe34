// hil::cli::retire_flag: an old flag stops the parse with its new name, whatever follows it, and
// stays out of --help.
#include "hil/cli/retired_flag.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

namespace {

using ::testing::HasSubstr;
using ::testing::Not;

struct Outcome {
  std::string error;
  int exit_code = 0;
  bool plant_given = false;
};

// An app with the new `--plant` and the retired `--robot`, parsing `args` as typed.
Outcome parse(std::vector<std::string> args) {
  CLI::App app;
  std::string plant;
  app.add_option("--plant", plant)->required();
  hil::cli::retire_flag(app, {"--robot", "--plant", "the emulator's plant file"});
  std::reverse(args.begin(), args.end());
  Outcome outcome;
  try {
    app.parse(args);
  } catch (const CLI::ParseError& e) {
    outcome.error = e.what();
    outcome.exit_code = e.get_exit_code();
  }
  outcome.plant_given = !plant.empty();
  return outcome;
}

TEST(RetiredFlag, WithAValueItIsRefusedNamingTheNewFlag) {
  const Outcome outcome = parse({"--robot", "plant.yaml"});
  EXPECT_EQ(outcome.error, "--robot is now --plant (the emulator's plant file)");
  EXPECT_NE(outcome.exit_code, 0);
}

TEST(RetiredFlag, WithoutAValueOrWithTheNewFlagItIsStillRefused) {
  EXPECT_THAT(parse({"--robot"}).error, HasSubstr("--robot is now --plant"));
  EXPECT_THAT(parse({"--plant", "a.yaml", "--robot", "b.yaml"}).error,
              HasSubstr("--robot is now --plant"));
  EXPECT_THAT(parse({"--robot=b.yaml"}).error, HasSubstr("--robot is now --plant"));
}

TEST(RetiredFlag, TheNewFlagAloneParses) {
  const Outcome outcome = parse({"--plant", "a.yaml"});
  EXPECT_EQ(outcome.error, "");
  EXPECT_TRUE(outcome.plant_given);
}

TEST(RetiredFlag, HelpDoesNotListIt) {
  CLI::App app;
  hil::cli::retire_flag(app, {"--robot", "--plant", "the emulator's plant file"});
  EXPECT_THAT(app.help(), Not(HasSubstr("--robot")));
}

}  // namespace
