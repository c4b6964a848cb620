#include "motion/arc_length_spec.h"

#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <variant>

namespace flythrough {
namespace {

ArcLengthSettings parsed(const std::string& text) {
  const Result<ArcLengthSettings> result = parse_arc_length_spec(text);
  if (!result) {
    ADD_FAILURE() << text << ": " << result.error().message();
    return {};
  }
  return *result;
}

std::string error_of(const std::string& text) {
  const Result<ArcLengthSettings> result = parse_arc_length_spec(text);
  if (!result) return result.error().message();
  ADD_FAILURE() << text << " was accepted as " << describe(*result);
  return "";
}

TEST(ArcLengthSpec, ReadsTheIssuesExamples) {
  ArcLengthSettings s = parsed("chord-table:200:linear");
  EXPECT_EQ(s.method, ArcLengthMethod::ChordTable);
  EXPECT_EQ(s.chord_samples, 200);
  EXPECT_EQ(s.lookup, TableLookup::Linear);
  EXPECT_EQ(parsed("chord-table:200:round").lookup, TableLookup::Round);
  s = parsed("adaptive-chord:1e-6");
  EXPECT_EQ(s.method, ArcLengthMethod::AdaptiveChord);
  EXPECT_EQ(s.chord_tolerance, 1e-6);
  s = parsed("gauss:8:4");
  EXPECT_EQ(s.method, ArcLengthMethod::Gauss);
  EXPECT_EQ(s.gauss_order, 8);
  EXPECT_EQ(s.gauss_intervals, 4);
  s = parsed("adaptive-gauss:1e-10:16,inverse=secant");
  EXPECT_EQ(s.method, ArcLengthMethod::AdaptiveGauss);
  EXPECT_EQ(s.tolerance, 1e-10);
  EXPECT_EQ(s.gauss_order, 16);
  EXPECT_EQ(s.root_finder, RootFinder::Secant);
  for (const char* finder : {"bisection", "newton", "secant", "newton-bisection"})
    EXPECT_EQ(to_string(parsed(std::string("gauss:4:1,inverse=") + finder).root_finder), finder);
}

TEST(ArcLengthSpec, OmittedValuesKeepTheDefaults) {
  const ArcLengthSettings d;
  const ArcLengthSettings s = parsed("chord-table");
  EXPECT_EQ(s.chord_samples, d.chord_samples);
  EXPECT_EQ(s.lookup, d.lookup);
  EXPECT_EQ(parsed("gauss:16").gauss_intervals, d.gauss_intervals);
  EXPECT_EQ(parsed("adaptive-gauss,order=4").tolerance, d.tolerance);  // a named value, no positional
  EXPECT_TRUE(is_default(parsed("adaptive-gauss")));
  EXPECT_TRUE(is_default(parsed("adaptive-gauss:1e-13:8,inverse=newton-bisection")));
}

TEST(ArcLengthSpec, DescribeIsCanonicalAndReadsBack) {
  EXPECT_EQ(describe(ArcLengthSettings{}), "adaptive-gauss:1e-13:8");
  for (const char* text :
       {"chord-table:200:linear", "chord-table:200:round", "chord-table:1000000:linear", "adaptive-chord:1e-6",
        "adaptive-chord:0.25", "gauss:8:4", "gauss:1:1024", "gauss:8:4,inverse=newton", "adaptive-gauss:1e-13:8",
        "adaptive-gauss:1e-15:2", "adaptive-gauss:1:64,inverse=bisection", "adaptive-gauss:3.3e-11:8"})
    EXPECT_EQ(describe(parsed(text)), text);
  // Non-canonical spellings of the same settings come out canonical.
  EXPECT_EQ(describe(parsed("chord-table:2e2")), "chord-table:200:linear");
  EXPECT_EQ(describe(parsed("adaptive-chord:0.000001")), "adaptive-chord:1e-6");
  EXPECT_EQ(describe(parsed("gauss,pieces=4,order=8,inverse=newton-bisection")), "gauss:8:4");
}

TEST(ArcLengthSpec, IsDefaultLooksOnlyAtWhatTheDefaultMethodReads) {
  ArcLengthSettings s;
  s.chord_samples = 7;  // chord fields: adaptive Gauss never reads them
  s.gauss_intervals = 3;
  EXPECT_TRUE(is_default(s));
  s.inverse_tolerance = 1e-10;  // not in the text form, but it changes the output
  EXPECT_FALSE(is_default(s));
  EXPECT_FALSE(is_default(parsed("adaptive-gauss:1e-13:8,inverse=newton")));
  EXPECT_FALSE(is_default(parsed("adaptive-gauss:1e-12")));
  EXPECT_FALSE(is_default(parsed("gauss:8:1")));
}

// The messages a user sees: stable text that tests and docs can quote.
TEST(ArcLengthSpec, RejectsWithOneLineNamingTheField) {
  const std::pair<const char*, const char*> cases[] = {
      {"spline:3", "method: unknown value \"spline\" (allowed: chord-table, adaptive-chord, gauss, adaptive-gauss)"},
      {"chord-table:0:linear", "samples: must be a whole number from 1 to 1000000, got 0"},
      {"chord-table:1000001", "samples: must be a whole number from 1 to 1000000, got 1000001"},
      {"chord-table:200.5", "samples: must be a whole number from 1 to 1000000, got 200.5"},
      {"chord-table:200:cubic", "lookup: unknown value \"cubic\" (allowed: round, linear)"},
      {"chord-table:200:linear,inverse=newton",
       "inverse: unknown key \"inverse\" for chord-table (allowed: samples, lookup); "
       "chord tables interpolate both ways, no root finder"},
      {"adaptive-chord:0", "tolerance: must be a number from 1e-9 to 1, got 0"},
      {"adaptive-chord:1e-10", "tolerance: must be a number from 1e-9 to 1, got 1e-10"},
      {"adaptive-chord:abc", "tolerance: must be a number from 1e-9 to 1, got \"abc\""},
      {"adaptive-gauss:1e-16", "tolerance: must be a number from 1e-15 to 1, got 1e-16"},
      {"adaptive-gauss:1e-13:1", "order: must be a whole number from 2 to 64, got 1"},
      {"gauss:65", "order: must be a whole number from 1 to 64, got 65"},
      {"gauss:8:1025", "pieces: must be a whole number from 1 to 1024, got 1025"},
      {"gauss:8:4,inverse=halley",
       "inverse: unknown value \"halley\" (allowed: bisection, newton, secant, newton-bisection)"},
      {"gauss:8:4:2", "too many values in \"gauss:8:4:2\" (the form is gauss:ORDER:PIECES)"},
      {"gauss:8:4,newton", "expected KEY=VALUE after ',', got \"newton\""},
      {"gauss:8,order=4", "order: given twice"},
      {"gauss,samples=4", "samples: unknown key \"samples\" for gauss (allowed: order, pieces, inverse)"},
      // Control bytes are not echoed: the message stays on one line.
      {"chord-table:200:\nx", "lookup: unknown value a text with a control character (allowed: round, linear)"},
  };
  for (const auto& [text, message] : cases) EXPECT_EQ(error_of(text), message) << text;
}

TEST(ArcLengthSpec, RejectsNonFiniteAndEmptyValues) {
  for (const char* text : {"adaptive-chord:nan", "adaptive-chord:inf", "adaptive-chord:-1e-6", "adaptive-gauss:-inf",
                           "chord-table:", "chord-table:-200", "gauss::4", "", ":", "chord-table:200,", "gauss:8,=4"}) {
    const std::string message = error_of(text);
    EXPECT_FALSE(message.empty()) << text;
    EXPECT_EQ(message.find('\n'), std::string::npos) << text;
  }
}

TEST(ArcLengthSpec, AcceptsEveryBoundOfItsRanges) {
  for (const char* text : {"chord-table:1", "chord-table:1000000", "adaptive-chord:1e-9", "adaptive-chord:1",
                           "gauss:1:1", "gauss:64:1024", "adaptive-gauss:1e-15:2", "adaptive-gauss:1:64"})
    parsed(text);  // fails the test with the message if rejected
}

// The path file's "arc_length" object: typed values, one key at a time.
TEST(ArcLengthSpec, FieldsAreThePathFileObject) {
  const auto fields = arc_length_fields(parsed("chord-table:200:linear"));
  ASSERT_EQ(fields.size(), 3u);
  EXPECT_EQ(fields[0].key, "method");
  EXPECT_EQ(std::get<std::string>(fields[0].value), "chord-table");
  EXPECT_EQ(fields[1].key, "samples");
  EXPECT_EQ(std::get<double>(fields[1].value), 200);
  EXPECT_EQ(fields[2].key, "lookup");
  EXPECT_EQ(std::get<std::string>(fields[2].value), "linear");
  EXPECT_EQ(arc_length_fields(ArcLengthSettings{}).size(), 3u);  // method, tolerance, order: no inverse
  EXPECT_EQ(arc_length_fields(parsed("gauss:8:4,inverse=newton")).back().key, "inverse");

  ArcLengthSettings s;
  s.method = ArcLengthMethod::ChordTable;
  const auto wrong_type = with_arc_length_field(s, "samples", std::string("200"));
  ASSERT_FALSE(wrong_type);
  EXPECT_EQ(wrong_type.error().message(), "samples: must be a whole number from 1 to 1000000, got \"200\"");
  const auto wrong_name = with_arc_length_field(s, "lookup", 1.0);
  ASSERT_FALSE(wrong_name);
  EXPECT_EQ(wrong_name.error().message(), "lookup: expected a name, got 1 (allowed: round, linear)");
  const auto set = with_arc_length_field(s, "samples", 1e3);
  ASSERT_TRUE(set);
  EXPECT_EQ(set->chord_samples, 1000);
  EXPECT_EQ(arc_length_keys(ArcLengthMethod::AdaptiveGauss).size(), 3u);
}

std::string from_fields_error(std::vector<ArcLengthField> fields) {
  const Result<ArcLengthSettings> result = arc_length_from_fields(fields);
  return result ? "accepted" : result.error().message();
}

TEST(ArcLengthSpec, ObjectFieldsInAnyOrderWithTheMethodRequired) {
  // The issue's examples, members in another order than the canonical one.
  auto result = arc_length_from_fields(std::vector<ArcLengthField>{
      {"inverse", std::string("newton")}, {"pieces", 4.0}, {"method", std::string("gauss")}, {"order", 8.0}});
  ASSERT_TRUE(result);
  EXPECT_EQ(describe(*result), "gauss:8:4,inverse=newton");
  for (const char* text : {"chord-table:200:linear", "adaptive-chord:1e-6", "gauss:8:4", "adaptive-gauss:1e-13:8",
                           "adaptive-gauss:1e-10:4,inverse=bisection"}) {
    const auto fields = arc_length_fields(parsed(text));  // what the writer saves reads back the same
    auto back = arc_length_from_fields(fields);
    ASSERT_TRUE(back) << text;
    EXPECT_EQ(describe(*back), text);
  }
  EXPECT_EQ(from_fields_error({{"samples", 200.0}}),
            "method: missing required key (allowed: chord-table, adaptive-chord, gauss, adaptive-gauss)");
  EXPECT_EQ(from_fields_error({{"method", 2.0}}),
            "method: expected a name, got 2 (allowed: chord-table, adaptive-chord, gauss, adaptive-gauss)");
  EXPECT_EQ(from_fields_error({{"method", std::string("gauss")}, {"order", 8.0}, {"order", 4.0}}),
            "order: given twice");
  EXPECT_EQ(from_fields_error({{"method", std::string("adaptive-chord")}, {"tolerance", std::string("1e-6")}}),
            "tolerance: must be a number from 1e-9 to 1, got \"1e-6\"");  // JSON strings are not numbers
}

}  // namespace
}  // namespace flythrough
