#include "motion/arc_length.h"
#include "motion/quadrature.h"

#include "test_helpers.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace flythrough {
namespace {

// P(u) = k (u - u^3/3, u^2, 0) has speed k (1 + u^2): its arc length s(u) = k (u + u^3/3) is a
// polynomial, the closed form the notes say is hopeless in general.
MotionCurve perfect_square_segment(double k) {
  HermiteSegment seg{{0, 0, 0}, {k * 2.0 / 3.0, k, 0}, {k, 0, 0}, {0, 2 * k, 0}};
  return MotionCurve::from_segments({seg}, false).value();
}
double perfect_square_s(double k, double u) { return k * (u + u * u * u / 3); }

// An independent reference: composite Gauss-Legendre of order 20 on 256 intervals per segment.
double reference_s(const MotionCurve& curve, double param) {
  const auto& rule = gauss_legendre_rule(20);
  double s = 0;
  const auto [last, u_last] = curve.locate(param);
  for (int i = 0; i <= last; ++i) {
    const double end = i < last ? 1.0 : u_last;
    const HermiteSegment& seg = curve.segment(i);
    for (int k = 0; k < 256; ++k) {
      const double a = end * k / 256, b = end * (k + 1) / 256;
      s += integrate(
          rule, [&](double u) { return segment_speed(seg, u); }, a, b);
    }
  }
  return s;
}

std::vector<ArcLengthSettings> all_methods() {
  std::vector<ArcLengthSettings> all;
  ArcLengthSettings s;
  s.method = ArcLengthMethod::ChordTable;
  s.chord_samples = 20000;
  s.lookup = TableLookup::Linear;
  all.push_back(s);
  s.lookup = TableLookup::Round;
  all.push_back(s);
  s = {};
  s.method = ArcLengthMethod::AdaptiveChord;
  s.chord_tolerance = 1e-9;
  all.push_back(s);
  for (RootFinder finder :
       {RootFinder::Bisection, RootFinder::Newton, RootFinder::Secant, RootFinder::NewtonBisection}) {
    s = {};
    s.method = ArcLengthMethod::Gauss;
    s.gauss_order = 16;
    s.gauss_intervals = 4;
    s.root_finder = finder;
    all.push_back(s);
    s.method = ArcLengthMethod::AdaptiveGauss;
    all.push_back(s);
  }
  return all;
}

std::string describe(const ArcLengthSettings& s) {
  return to_string(s.method) + " lookup=" + (s.lookup == TableLookup::Round ? "round" : "linear") +
         " finder=" + to_string(s.root_finder);
}

TEST(ArcLength, StraightSegmentIsExactForEveryMethod) {
  const auto curve =
      MotionCurve::from_knots(std::vector{knot(1, 2, 3), knot(4, 6, 3)}, TangentRule::CatmullRom, false).value();
  for (const auto& settings : all_methods()) {
    const auto arc = make_arc_length(curve, settings);
    // A straight line with phantom-point tangents moves at constant speed 5: s = 5 u.
    EXPECT_NEAR(arc->length(), 5.0, 1e-12) << describe(settings);
    if (settings.lookup == TableLookup::Round) continue;  // rounding is exact only at entries
    for (double u : {0.0, 0.1, 0.5, 0.77, 1.0}) {
      EXPECT_NEAR(arc->s_at(u), 5 * u, 1e-11) << describe(settings) << " u=" << u;
      EXPECT_NEAR(arc->param_at(5 * u), u, 1e-11) << describe(settings) << " u=" << u;
    }
  }
}

TEST(ArcLength, DefaultMatchesPolynomialClosedForm) {
  for (double k : {1e-6, 1.0, 37.5, 1e6}) {
    const auto curve = perfect_square_segment(k);
    const auto arc = make_arc_length(curve);
    EXPECT_NEAR(arc->length(), k * 4.0 / 3.0, 1e-13 * k) << "k=" << k;
    for (int i = 0; i <= 100; ++i) {
      const double u = i / 100.0;
      // The closed form is exact; the default's contract is 1e-9 L and it does far better.
      EXPECT_NEAR(arc->s_at(u), perfect_square_s(k, u), 1e-13 * k) << "k=" << k << " u=" << u;
      const double s = arc->length() * i / 100.0;
      // The inverse stops once |s(param) - s| <= inverse_tolerance L; quadrature adds ~1e-15 L.
      EXPECT_NEAR(perfect_square_s(k, arc->param_at(s)), s, 1.1e-12 * arc->length()) << "k=" << k << " s=" << s;
    }
  }
}

TEST(ArcLength, EveryMethodConvergesOnTheClosedForm) {
  const auto curve = perfect_square_segment(3.0);
  const double L = 4.0;
  for (const auto& settings : all_methods()) {
    const auto arc = make_arc_length(curve, settings);
    // Chord tables of 20000 entries err by O(h^2) ~ 1e-9 of L; rounding by up to half an entry.
    const double tol = settings.method == ArcLengthMethod::ChordTable
                           ? (settings.lookup == TableLookup::Round ? L / 20000 : 1e-8 * L)
                       : settings.method == ArcLengthMethod::AdaptiveChord ? 1e-7 * L
                                                                           : 1e-11 * L;
    for (int i = 0; i <= 50; ++i) {
      const double s = L * i / 50;
      EXPECT_NEAR(perfect_square_s(3.0, arc->param_at(s)), s, tol) << describe(settings) << " s=" << s;
    }
  }
}

TEST(ArcLength, AccuracySweepMeetsWhatWasAsked) {
  // kurbo-style contract test: for each requested tolerance, the error stays below it.
  const auto curve =
      MotionCurve::from_knots(std::vector{knot(0, 0, 0), knot(1, 3, 0), knot(5, -1, 2), knot(6, 6, 6), knot(-3, 2, 1)},
                              TangentRule::Centripetal, false)
          .value();
  const double L = reference_s(curve, curve.param_end());
  for (double tol : {1e-6, 1e-9, 1e-12}) {
    ArcLengthSettings settings;
    settings.tolerance = tol;
    settings.inverse_tolerance = tol;
    const auto arc = make_arc_length(curve, settings);
    EXPECT_NEAR(arc->length(), L, tol * L) << "tolerance " << tol;
    for (int i = 0; i <= 200; ++i) {
      const double s = L * i / 200;
      EXPECT_NEAR(reference_s(curve, arc->param_at(s)), s, 2 * tol * L) << "tolerance " << tol << " s=" << s;
    }
  }
}

TEST(ArcLength, DefaultContractOnLongHelixAgainstBruteForce) {
  const auto points = helix_points(10, 2, 8, 10);
  std::vector<KnotSpec> knots;
  for (const auto& p : points) knots.push_back({p, {}, {}});
  const auto curve = MotionCurve::from_knots(knots, TangentRule::CatmullRom, false).value();
  const auto arc = make_arc_length(curve);
  const double L = reference_s(curve, curve.param_end());
  EXPECT_NEAR(arc->length(), L, 1e-12 * L);
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> pick(0, L);
  double worst = 0;
  for (int i = 0; i < 300; ++i) {
    const double s = pick(rng);
    worst = std::max(worst, std::abs(reference_s(curve, arc->param_at(s)) - s));
  }
  // The contract: |s(u(s)) - s| <= 1e-9 L against the true arc length.
  EXPECT_LE(worst, 1e-9 * L) << "L=" << L;
}

TEST(ArcLength, UnevenCentripetalPerFrameSpeedIsExact) {
  // The peers' 200-entry chord table is wrong by tens of percent per frame on such a curve.
  const auto curve =
      MotionCurve::from_knots(std::vector{knot(0, 0, 0), knot(0.1, 0, 0), knot(10, 0, 1), knot(10, 0.3, 1.1),
                                          knot(-15, 0, 20), knot(-15, 1, 21), knot(25, 0, 25)},
                              TangentRule::Centripetal, false)
          .value();
  const auto exact = make_arc_length(curve);
  ArcLengthSettings coarse;
  coarse.method = ArcLengthMethod::ChordTable;
  coarse.chord_samples = 200;
  const auto peer = make_arc_length(curve, coarse);
  const double L = exact->length();
  const int frames = 600;
  double worst_exact = 0, worst_peer = 0;
  double prev_exact = 0, prev_peer = 0;
  for (int k = 1; k <= frames; ++k) {
    const double s = L * k / frames;
    const double e = reference_s(curve, exact->param_at(s)), p = reference_s(curve, peer->param_at(s));
    worst_exact = std::max(worst_exact, std::abs((e - prev_exact) / (L / frames) - 1));
    worst_peer = std::max(worst_peer, std::abs((p - prev_peer) / (L / frames) - 1));
    prev_exact = e;
    prev_peer = p;
  }
  EXPECT_LT(worst_exact, 1e-6) << "per-frame speed error of the default";
  EXPECT_GT(worst_peer, 1e-2) << "a 200-entry chord table should visibly wobble here";
}

TEST(ArcLength, InverseIsMonotoneAndClamped) {
  const auto curve = MotionCurve::from_knots(std::vector{knot(0, 0, 0), knot(2, 1, 0), knot(2, 1, 5), knot(0, 0, 0.5)},
                                             TangentRule::Chordal, true)
                         .value();
  for (const auto& settings : all_methods()) {
    const auto arc = make_arc_length(curve, settings);
    double previous = -1;
    for (int i = 0; i <= 1000; ++i) {
      const double param = arc->param_at(arc->length() * i / 1000);
      EXPECT_GE(param, previous) << describe(settings) << " i=" << i;
      previous = param;
    }
    EXPECT_EQ(arc->param_at(-5), 0.0) << describe(settings);
    EXPECT_EQ(arc->param_at(arc->length() * 2), curve.param_end()) << describe(settings);
    EXPECT_EQ(arc->s_at(-1), 0.0) << describe(settings);
  }
}

TEST(ArcLength, CuspWithZeroTangentStaysFinite) {
  // A knot with a zero tangent: speed vanishes there, Newton alone would divide by zero.
  std::vector<KnotSpec> knots{knot(0, 0, 0), KnotSpec{{3, 0, 0}, dvec3(0), dvec3(0)}, knot(3, 4, 0)};
  const auto curve = MotionCurve::from_knots(knots, TangentRule::CatmullRom, false).value();
  const auto arc = make_arc_length(curve);
  const double L = reference_s(curve, curve.param_end());
  for (int i = 0; i <= 400; ++i) {
    const double s = L * i / 400;
    const double param = arc->param_at(s);
    ASSERT_TRUE(std::isfinite(param)) << "s=" << s;
    EXPECT_NEAR(reference_s(curve, param), s, 1e-9 * L) << "s=" << s;
  }
}

}  // namespace
}  // namespace flythrough

namespace flythrough {
namespace {

// A straight segment whose speed drops to zero at u = 1/2: s(u) = 130 (4 (u - 1/2)^3 + 1/2).
// Chords are exact here, so only a parameterization-aware method gets the timing right, and Newton
// has no slope at the stop.
MotionCurve stopping_line() {
  const dvec3 p0(1, 2, 3), chord(30, 40, 120);
  return MotionCurve::from_segments({HermiteSegment{p0, p0 + chord, 3.0 * chord, 3.0 * chord}}, false).value();
}
double stopping_s(double u) { return 130 * (4 * std::pow(u - 0.5, 3) + 0.5); }

TEST(ArcLength, EveryMethodTimesAStoppingLine) {
  const auto curve = stopping_line();
  for (const auto& settings : all_methods()) {
    const auto arc = make_arc_length(curve, settings);
    // Chord tables of 20000 entries: linear interpolation of a cubic s(u), error ~ h^2 s''/8;
    // rounding: half an entry of the fastest part; the others as asked (1e-9) or 1e-12.
    const double tol = settings.method == ArcLengthMethod::ChordTable
                           ? (settings.lookup == TableLookup::Round ? 130.0 * 6 / 20000 : 1e-6 * 130)
                       : settings.method == ArcLengthMethod::AdaptiveChord ? 2e-8 * 130
                                                                           : 1e-10 * 130;
    for (int i = 0; i <= 400; ++i) {
      const double s = 130.0 * i / 400 + (i == 200 ? -0.01 : 0);  // one just before the stop
      EXPECT_NEAR(stopping_s(arc->param_at(s)), s, tol) << describe(settings) << " s=" << s;
    }
  }
}

}  // namespace
}  // namespace flythrough
