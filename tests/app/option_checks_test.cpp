// The shared numeric option checks (app/option_checks.h) through a real CLI11 parse, as a user
// meets them: one short line naming the rule and the value given.
#include "app/option_checks.h"

#include <gtest/gtest.h>

namespace flythrough {
namespace {

// Parses `--x VALUE` with the check; returns CLI11's message, or "" when accepted.
std::string parse_with(const CLI::Validator& check, const std::string& value) {
  CLI::App app;
  double x = 0;
  app.add_option("--x", x)->check(check);
  std::vector<std::string> args{value, "--x"};  // CLI11 takes arguments in reverse order
  try {
    app.parse(args);
  } catch (const CLI::ParseError& e) {
    return e.what();
  }
  return "";
}

TEST(OptionChecks, PositiveRefusesZeroNanInfinityAndGarbage) {
  EXPECT_EQ(parse_with(positive_number(), "24"), "");
  EXPECT_EQ(parse_with(positive_number(), "1e-300"), "");
  EXPECT_EQ(parse_with(positive_number(), "0"), "--x: must be a finite number > 0, got \"0\"");
  for (const char* bad : {"-1", "nan", "inf", "-inf", "1e999", "", "3x", " 3"})
    EXPECT_NE(parse_with(positive_number(), bad).find("must be a finite number > 0"), std::string::npos) << bad;
}

TEST(OptionChecks, RangesNameTheirBounds) {
  EXPECT_EQ(parse_with(non_negative_number(), "0"), "");
  EXPECT_EQ(parse_with(number_in(0, 100), "100"), "");
  EXPECT_EQ(parse_with(number_in(0, 100), "100.5"), "--x: must be a number in 0..100, got \"100.5\"");
  EXPECT_EQ(parse_with(integer_in(0, 256), "256"), "");
  EXPECT_EQ(parse_with(integer_in(0, 256), "1000"), "--x: must be an integer in 0..256, got \"1000\"");
  EXPECT_NE(parse_with(integer_in(0, 256), "2.5"), "");
  EXPECT_NE(parse_with(integer_in(0, 256), "99999999999999999999"), "");
}

}  // namespace
}  // namespace flythrough
