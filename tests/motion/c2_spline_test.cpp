// C2 curves (continuity "c2"): the spline passes through its knots, its second derivative in the
// knot-spacing parameter is continuous at every inner knot (and at a closed curve's seam), natural
// ends are straight, clamped ends and split knots keep their given tangents, and closed forms.
#include "motion/c2_spline.h"
#include "motion/curve.h"
#include "test_helpers.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace flythrough {
namespace {

using std::numbers::pi;

constexpr TangentRule kRules[] = {TangentRule::CatmullRom, TangentRule::Centripetal, TangentRule::Chordal};

std::vector<KnotSpec> knots_of(const std::vector<dvec3>& points) {
  std::vector<KnotSpec> knots;
  for (const dvec3& p : points) knots.push_back(KnotSpec{p, {}, {}});
  return knots;
}

// Unevenly spaced knots (chords from 0.3 to 9), so the three spacings give three different splines.
std::vector<dvec3> weave() {
  return {{0, 0, 0}, {0.3, 0.2, 0}, {4, 1, 1}, {9, -2, 0}, {9.5, -2, 3}, {3, 0, 8}, {-4, 1, 2}};
}

MotionCurve c2(const std::vector<KnotSpec>& knots, TangentRule rule, bool closed) {
  return MotionCurve::from_knots(knots, rule, closed, Continuity::C2).value();
}

// Knot interval of segment i (the factor between its local u and the knot-spacing parameter x).
double interval_of(const MotionCurve& curve, int i, TangentRule rule) {
  const HermiteSegment& s = curve.segment(i);
  return std::pow(glm::length(s.p1 - s.p0), tangent_alpha(rule));
}

// d2P/dx2 at the end (u = 1) of segment i and at the start (u = 0) of segment j, x = knot parameter.
dvec3 second_end(const MotionCurve& curve, int i, double h) { return curve.segment(i).second_derivative(1) / (h * h); }
dvec3 second_start(const MotionCurve& curve, int j, double h) {
  return curve.segment(j).second_derivative(0) / (h * h);
}

// The largest |d2P/dx2| at any segment end: the scale of the 1e-9 criterion.
double peak_second(const MotionCurve& curve, TangentRule rule) {
  double peak = 0;
  for (int i = 0; i < curve.segment_count(); ++i) {
    const double h = interval_of(curve, i, rule);
    peak = std::max({peak, glm::length(second_start(curve, i, h)), glm::length(second_end(curve, i, h))});
  }
  return peak;
}

// Largest jump of d2P/dx2 over the inner knots (and the seam when closed), relative to the peak;
// `spacing` is the rule whose knot intervals rescale u to x.
double worst_jump(const MotionCurve& curve, TangentRule spacing) {
  const int n = curve.segment_count();
  double worst = 0;
  for (int j = curve.closed() ? 0 : 1; j < n; ++j) {
    const int i = (j + n - 1) % n;
    const dvec3 left = second_end(curve, i, interval_of(curve, i, spacing));
    const dvec3 right = second_start(curve, j, interval_of(curve, j, spacing));
    worst = std::max(worst, glm::length(left - right));
  }
  return worst / peak_second(curve, spacing);
}

TEST(C2Spline, PassesThroughEveryKnot) {
  for (TangentRule rule : kRules) {
    for (bool closed : {false, true}) {
      const auto knots = knots_of(weave());
      const MotionCurve curve = c2(knots, rule, closed);
      for (size_t i = 0; i < knots.size(); ++i)  // exact: the Hermite end points are the knots
        EXPECT_EQ(curve.position(double(i)), knots[i].p) << "knot " << i;
      if (closed) {
        EXPECT_EQ(curve.position(curve.param_end()), knots[0].p);
      }
    }
  }
}

// 1e-9 of the peak: the tridiagonal solve is backward stable and the systems are diagonally
// dominant (condition number < 3), so the residual is a few ulps of the largest term.
TEST(C2Spline, SecondDerivativeContinuousAtInnerKnotsAndSeam) {
  for (TangentRule rule : kRules) {
    for (bool closed : {false, true}) {
      const MotionCurve curve = c2(knots_of(weave()), rule, closed);
      EXPECT_LT(worst_jump(curve, rule), 1e-9) << int(rule) << " closed " << closed;
      // ... and C1 in x: the tangents agree once each is rescaled by its interval.
      for (int j = closed ? 0 : 1; j < curve.segment_count(); ++j) {
        const int i = (j + curve.segment_count() - 1) % curve.segment_count();
        const dvec3 left = curve.segment(i).m1 / interval_of(curve, i, rule);
        const dvec3 right = curve.segment(j).m0 / interval_of(curve, j, rule);
        EXPECT_LT(glm::length(left - right), 1e-12 * glm::length(right)) << "knot " << j;
      }
    }
  }
}

// The C1 curves (Catmull-Rom family) of the same knots jump by a visible share of the peak: the
// measure above sees the difference.
TEST(C2Spline, C1CurvesJumpWhereC2DoesNot) {
  for (TangentRule rule : kRules) {
    const MotionCurve c1 = MotionCurve::from_knots(knots_of(weave()), rule, false).value();
    EXPECT_GT(worst_jump(c1, rule), 0.05) << int(rule);
  }
}

// Sensitivity: a spline solved with one spacing is not C2 in another spacing's parameter, so a solve
// with the wrong intervals fails the 1e-9 test above by orders of magnitude.
TEST(C2Spline, WrongSpacingIsDetected) {
  for (TangentRule solved : kRules) {
    const MotionCurve curve = c2(knots_of(weave()), solved, false);
    for (TangentRule measured : kRules) {
      if (measured == solved) continue;
      EXPECT_GT(worst_jump(curve, measured), 1e-3) << int(solved) << " measured as " << int(measured);
    }
  }
}

// Natural ends: zero second derivative, to rounding (1e-12 of the peak).
TEST(C2Spline, NaturalEndsAreStraight) {
  for (TangentRule rule : kRules) {
    const MotionCurve curve = c2(knots_of(weave()), rule, false);
    const int last = curve.segment_count() - 1;
    const double peak = peak_second(curve, rule);
    EXPECT_LT(glm::length(second_start(curve, 0, interval_of(curve, 0, rule))), 1e-12 * peak);
    EXPECT_LT(glm::length(second_end(curve, last, interval_of(curve, last, rule))), 1e-12 * peak);
  }
}

// Closed form: a cubic polynomial sampled at x = 0..4 (uniform spacing) with its exact end
// derivatives is reproduced exactly by the clamped spline (cubic splines reproduce cubics).
TEST(C2Spline, ClampedSplineReproducesACubic) {
  const auto f = [](double x) { return dvec3(x, x * x * x - 2 * x, 0.5 * x * x); };
  const auto df = [](double x) { return dvec3(1, 3 * x * x - 2, x); };
  std::vector<KnotSpec> knots;
  for (int i = 0; i <= 4; ++i) knots.push_back(KnotSpec{f(i), {}, {}});
  knots.front().out = df(0);
  knots.back().in = df(4);
  const MotionCurve curve = c2(knots, TangentRule::CatmullRom, false);
  for (double x = 0; x <= 4; x += 0.125)  // 1e-12 of the values' size (|f| <= 56)
    EXPECT_LT(glm::length(curve.position(x) - f(x)), 1e-12 * 56) << "x = " << x;
}

// Closed form: a regular n-gon on a circle of radius R, uniform spacing. By symmetry D[i] = k T[i]
// (T the unit tangent), and D[i-1] + 4 D[i] + D[i+1] = 3 (P[i+1] - P[i-1]) gives
// k = 6 R sin(d) / (4 + 2 cos(d)), d = 2 pi / n.
TEST(C2Spline, PeriodicPolygonMatchesClosedForm) {
  const double r = 3;
  for (int n : {3, 5, 12}) {
    std::vector<dvec3> points;
    for (int i = 0; i < n; ++i) points.push_back(r * dvec3(std::cos(2 * pi * i / n), 0, std::sin(2 * pi * i / n)));
    const MotionCurve curve = c2(knots_of(points), TangentRule::CatmullRom, true);
    const double d = 2 * pi / n, k = 6 * r * std::sin(d) / (4 + 2 * std::cos(d));
    for (int i = 0; i < n; ++i) {
      const dvec3 tangent(-std::sin(2 * pi * i / n), 0, std::cos(2 * pi * i / n));
      EXPECT_LT(glm::length(curve.segment(i).m0 - k * tangent), 1e-12 * k) << "n " << n << " knot " << i;
    }
  }
}

// A knot with broken tangents stays a corner: its given tangents are used, and each side is C2.
// An inner knot with one tangent is pinned the same way (C1 there, C2 on each side).
TEST(C2Spline, GivenInnerTangentsSplitTheSpline) {
  for (bool closed : {false, true}) {
    auto knots = knots_of(weave());
    knots[3].in = dvec3(2, 0, 0);
    knots[3].out = dvec3(0, 0, 3);
    knots[5].in = knots[5].out = dvec3(-4, 0, 1);
    const TangentRule rule = TangentRule::Centripetal;
    const MotionCurve curve = c2(knots, rule, closed);
    EXPECT_EQ(curve.segment(2).m1, *knots[3].in);
    EXPECT_EQ(curve.segment(3).m0, *knots[3].out);
    EXPECT_EQ(curve.segment(4).m1, *knots[5].in);
    EXPECT_EQ(curve.segment(5).m0, *knots[5].out);
    const int n = curve.segment_count();
    const double peak = peak_second(curve, rule);
    for (int j = closed ? 0 : 1; j < n; ++j) {
      if (j == 3 || j == 5) continue;
      const int i = (j + n - 1) % n;
      const dvec3 jump =
          second_end(curve, i, interval_of(curve, i, rule)) - second_start(curve, j, interval_of(curve, j, rule));
      EXPECT_LT(glm::length(jump), 1e-9 * peak) << "closed " << closed << " knot " << j;
    }
  }
}

// Clamped open ends keep the given end tangents (in each end segment's local u).
TEST(C2Spline, GivenEndTangentsClamp) {
  auto knots = knots_of(weave());
  knots.front().out = dvec3(0, 5, 0);
  knots.back().in = dvec3(-1, 0, -1);
  const MotionCurve curve = c2(knots, TangentRule::Chordal, false);
  EXPECT_EQ(curve.segment(0).m0, *knots.front().out);
  EXPECT_EQ(curve.segment(curve.segment_count() - 1).m1, *knots.back().in);
  EXPECT_LT(worst_jump(curve, TangentRule::Chordal), 1e-9);
}

// Two knots and natural ends: the straight line at constant parameter speed, as C1 gives.
TEST(C2Spline, TwoKnotsAreALine) {
  const auto knots = knots_of({{1, 2, 3}, {4, 6, 3}});
  const MotionCurve curve = c2(knots, TangentRule::Centripetal, false);
  const MotionCurve line = MotionCurve::from_knots(knots, TangentRule::Centripetal, false).value();
  EXPECT_LT(glm::length(curve.segment(0).m0 - line.segment(0).m0), 1e-14 * 5);
  EXPECT_LT(glm::length(curve.segment(0).m1 - line.segment(0).m1), 1e-14 * 5);
}

// Every timing and orientation mode builds on a C2 curve, and the camera passes through the knots.
TEST(C2Spline, CameraPathBuildsInEveryMode) {
  PathSpec spec = path_through(helix_points(5, 2, 6, 2), 10);
  spec.curve.continuity = Continuity::C2;
  for (OrientationMode mode : {OrientationMode::Follow, OrientationMode::Frenet, OrientationMode::RotationMinimizing,
                               OrientationMode::LookAhead, OrientationMode::CenterOfInterest}) {
    PathSpec s = spec;
    s.orientation.mode = mode;
    const Result<CameraPath> path = CameraPath::build(s);
    ASSERT_TRUE(path.has_value()) << int(mode);
    EXPECT_LT(glm::length(path->at(10).position - spec.curve.points.back().p), 1e-9);
  }
  PathSpec timed = spec;
  timed.timing.mode = TimingMode::KnotTimes;
  for (size_t i = 0; i < spec.curve.points.size(); ++i)
    timed.timing.times.push_back(10.0 * double(i) / double(spec.curve.points.size() - 1));
  const Result<CameraPath> path = CameraPath::build(timed);
  ASSERT_TRUE(path.has_value());
  EXPECT_LT(glm::length(path->at(timed.timing.times[3]).position - spec.curve.points[3].p), 1e-9);
}

}  // namespace
}  // namespace flythrough
