// hil::cli::whole_number as an option of a parsed command line: what a user types is what the
// option holds, or a refusal that names the range.
#include "hil/cli/whole_number.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace {

using ::testing::HasSubstr;

// Parses `--n TEXT` into an option checked over [min, max]; the error text when it was refused.
struct Parsed {
  std::uint64_t value = 0;
  std::string error;
};

Parsed parse(const std::string& text, std::uint64_t min, std::uint64_t max) {
  CLI::App app;
  Parsed parsed;
  app.add_option("--n", parsed.value)->transform(hil::cli::whole_number(min, max));
  std::vector<std::string> args{text, "--n"};  // CLI11 takes them last first
  try {
    app.parse(args);
  } catch (const CLI::ParseError& e) {
    parsed.error = e.what();
  }
  return parsed;
}

constexpr std::uint64_t kMax = std::numeric_limits<std::uint64_t>::max();

TEST(WholeNumber, TakesEveryValueOfTheRangeIncludingItsEnds) {
  EXPECT_EQ(parse("0", 0, kMax).value, 0U);
  EXPECT_EQ(parse("18446744073709551615", 0, kMax).value, kMax);
  EXPECT_EQ(parse("20", 20, 60000).value, 20U);
  EXPECT_EQ(parse("60000", 20, 60000).value, 60000U);
}

TEST(WholeNumber, ANegativeNumberIsRefusedWithTheRangeInsteadOfWrappingAround) {
  const Parsed parsed = parse("-3", 0, kMax);
  EXPECT_THAT(parsed.error, HasSubstr("--n: '-3' is out of range"));
  EXPECT_THAT(parsed.error, HasSubstr("0..18446744073709551615"));
}

TEST(WholeNumber, ValuesJustOutsideTheRangeAreRefused) {
  EXPECT_THAT(parse("19", 20, 60000).error, HasSubstr("20..60000"));
  EXPECT_THAT(parse("60001", 20, 60000).error, HasSubstr("20..60000"));
  EXPECT_THAT(parse("18446744073709551616", 0, kMax).error, HasSubstr("out of range"));
}

TEST(WholeNumber, OnlyDecimalDigitsAreANumber) {
  for (const char* text : {"", "+3", "0x10", "1e3", "3.0", " 3", "three"}) {
    EXPECT_THAT(parse(text, 0, kMax).error, HasSubstr("out of range")) << "'" << text << "'";
  }
}

TEST(WholeNumber, ALeadingZeroIsDecimalNotOctal) { EXPECT_EQ(parse("010", 0, kMax).value, 10U); }

TEST(WholeNumber, HelpShowsTheRange) {
  CLI::App app;
  unsigned value = 0;
  app.add_option("--n", value)->transform(hil::cli::whole_number(1, 256));
  EXPECT_THAT(app.help(), HasSubstr("[1..256]"));
}

}  // namespace
