#include "motion/method_comparison.h"

#include "motion/arc_length_spec.h"
#include "motion/camera_path.h"
#include "motion/method_comparison_format.h"

#include "test_helpers.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <variant>

namespace flythrough {
namespace {

constexpr double kL = 130;  // |chord| of the two closed-form lines below

// docs/arc-length.md's (a): a line whose end tangents are 0.2 and 3 times the chord, so the speed
// varies by a factor 19: s(u) = L (1.2u^3 - 0.4u^2 + 0.2u), s''(u) = L (7.2u - 0.8).
PathSpec varying_line() {
  const dvec3 p0{1, 2, 3}, chord{30, 40, 120};
  PathSpec spec;
  spec.duration = 10;  // 300 frames at 30 fps
  spec.curve.points = {KnotSpec{p0, {}, 0.2 * chord}, KnotSpec{p0 + chord, 3.0 * chord, {}}};
  return spec;
}
double varying_s(double u) { return kL * (1.2 * u * u * u - 0.4 * u * u + 0.2 * u); }

// (e) stop: both tangents 3 times the chord, s(u) = L (4 (u - 1/2)^3 + 1/2): speed 0 at u = 1/2.
PathSpec stop_line() {
  PathSpec spec = varying_line();
  spec.curve.points[0].out = 3.0 * dvec3(30, 40, 120);
  return spec;
}
double stop_s(double u) { return kL * (4 * std::pow(u - 0.5, 3) + 0.5); }

ArcLengthSettings spec_of(const char* text) {
  const Result<ArcLengthSettings> parsed = parse_arc_length_spec(text);
  EXPECT_TRUE(parsed) << text;
  return parsed.value_or(ArcLengthSettings{});
}

MethodRow measure(const PathSpec& spec, const char* text) {
  const std::vector<ArcLengthSettings> methods{spec_of(text)};
  ComparisonSettings settings;
  settings.timings = false;  // informational only; never asserted
  return compare_methods(spec, methods, settings).value().rows.at(0);
}

// The widest entry of a 200-chord table (entries at u = k / 200) of s(u), relative to L.
template <class S>
double widest_entry(S&& s) {
  double widest = 0;
  for (int k = 0; k < 200; ++k) widest = std::max(widest, s((k + 1) / 200.0) - s(k / 200.0));
  return widest / kL;
}

TEST(MethodComparison, ClosedFormReferenceOnBothLines) {
  for (const auto& [spec, s] : {std::pair{varying_line(), &varying_s}, std::pair{stop_line(), &stop_s}}) {
    const MotionCurve curve = MotionCurve::from_knots(spec.curve.points, spec.curve.type, false).value();
    const ReferenceArcLength ref(curve);
    // Polynomial speed (degree 2) is integrated exactly: only rounding is left, ~1e-16 L.
    EXPECT_NEAR(ref.length(), kL, 1e-13);
    for (int i = 0; i <= 100; ++i) EXPECT_NEAR(ref.s_at(i / 100.0), s(i / 100.0), 1e-13) << "u=" << i / 100.0;
  }
}

TEST(MethodComparison, RoundedChordTableIsOffByUpToHalfAnEntry) {
  for (const auto& [spec, s] : {std::pair{varying_line(), &varying_s}, std::pair{stop_line(), &stop_s}}) {
    const MethodRow row = measure(spec, "chord-table:200:round");
    const double half_entry = 0.5 * widest_entry(s);         // (a): 0.0075, at the fast end
    EXPECT_LE(row.inverse_error, half_entry * (1 + 1e-12));  // rounding picks the nearer entry end
    // 20,001 s over 200 entries: the grid comes within 1/100 of an entry of the worst point.
    EXPECT_GE(row.inverse_error, 0.98 * half_entry);
    EXPECT_NEAR(row.length_error, 0, 1e-14);  // chords of a line are exact; only rounding
  }
}

TEST(MethodComparison, LinearChordTableIsSecondOrder) {
  // Entries are exact on a line, so the inverse error is the linear interpolation error of s(u)
  // on one entry, at most h^2 max|s''| / 8 with h = 1/200: (a) max|s''| = 6.4 L at u = 1,
  // (e) 12 L at both ends. The worst entry is at the end, where the bound is reached to 1%.
  const std::pair<PathSpec, double> cases[] = {{varying_line(), 6.4}, {stop_line(), 12.0}};
  for (const auto& [spec, max_s2] : cases) {
    const double bound = max_s2 / (8 * 200.0 * 200.0);
    const MethodRow coarse = measure(spec, "chord-table:200:linear");
    EXPECT_LE(coarse.inverse_error, bound * (1 + 1e-9));
    EXPECT_GE(coarse.inverse_error, 0.95 * bound);
    // Second order: 5 times the entries, 25 times less error (bench: 2.0e-5 against 8.0e-7 on (a)).
    const MethodRow fine = measure(spec, "chord-table:1000:linear");
    EXPECT_NEAR(coarse.inverse_error / fine.inverse_error, 25, 25 * 0.05);
  }
}

TEST(MethodComparison, LinearChordTableIsExactOnAConstantSpeedLine) {
  // Catmull-Rom's own tangents on two knots: P(u) = P0 + u (P1 - P0), s(u) = 10 u.
  const PathSpec spec = path_through({{0, 1.5, 0}, {10, 1.5, 0}});
  const MethodRow linear = measure(spec, "chord-table:200:linear");
  // Exact but for the rounding of 200 chord sums and of the interpolation, ~1e-15 L.
  EXPECT_LE(linear.inverse_error, 1e-12);
  ASSERT_TRUE(linear.frame_speed_error);
  // Those ~1e-15 L position errors, differenced, over a frame step of L / 300.
  EXPECT_LE(*linear.frame_speed_error, 1e-9);
  // Rounding at 200 entries for 300 frames: some frames do not reach the next entry and the camera
  // stands still, a speed error of exactly 100%.
  const MethodRow round = measure(spec, "chord-table:200:round");
  ASSERT_TRUE(round.frame_speed_error);
  EXPECT_NEAR(*round.frame_speed_error, 1.0, 1e-9);
}

TEST(MethodComparison, DefaultAndEveryInverseMeetTheContractOnTheStop) {
  for (const PathSpec& spec : {varying_line(), stop_line()}) {
    for (const char* text : {"adaptive-gauss", "adaptive-gauss,inverse=bisection", "adaptive-gauss,inverse=newton",
                             "adaptive-gauss,inverse=secant"}) {
      const MethodRow row = measure(spec, text);
      // The contract (docs/arc-length.md): 1e-9 L; measured 1.0e-12 L, the root finder's stop.
      EXPECT_LE(row.inverse_error, 1e-9) << text;
      EXPECT_LE(std::abs(row.length_error), 1e-14) << text;  // polynomial speed: exact quadrature
      ASSERT_TRUE(row.frame_speed_error);
      EXPECT_LE(*row.frame_speed_error, 1e-6) << text;  // the contract's speed bound
    }
  }
}

TEST(MethodComparison, ClosedLoopOnItsOwnFrameGrid) {
  // A closed loop whose duration is not a whole number of frames: 7.3 s at 24 fps, frames 0 .. 175.
  PathSpec spec = path_through({{0, 0, 0}, {10, 0, 0}, {10, 0, 10}, {0, 3, 10}}, 7.3, true);
  spec.fps = 24;
  spec.curve.type = TangentRule::Centripetal;
  ComparisonSettings quick;
  quick.timings = false;
  const std::vector<ArcLengthSettings> methods{spec_of("chord-table:200:linear"), ArcLengthSettings{}};
  const MethodComparison table = compare_methods(spec, methods, quick).value();
  EXPECT_EQ(table.frames, 176);
  EXPECT_LE(table.reference.check_s, 1e-14);  // the reference agrees with its finer check
  const MethodRow& chords = table.rows[0];
  const MethodRow& exact = table.rows[1];
  EXPECT_LE(exact.inverse_error, 1e-9);  // the contract, 1e-9 L (measured ~1e-12 L)
  EXPECT_LE(*exact.frame_speed_error, 1e-6);
  // Not a vacuous measure: 200 chords over a curved loop are visibly off (measured 0.51% of the
  // mean frame step against 1.7e-10 for the default), so at least 1000 times the default.
  EXPECT_GT(*chords.frame_speed_error, 1e3 * *exact.frame_speed_error);
  EXPECT_GT(chords.inverse_error, 1e-7);
}

TEST(MethodComparison, DefaultListCoversTheNotes) {
  const auto methods = default_comparison_methods();
  std::vector<std::string> specs;
  for (const auto& m : methods) specs.push_back(describe(m));
  const std::vector<std::string> expected{"chord-table:200:round",
                                          "chord-table:200:linear",
                                          "chord-table:1000:linear",
                                          "adaptive-chord:1e-6",
                                          "gauss:4:1",
                                          "gauss:4:4",
                                          "gauss:8:1",
                                          "gauss:8:4",
                                          "adaptive-gauss:1e-13:8,inverse=bisection",
                                          "adaptive-gauss:1e-13:8,inverse=newton",
                                          "adaptive-gauss:1e-13:8,inverse=secant",
                                          "adaptive-gauss:1e-13:8"};
  EXPECT_EQ(specs, expected);
  EXPECT_TRUE(is_default(methods.back()));
}

TEST(MethodComparison, FrameTargetsFollowThePathsGrid) {
  PathSpec spec = varying_line();
  const FrameTargets linear = path_frame_targets(spec, 100, 130).value();
  ASSERT_EQ(linear.s.size(), size_t(frame_count(spec.duration, spec.fps, false)));  // 301
  EXPECT_EQ(linear.s.back(), 100);
  for (double step : linear.intended) EXPECT_NEAR(step, linear.mean_step, 1e-13);  // linear ease
  EXPECT_NEAR(linear.mean_step, 130.0 / 300, 1e-15);
  spec.timing.ease.kind = EaseKind::Sine;  // eased: steps vary, their mean does not
  const FrameTargets eased = path_frame_targets(spec, 100, 130).value();
  EXPECT_NEAR(eased.mean_step, 130.0 / 300, 1e-13);
  EXPECT_LT(eased.intended.front(), 0.01 * eased.mean_step);
  spec.timing.mode = TimingMode::KnotTimes;  // the camera never asks for u(s)
  spec.timing.times = {0, 10};
  ComparisonSettings quick;
  quick.timings = false;
  quick.check_reference = false;
  const auto table = compare_methods(spec, default_comparison_methods(), quick).value();
  EXPECT_EQ(table.frames, 0);
  EXPECT_FALSE(table.rows.at(0).frame_speed_error);
  EXPECT_NE(comparison_json(table).find("\"max_frame_speed_error\": null"), std::string::npos);
}

TEST(MethodComparison, TextAndJson) {
  ComparisonSettings quick;
  quick.timings = false;
  const auto table = compare_methods(varying_line(), default_comparison_methods(), quick).value();
  EXPECT_EQ(table.reference.check_order, kCheckOrder);
  EXPECT_LE(table.reference.check_s, 1e-15);  // both references are exact on polynomial speed
  const std::string text = comparison_text(table);
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 3 + 2 + 12);  // 2 lines + blank, head, rows
  EXPECT_NE(text.find("| adaptive-gauss:1e-13:8 **(default)** | 2 |"), std::string::npos) << text;
  const std::string json = comparison_json(table);
  EXPECT_NE(json.find("\"arc_length\": {\"method\": \"chord-table\", \"samples\": 200, \"lookup\": \"round\"}"),
            std::string::npos)
      << json;
  EXPECT_NE(json.find("{\"spec\": \"gauss:8:4\", \"arc_length\": {\"method\": \"gauss\", \"order\": 8, \"pieces\": 4}"),
            std::string::npos)
      << json;
  EXPECT_EQ(std::count(json.begin(), json.end(), '{'), std::count(json.begin(), json.end(), '}'));
  EXPECT_EQ(json.find("nan"), std::string::npos);
}

}  // namespace
}  // namespace flythrough
