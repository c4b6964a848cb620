// Motion derivatives against closed forms (motion/motion_derivatives.h); each tolerance says why.
#include "motion/motion_derivatives.h"

#include "test_helpers.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace flythrough {
namespace {

using std::numbers::pi;

TEST(MotionDerivatives, StraightLineAtConstantSpeedHasNoAccelerationJerkOrTurn) {
  PathSpec spec = path_through({{0, 0, 0}, {5, 0, 0}, {10, 0, 0}}, 10);
  const auto path = CameraPath::build(spec);
  ASSERT_TRUE(path);
  for (double t : {0.0, 1.3, 5.0, 7.77, 10.0}) {
    const MotionDerivatives d = motion_derivatives(*path, t);
    EXPECT_NEAR(glm::length(d.velocity), 1.0, 1e-9) << t;  // the arc-length inverse's 1e-12 L, with margin
    EXPECT_NEAR(glm::length(d.acceleration), 0.0, 1e-9) << t;
    EXPECT_NEAR(glm::length(d.jerk), 0.0, 1e-9) << t;
    EXPECT_NEAR(glm::length(d.angular_velocity), 0.0, 1e-9) << t;
    EXPECT_NEAR(glm::length(d.angular_acceleration), 0.0, 1e-6) << t;  // rounding / h^2
  }
  for (const MotionJump& jump : knot_jumps(*path)) EXPECT_NEAR(jump.acceleration_jump, 0.0, 1e-9);
}

// A closed circle of radius r as Hermite segments with the circle's own tangents (r dtheta per segment),
// travelled at v, aimed at its centre: |p''| = v^2 / r, |p'''| = v^3 / r^2, |w| = v / r. The cubic's
// curvature is the circle's to O(dtheta^2) and its third derivative to O(dtheta): the tolerances are those
// orders with 720 segments (dtheta = 0.0087).
TEST(MotionDerivatives, CircleAimedAtItsCentreMatchesClosedForms) {
  const double r = 4, T = 20;
  const int n = 720;
  PathSpec spec;
  spec.duration = T;
  spec.curve.closed = true;
  const double dtheta = 2 * pi / n;
  for (int i = 0; i < n; ++i) {
    const double a = i * dtheta;
    const dvec3 tangent = r * dtheta * dvec3(-std::sin(a), 0, std::cos(a));
    spec.curve.points.push_back(KnotSpec{{r * std::cos(a), 0, r * std::sin(a)}, tangent, tangent});
  }
  spec.orientation.mode = OrientationMode::CenterOfInterest;
  const auto path = CameraPath::build(spec);
  ASSERT_TRUE(path);
  const double v = path->length() / T;
  EXPECT_NEAR(v, 2 * pi * r / T, 1e-6);
  for (double t : {0.5, 3.14, 10.0, 17.2}) {
    const MotionDerivatives d = motion_derivatives(*path, t);
    EXPECT_NEAR(glm::length(d.velocity), v, 1e-9 * v) << t;
    EXPECT_NEAR(glm::length(d.acceleration), v * v / r, 1e-4 * v * v / r) << t;
    EXPECT_NEAR(glm::length(d.jerk), v * v * v / (r * r), 2e-2 * v * v * v / (r * r)) << t;
    EXPECT_NEAR(glm::length(d.angular_velocity), v / r, 1e-6 * v / r) << t;
    EXPECT_NEAR(std::abs(d.angular_velocity.y), v / r, 1e-6 * v / r) << t;  // about the world up
    EXPECT_LT(glm::length(d.angular_acceleration), 1e-3 * v * v / (r * r)) << t;
  }
}

TEST(MotionDerivatives, EaseDerivativesMatchFiniteDifferencesOfTheEase) {
  std::vector<EaseSpec> eases(7);
  eases[1].kind = EaseKind::Sine;
  eases[2].kind = EaseKind::SineLineSine;
  eases[3].kind = EaseKind::Parabolic;
  eases[4].kind = EaseKind::Velocity;
  eases[4].velocity = {{0, 0}, {0.3, 2}, {1, 1}};
  eases[5] = eases[4];
  eases[5].join = VelocityJoin::C2;  // the monotone cubic join
  eases[6].kind = EaseKind::MinimumJerk;
  for (const EaseSpec& spec : eases) {
    const auto ease = Ease::from_spec(spec);
    ASSERT_TRUE(ease);
    for (double tau : {0.1, 0.45, 0.55, 0.9}) {
      const double h = 1e-5;  // central difference: error h^2 e''' ~ 1e-9, rounding 1e-16 / h ~ 1e-11
      const EaseDerivatives d = ease_derivatives(spec, tau);
      EXPECT_NEAR(d.d1, ((*ease)(tau + h) - (*ease)(tau - h)) / (2 * h), 1e-7) << int(spec.kind) << " " << tau;
      const double e1a = ease_derivatives(spec, tau + h).d1, e1b = ease_derivatives(spec, tau - h).d1;
      EXPECT_NEAR(d.d2, (e1a - e1b) / (2 * h), 1e-5) << int(spec.kind) << " " << tau;
      const double e2a = ease_derivatives(spec, tau + h).d2, e2b = ease_derivatives(spec, tau - h).d2;
      EXPECT_NEAR(d.d3, (e2a - e2b) / (2 * h), 1e-4) << int(spec.kind) << " " << tau;
    }
  }
}

// Minimum-jerk on a line of length L over T (issue 23): acceleration 0 at both ends, so no jump
// there, and the jerk 60 L / T^3 at the ends.
TEST(MotionDerivatives, MinimumJerkStartsAndStopsWithoutAnAccelerationJump) {
  PathSpec spec = path_through({{0, 0, 0}, {10, 0, 0}}, 5);
  spec.timing.ease.kind = EaseKind::MinimumJerk;
  const auto path = CameraPath::build(spec);
  ASSERT_TRUE(path);
  const double L = 10, T = 5;
  for (const MotionJump& jump : ease_jumps(*path)) EXPECT_NEAR(jump.acceleration_jump, 0, 1e-9) << jump.kind;
  EXPECT_NEAR(glm::length(motion_derivatives(*path, 0).jerk), 60 * L / (T * T * T), 1e-6);
  EXPECT_NEAR(glm::length(motion_derivatives(*path, T).jerk), 60 * L / (T * T * T), 1e-6);
  EXPECT_NEAR(glm::length(motion_derivatives(*path, T / 2).acceleration), 0, 1e-9);  // the speed's peak
}

// Parabolic on a straight line of length L over T: the acceleration jumps by L v0 / (t1 T^2) at t1 and
// L v0 / ((1 - t2) T^2) at t2, v0 = 2 / (1 + t2 - t1).
TEST(MotionDerivatives, ParabolicEaseJumpsAtItsBlendPoints) {
  PathSpec spec = path_through({{0, 0, 0}, {10, 0, 0}}, 5);
  spec.timing.ease.kind = EaseKind::Parabolic;
  spec.timing.ease.t1 = 0.25;
  spec.timing.ease.t2 = 0.5;
  const auto path = CameraPath::build(spec);
  ASSERT_TRUE(path);
  const double v0 = 2 / (1 + 0.5 - 0.25), L = 10, T = 5;
  const std::vector<MotionJump> jumps = ease_jumps(*path);
  ASSERT_EQ(jumps.size(), 4u);
  EXPECT_EQ(jumps[0].kind, "ease-start");
  EXPECT_NEAR(jumps[0].acceleration_jump, L * v0 / (0.25 * T * T), 1e-9);
  EXPECT_NEAR(jumps[1].time, 0.25 * T, 1e-12);
  EXPECT_NEAR(jumps[1].acceleration_jump, L * v0 / (0.25 * T * T), 1e-9);
  EXPECT_NEAR(jumps[2].acceleration_jump, L * v0 / (0.5 * T * T), 1e-9);
  EXPECT_NEAR(jumps[3].acceleration_jump, L * v0 / (0.5 * T * T), 1e-9);
}

// A uniform Catmull-Rom helix is C1 only: its acceleration jumps at inner knots (issue 23 measured ~5% of
// the peak by finite differences); the one-sided limits see it, and the knots' times are where u is integer.
TEST(MotionDerivatives, CatmullRomHelixJumpsAtInnerKnots) {
  const auto path = CameraPath::build(path_through(helix_points(5, 2, 8, 2), 16));
  ASSERT_TRUE(path);
  const std::vector<MotionJump> jumps = knot_jumps(*path);
  ASSERT_EQ(jumps.size(), 15u);
  double peak = 0;
  for (int k = 0; k <= 1600; ++k) peak = std::max(peak, glm::length(motion_derivatives(*path, k * 0.01).acceleration));
  for (const MotionJump& jump : jumps) {
    EXPECT_NEAR(path->at(jump.time).param, jump.knot, 1e-9);
    EXPECT_GT(jump.acceleration_jump, 0.01 * peak) << jump.knot;
    EXPECT_LT(jump.acceleration_jump, 0.5 * peak) << jump.knot;
  }
}

// Knot-times timing differentiates the monotone cubic u(t): the velocity matches a central difference of
// positions (away from knots), to the difference's own error.
TEST(MotionDerivatives, KnotTimesVelocityMatchesPositions) {
  PathSpec spec = path_through({{0, 0, 0}, {3, 1, 0}, {6, 0, 2}, {9, 3, 1}}, 6);
  spec.timing.mode = TimingMode::KnotTimes;
  spec.timing.times = {0, 1, 4, 6};
  const auto path = CameraPath::build(spec);
  ASSERT_TRUE(path);
  for (double t : {0.5, 2.2, 5.1}) {
    const double h = 1e-5;
    const dvec3 fd = (path->at(t + h).position - path->at(t - h).position) / (2 * h);
    const MotionDerivatives d = motion_derivatives(*path, t);
    EXPECT_NEAR(glm::length(d.velocity - fd), 0.0, 1e-6) << t;
    const dvec3 fd2 = (motion_derivatives(*path, t + h).velocity - motion_derivatives(*path, t - h).velocity) / (2 * h);
    EXPECT_NEAR(glm::length(d.acceleration - fd2), 0.0, 1e-5) << t;
    const dvec3 fd3 =
        (motion_derivatives(*path, t + h).acceleration - motion_derivatives(*path, t - h).acceleration) / (2 * h);
    EXPECT_NEAR(glm::length(d.jerk - fd3), 0.0, 1e-4) << t;
  }
}

}  // namespace
}  // namespace flythrough
