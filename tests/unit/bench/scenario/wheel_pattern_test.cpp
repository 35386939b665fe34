// Wheel patterns and the sentences a user reads when a wheel turned the wrong way.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "hil/bench/scenario/wheel_pattern.hpp"
#include "wheel_names.hpp"

namespace hil::bench::scenario {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using W = WheelDirection;

using test::kMecanum;
const std::vector<std::optional<W>> kStrafeRight = {W::forward, W::backward, W::backward, W::forward};

TEST(WheelPattern, ClassifiesBySignWithSmallWheelsStill) {
  // A 45 degree diagonal: the idle wheels see corrections of a few percent of the driven ones.
  const std::vector<double> rotation = {10.0, 0.4, -0.5, 9.0};
  EXPECT_THAT(classify_wheels(rotation, 0.2), ElementsAre(W::forward, W::still, W::still, W::forward));
  const std::vector<double> reversed = {-10.0, 10.0, -3.0, 2.5};
  EXPECT_THAT(classify_wheels(reversed, 0.2), ElementsAre(W::backward, W::forward, W::backward, W::forward));
}

TEST(WheelPattern, NothingMovedIsAllStill) {
  const std::vector<double> rotation = {0.1, -0.15, 0.05, 0.0};
  EXPECT_THAT(classify_wheels(rotation, 0.2), ElementsAre(W::still, W::still, W::still, W::still));
}

TEST(WheelPattern, MatchingPatternHasNoExplanation) {
  const std::vector<W> observed = {W::forward, W::backward, W::backward, W::forward};
  EXPECT_TRUE(explain_wheels(kStrafeRight, observed, kMecanum).empty());
}

TEST(WheelPattern, ExchangedWheelsLookSwapped) {
  const std::vector<W> observed = {W::forward, W::forward, W::backward, W::backward};
  const auto problems = explain_wheels(kStrafeRight, observed, kMecanum);
  ASSERT_EQ(problems.size(), 1U);
  EXPECT_THAT(problems[0], HasSubstr("front-right and back-right look swapped"));
}

TEST(WheelPattern, OneOppositeWheelSpinsBackwards) {
  const std::vector<std::optional<W>> forward(4, W::forward);
  const std::vector<W> observed = {W::forward, W::forward, W::backward, W::forward};
  const auto problems = explain_wheels(forward, observed, kMecanum);
  ASSERT_EQ(problems.size(), 1U);
  EXPECT_THAT(problems[0], HasSubstr("back-left spins backwards (expected forward)"));
}

TEST(WheelPattern, OneOppositeWheelLeadsWhenOthersOnlyStalled) {
  // An undeclared reversal under closed loop: the reversed wheel fights the others, one of
  // which stalls; the reversed one is what the user must fix.
  const std::vector<std::optional<W>> forward(4, W::forward);
  const std::vector<W> observed = {W::forward, W::still, W::backward, W::forward};
  EXPECT_THAT(explain_wheels(forward, observed, kMecanum),
              ElementsAre(HasSubstr("back-left spins backwards (expected forward)"),
                          "front-right turned still, expected forward"));
}

TEST(WheelPattern, OtherMismatchesAreListedPerWheel) {
  const std::vector<std::optional<W>> forward(4, W::forward);
  const std::vector<W> observed = {W::still, W::forward, W::backward, W::backward};
  const auto problems = explain_wheels(forward, observed, kMecanum);
  EXPECT_THAT(problems, ElementsAre("front-left turned still, expected forward",
                                    "back-left turned backward, expected forward",
                                    "back-right turned backward, expected forward"));
}

TEST(WheelPattern, UncheckedWheelsAreIgnored) {
  const std::vector<std::optional<W>> only_front = {W::forward, std::nullopt, std::nullopt, std::nullopt};
  const std::vector<W> observed = {W::forward, W::backward, W::still, W::backward};
  EXPECT_TRUE(explain_wheels(only_front, observed, kMecanum).empty());
}

TEST(WheelPattern, PortCommandsAreExplainedByPort) {
  using Sign = CommandSign;
  const std::vector<std::optional<Sign>> expected = {Sign::positive, Sign::negative, Sign::positive,
                                                     Sign::negative};
  const std::vector<double> integral = {900.0, 880.0, -950.0, -930.0};
  const std::vector<Sign> observed = classify_commands(integral, 1.0);
  const auto problems = explain_commands(expected, observed);
  ASSERT_EQ(problems.size(), 1U);
  EXPECT_THAT(problems[0], HasSubstr("port 1 and port 2 commands look swapped"));
}

}  // namespace
}  // namespace hil::bench::scenario
