#include "motion/camera_path.h"

#include "test_helpers.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace flythrough {
namespace {

using std::numbers::pi;

constexpr OrientationMode kAllModes[] = {OrientationMode::Follow, OrientationMode::Frenet,
                                         OrientationMode::RotationMinimizing, OrientationMode::LookAhead,
                                         OrientationMode::CenterOfInterest};

const char* name(OrientationMode mode) {
  switch (mode) {
    case OrientationMode::Follow: return "follow";
    case OrientationMode::Frenet: return "frenet";
    case OrientationMode::RotationMinimizing: return "rotation-minimizing";
    case OrientationMode::LookAhead: return "look-ahead";
    case OrientationMode::CenterOfInterest: return "center-of-interest";
    case OrientationMode::Keyed: return "keyed";
  }
  return "?";
}

void expect_orthonormal(const CameraFrame& f, const std::string& context) {
  // The contract: orthonormal to 1e-12.
  EXPECT_NEAR(glm::length(f.forward), 1.0, 1e-12) << context;
  EXPECT_NEAR(glm::length(f.up), 1.0, 1e-12) << context;
  EXPECT_NEAR(glm::dot(f.forward, f.up), 0.0, 1e-12) << context;
  EXPECT_NEAR(glm::length(f.right()), 1.0, 1e-12) << context;
}

bool finite(const dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

std::vector<dvec3> circle_points(double r, int n, double y = 0) {
  std::vector<dvec3> points;
  for (int i = 0; i < n; ++i) points.push_back({r * std::cos(2 * pi * i / n), y, r * std::sin(2 * pi * i / n)});
  return points;
}

TEST(Frames, OrthonormalAndFiniteOnRandomPathsInEveryMode) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> coord(-20, 20);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<dvec3> points;
    for (int i = 0; i < 6; ++i) points.push_back({coord(rng), coord(rng), coord(rng)});
    for (OrientationMode mode : kAllModes) {
      PathSpec spec = path_through(points, 10, trial % 2 == 1);
      spec.curve.type = static_cast<TangentRule>(trial % 3);
      spec.orientation.mode = mode;
      spec.orientation.center = {1, 2, 3};
      const CameraPath path = CameraPath::build(spec).value();
      for (int k = 0; k <= 500; ++k) {
        const CameraSample c = path.at(10.0 * k / 500);
        const std::string context =
            std::string(name(mode)) + " trial " + std::to_string(trial) + " k " + std::to_string(k);
        ASSERT_TRUE(finite(c.frame.forward) && finite(c.frame.up) && finite(c.position)) << context;
        expect_orthonormal(c.frame, context);
      }
    }
  }
}

TEST(Frames, FollowIsLevelAndAlongTheTangent) {
  PathSpec spec = path_through(circle_points(10, 8, 2), 10, true);
  const CameraPath path = CameraPath::build(spec).value();
  for (int k = 0; k < 100; ++k) {
    const CameraSample c = path.at(0.1 * k);
    const dvec3 tangent = glm::normalize(path.curve().derivative(c.param));
    EXPECT_NEAR(glm::distance(c.frame.forward, tangent), 0.0, 1e-12) << "k=" << k;
    // A level path: world up is already perpendicular, so up is exactly +Y.
    EXPECT_NEAR(glm::distance(c.frame.up, dvec3(0, 1, 0)), 0.0, 1e-12) << "k=" << k;
  }
}

TEST(Frames, FrenetUpPointsAwayFromTheCentreOnALevelTurn) {
  PathSpec spec = path_through(circle_points(10, 16), 10, true);
  spec.orientation.mode = OrientationMode::Frenet;
  const CameraPath path = CameraPath::build(spec).value();
  for (int k = 0; k < 100; ++k) {
    const CameraSample c = path.at(0.1 * k);
    const dvec3 outward = glm::normalize(dvec3(c.position.x, 0, c.position.z));
    // The notes' Frenet frame banks 90 degrees: up is radial, outward. A 16-knot Catmull-Rom
    // circle's normal deviates from the true radius by a few degrees: cos(10 deg) ~ 0.985.
    EXPECT_GT(glm::dot(c.frame.up, outward), 0.985) << "k=" << k << " up=" << c.frame.up;
  }
}

TEST(Frenet, StartSignFollowsWorldUpAndNeverFlips) {
  // An S-curve in a vertical plane: bends up, then down (an inflection in the middle).
  PathSpec spec = path_through({{0, 0, 0}, {10, 0, 0}, {20, 4, 0}, {30, 4, 0}, {40, 0, 0}, {50, 0, 0}});
  spec.orientation.mode = OrientationMode::Frenet;
  const CameraPath path = CameraPath::build(spec).value();
  CameraFrame previous = path.at(0).frame;
  EXPECT_GE(glm::dot(previous.up, dvec3(0, 1, 0)), 0.0);
  for (int k = 1; k <= 4000; ++k) {
    const CameraFrame f = path.at(10.0 * k / 4000).frame;
    // Between samples 2.5 ms apart the frame may turn quickly at a knot, but a flip would put
    // consecutive ups at about -1.
    EXPECT_GT(glm::dot(f.up, previous.up), 0.5) << "k=" << k;
    previous = f;
  }
}

TEST(Frenet, StraightSpanInterpolatesBetweenTheFramesAround) {
  // A bend up, an exactly straight Hermite segment along +X, a bend sideways.
  std::vector<KnotSpec> knots{knot(-10, -5, 0), KnotSpec{{0, 0, 0}, {}, dvec3(10, 0, 0)},
                              KnotSpec{{10, 0, 0}, dvec3(10, 0, 0), {}}, knot(20, 0, 8)};
  PathSpec spec;
  spec.duration = 10;
  spec.curve.points = knots;
  spec.orientation.mode = OrientationMode::Frenet;
  const CameraPath path = CameraPath::build(spec).value();
  const double s0 = path.arc_length().s_at(1), s1 = path.arc_length().s_at(2);
  auto frame_at_s = [&](double s) {
    const double param = path.arc_length().param_at(s);
    return path.orientation().frame_at(s, param, 0);
  };
  const dvec3 up_a = frame_at_s(s0).up, up_b = frame_at_s(s1).up;
  const double total = std::atan2(glm::dot(glm::cross(up_a, up_b), dvec3(1, 0, 0)), glm::dot(up_a, up_b));
  ASSERT_GT(std::abs(total), 0.3) << "the two bends should leave different frames";
  for (int i = 1; i < 10; ++i) {
    const double f = i / 10.0;
    const CameraFrame frame = frame_at_s(s0 + f * (s1 - s0));
    EXPECT_NEAR(glm::distance(frame.forward, dvec3(1, 0, 0)), 0.0, 1e-12);
    const double angle = std::atan2(glm::dot(glm::cross(up_a, frame.up), dvec3(1, 0, 0)), glm::dot(up_a, frame.up));
    // Linear in arc length, to the table's resolution (64 samples per segment: 1/64 of the span).
    EXPECT_NEAR(angle, f * total, std::abs(total) / 64 + 1e-9) << "f=" << f;
  }
}

TEST(Frenet, StraightEverywhereIsFollow) {
  PathSpec spec = path_through({{0, 0, 0}, {3, 1, 0}, {6, 2, 0}});
  spec.orientation.mode = OrientationMode::Frenet;
  const CameraPath frenet = CameraPath::build(spec).value();
  spec.orientation.mode = OrientationMode::Follow;
  const CameraPath follow = CameraPath::build(spec).value();
  for (double t : {0.0, 2.5, 7.0, 10.0})
    EXPECT_NEAR(glm::distance(frenet.at(t).frame.up, follow.at(t).frame.up), 0.0, 1e-12) << "t=" << t;
}

TEST(RotationMinimizing, PlanarCurveKeepsThePlaneNormal) {
  // On a level curve the plane normal is transported unchanged (no twist about the tangent).
  PathSpec spec = path_through({{0, 0, 0}, {10, 0, 3}, {14, 0, 12}, {5, 0, 20}, {-6, 0, 15}});
  spec.orientation.mode = OrientationMode::RotationMinimizing;
  const CameraPath path = CameraPath::build(spec).value();
  for (int k = 0; k <= 200; ++k) {
    const CameraSample c = path.at(10.0 * k / 200);
    // Double reflection is exact for this case up to rounding.
    EXPECT_NEAR(glm::distance(c.frame.up, dvec3(0, 1, 0)), 0.0, 1e-9) << "k=" << k;
  }
}

TEST(RotationMinimizing, NoTwistAboutTheTangentOnAHelix) {
  PathSpec spec = path_through(helix_points(5, 6, 8, 3), 10);
  spec.orientation.mode = OrientationMode::RotationMinimizing;
  const CameraPath path = CameraPath::build(spec).value();
  const double L = path.length(), ds = L * 1e-5;
  for (int k = 1; k < 100; ++k) {
    const double s = L * k / 100;
    auto frame_at_s = [&](double x) { return path.orientation().frame_at(x, path.arc_length().param_at(x), 0); };
    const CameraFrame a = frame_at_s(s - ds), b = frame_at_s(s + ds);
    // A rotation-minimizing frame's up changes only along the tangent: d(up)/ds . right = 0.
    // Finite-difference and table-step errors keep it below 1e-4 per unit length here; the
    // Frenet frame's twist on this helix is about 0.06 per unit length.
    const double twist = glm::dot((b.up - a.up) / (2 * ds), a.right());
    EXPECT_LT(std::abs(twist), 1e-4) << "s=" << s;
  }
}

TEST(RotationMinimizing, ClosedPathHasNoSeam) {
  PathSpec spec = path_through({{0, 0, 0}, {10, 3, 0}, {10, 6, 10}, {0, 1, 10}, {-5, 8, 5}}, 10, true);
  spec.orientation.mode = OrientationMode::RotationMinimizing;
  const CameraPath path = CameraPath::build(spec).value();
  const CameraFrame start = path.at(0).frame, end = path.at(10).frame;
  EXPECT_NEAR(glm::distance(start.up, end.up), 0.0, 1e-9);
  EXPECT_NEAR(glm::distance(start.forward, end.forward), 0.0, 1e-9);
}

TEST(Frames, CenterOfInterestClosedForm) {
  PathSpec spec = path_through({{10, 2, 0}, {0, 4, 10}, {-10, 2, 0}});
  spec.orientation.mode = OrientationMode::CenterOfInterest;
  spec.orientation.center = {0, 1, 0};
  const CameraPath path = CameraPath::build(spec).value();
  for (int k = 0; k <= 50; ++k) {
    const CameraSample c = path.at(10.0 * k / 50);
    const dvec3 w = glm::normalize(spec.orientation.center - c.position);
    const dvec3 u = glm::normalize(glm::cross(dvec3(0, 1, 0), w));
    const dvec3 v = glm::cross(w, u);
    EXPECT_NEAR(glm::distance(c.frame.forward, w), 0.0, 1e-12) << "k=" << k;
    EXPECT_NEAR(glm::distance(c.frame.up, v), 0.0, 1e-12) << "k=" << k;
    // The notes' u = up x w is the camera's left.
    EXPECT_NEAR(glm::distance(c.frame.right(), -u), 0.0, 1e-12) << "k=" << k;
  }
}

TEST(Frames, LookAheadAimsAlongThePathAndPastItsEnd) {
  PathSpec spec = path_through({{0, 0, 0}, {10, 0, 0}, {10, 0, 10}});
  spec.orientation.mode = OrientationMode::LookAhead;
  spec.orientation.distance = 3.0;
  const CameraPath path = CameraPath::build(spec).value();
  const double L = path.length();
  for (double s : {0.0, 5.0, 12.0}) {
    const double param = path.arc_length().param_at(s);
    const dvec3 p = path.curve().position(param);
    const dvec3 aim = path.curve().position(path.arc_length().param_at(s + 3));
    const CameraFrame f = path.orientation().frame_at(s, param, 0);
    EXPECT_NEAR(glm::distance(f.forward, glm::normalize(aim - p)), 0.0, 1e-12) << "s=" << s;
  }
  // 1 before the end of an open path the aim is 2 past it, straight along the end tangent.
  const double s = L - 1;
  const double param = path.arc_length().param_at(s);
  const dvec3 end = path.curve().position(path.curve().param_end());
  const dvec3 aim = end + 2.0 * path.curve().unit_tangent(path.curve().param_end());
  const CameraFrame f = path.orientation().frame_at(s, param, 0);
  EXPECT_NEAR(glm::distance(f.forward, glm::normalize(aim - path.curve().position(param))), 0.0, 1e-12);
}

TEST(Frames, LookAheadWrapsOnClosedPaths) {
  PathSpec spec = path_through(circle_points(10, 6), 10, true);
  spec.orientation.mode = OrientationMode::LookAhead;
  spec.orientation.distance = 5.0;
  const CameraPath path = CameraPath::build(spec).value();
  const double L = path.length(), s = L - 2;
  const double param = path.arc_length().param_at(s);
  const dvec3 aim = path.curve().position(path.arc_length().param_at(3.0));
  const CameraFrame f = path.orientation().frame_at(s, param, 0);
  EXPECT_NEAR(glm::distance(f.forward, glm::normalize(aim - path.curve().position(param))), 0.0, 1e-9);
}

TEST(Degenerate, VerticalPathUsesPlusZThenKeepsIt) {
  // Straight up along world up: the first frame's up is +Z by rule, and stays.
  PathSpec spec = path_through({{0, 0, 0}, {0, 10, 0}});
  for (OrientationMode mode : {OrientationMode::Follow, OrientationMode::Frenet, OrientationMode::RotationMinimizing}) {
    spec.orientation.mode = mode;
    const CameraPath path = CameraPath::build(spec).value();
    for (double t : {0.0, 3.0, 10.0}) {
      const CameraSample c = path.at(t);
      EXPECT_NEAR(glm::distance(c.frame.forward, dvec3(0, 1, 0)), 0.0, 1e-12) << name(mode);
      EXPECT_NEAR(glm::distance(c.frame.up, dvec3(0, 0, 1)), 0.0, 1e-12) << name(mode) << " t=" << t;
    }
  }
  // Along Z with world up Z: +X.
  spec = path_through({{0, 0, 0}, {0, 0, 10}});
  spec.orientation.up = {0, 0, 1};
  const CameraPath along_z = CameraPath::build(spec).value();
  EXPECT_NEAR(glm::distance(along_z.at(5).frame.up, dvec3(1, 0, 0)), 0.0, 1e-12);
}

TEST(Degenerate, TurningVerticalKeepsThePreviousUp) {
  // Level along +X, then an exact vertical segment: up there is the level part's up, projected.
  std::vector<KnotSpec> knots{KnotSpec{{0, 0, 0}, {}, dvec3(10, 0, 0)},
                              KnotSpec{{10, 0, 0}, dvec3(10, 0, 0), dvec3(0, 10, 0)},
                              KnotSpec{{10, 10, 0}, dvec3(0, 10, 0), {}}};
  PathSpec spec;
  spec.duration = 10;
  spec.curve.points = knots;
  const CameraPath path = CameraPath::build(spec).value();
  const CameraSample before = path.at(2), vertical = path.at(8);
  EXPECT_NEAR(glm::distance(before.frame.up, dvec3(0, 1, 0)), 0.0, 1e-12);
  EXPECT_NEAR(glm::distance(vertical.frame.forward, dvec3(0, 1, 0)), 0.0, 1e-12);
  // The previous up (+Y) is parallel too, so the table's last level frame carries it: -X, the
  // direction the camera's up had turned to when it pitched up at the corner.
  EXPECT_TRUE(finite(vertical.frame.up));
  expect_orthonormal(vertical.frame, "vertical");
  EXPECT_NEAR(vertical.frame.up.y, 0.0, 1e-12);
}

TEST(Degenerate, CameraOnTheCenterKeepsItsForward) {
  PathSpec spec = path_through({{-10, 0, 0}, {0, 0, 0}, {10, 0, 0}});
  spec.orientation.mode = OrientationMode::CenterOfInterest;
  spec.orientation.center = {0, 0, 0};
  const CameraPath path = CameraPath::build(spec).value();
  const CameraSample on = path.at(5);  // symmetric path, linear ease: the middle knot at t = 5
  ASSERT_NEAR(glm::length(on.position), 0.0, 1e-9);
  EXPECT_TRUE(finite(on.frame.forward));
  // Just before it the camera looked along +X at the center; it keeps that.
  EXPECT_NEAR(glm::distance(on.frame.forward, dvec3(1, 0, 0)), 0.0, 1e-9);
  // Starting on the center: the first frame uses the tangent.
  spec.orientation.center = {-10, 0, 0};
  EXPECT_NEAR(glm::distance(CameraPath::build(spec).value().at(0).frame.forward, dvec3(1, 0, 0)), 0.0, 1e-12);
}

TEST(Degenerate, CuspUsesTheLimitTangent) {
  // A zero tangent at the middle knot: P' = 0 there. The limit direction leaving it points to the
  // next knot's side of the curve.
  std::vector<KnotSpec> knots{knot(0, 0, 0), KnotSpec{{5, 0, 0}, dvec3(0), dvec3(0)}, knot(5, 0, 5)};
  PathSpec spec;
  spec.duration = 10;
  spec.curve.points = knots;
  for (OrientationMode mode : kAllModes) {
    spec.orientation.mode = mode;
    spec.orientation.center = {100, 50, 0};
    const CameraPath path = CameraPath::build(spec).value();
    const double s = path.arc_length().s_at(1.0);
    const CameraFrame f = path.orientation().frame_at(s, 1.0, 0);
    EXPECT_TRUE(finite(f.forward) && finite(f.up)) << name(mode);
    expect_orthonormal(f, name(mode));
  }
  const auto curve = MotionCurve::from_knots(knots, TangentRule::CatmullRom, false).value();
  // Leaving the cusp, P'(u) ~ P''(0) u with P''(0) = 6 (p1 - p0) - 2 m1 = (0, 0, 30) - 2 m1.
  const dvec3 d2 = curve.segment(1).second_derivative(0);
  EXPECT_NEAR(glm::distance(curve.unit_tangent(1.0), glm::normalize(d2)), 0.0, 1e-12);
}

TEST(Frames, RollTurnsUpTowardRight) {
  PathSpec spec = path_through({{0, 0, 0}, {10, 0, 0}});
  spec.orientation.roll = {{0, 0}, {10, 90}};
  const CameraPath path = CameraPath::build(spec).value();
  const CameraFrame unrolled = CameraPath::build(path_through({{0, 0, 0}, {10, 0, 0}})).value().at(10).frame;
  const CameraFrame rolled = path.at(10).frame;
  EXPECT_NEAR(glm::distance(rolled.up, unrolled.right()), 0.0, 1e-12);
  EXPECT_NEAR(glm::distance(path.at(0).frame.up, dvec3(0, 1, 0)), 0.0, 1e-12);
}

TEST(Frames, PureFunctionOfTime) {
  // Frames never accumulate over the samples asked for: any two sampling grids agree exactly.
  for (OrientationMode mode : kAllModes) {
    PathSpec spec = path_through(helix_points(4, 3, 5, 2), 12);
    spec.orientation.mode = mode;
    spec.orientation.center = {0, 10, 0};
    const CameraPath path = CameraPath::build(spec).value();
    const auto coarse = step_times(12, 100), fine = step_times(12, 1000);
    for (size_t k = 0; k < coarse.size(); ++k) {
      const CameraSample a = path.at(coarse[k]), b = path.at(fine[10 * k]);
      ASSERT_EQ(coarse[k], fine[10 * k]) << "grid times differ at k=" << k;
      EXPECT_EQ(a.frame.up, b.frame.up) << name(mode) << " k=" << k;
      EXPECT_EQ(a.position, b.position) << name(mode) << " k=" << k;
    }
  }
}

// keyed: a closed square of knots, each with its own rotation about +Y (0, 90, 180, 270 degrees).
PathSpec keyed_square() {
  PathSpec spec;
  spec.duration = 8;
  spec.curve.closed = true;
  spec.curve.points = {KnotSpec{{4, 0, 0}, {}, {}}, KnotSpec{{0, 0, 4}, {}, {}}, KnotSpec{{-4, 0, 0}, {}, {}},
                       KnotSpec{{0, 0, -4}, {}, {}}};
  spec.timing.mode = TimingMode::KnotTimes;
  spec.timing.times = {0, 2, 4, 6, 8};
  spec.orientation.mode = OrientationMode::Keyed;
  for (int i = 0; i < 4; ++i) spec.orientation.rotations.push_back(glm::angleAxis(i * pi / 2, dvec3(0, 1, 0)));
  return spec;
}

TEST(Keyed, ExactAtTheKnotsAndSlerpedBetween) {
  const CameraPath path = CameraPath::build(keyed_square()).value();
  for (int i = 0; i < 4; ++i) {
    // At knot i (time 2i) forward is -Z turned by i * 90 degrees about +Y: rounding of sin/cos only.
    const double a = i * pi / 2;
    const CameraSample c = path.at(2.0 * i);
    EXPECT_NEAR(glm::length(c.frame.forward - dvec3(-std::sin(a), 0, -std::cos(a))), 0, 1e-15) << i;
    EXPECT_NEAR(glm::length(c.frame.up - dvec3(0, 1, 0)), 0, 1e-15) << i;
    EXPECT_NEAR(glm::length(c.position - path.spec().curve.points[size_t(i)].p), 0, 1e-14) << i;
  }
  // Halfway in the parameter between knots 0 and 1: 45 degrees (slerp is uniform in angle).
  const CameraFrame half = path.orientation().frame_at(0, 0.5, 0);
  EXPECT_NEAR(glm::length(half.forward - dvec3(-std::sqrt(0.5), 0, -std::sqrt(0.5))), 0, 1e-14);
  // The seam: from knot 3 (270 degrees) back to knot 0 the short way, through 315 degrees.
  const CameraFrame seam = path.orientation().frame_at(0, 3.5, 0);
  EXPECT_NEAR(glm::length(seam.forward - dvec3(std::sqrt(0.5), 0, -std::sqrt(0.5))), 0, 1e-14);
  expect_orthonormal(seam, "seam");
}

TEST(Keyed, NeedsOneRotationPerKnot) {
  PathSpec spec = keyed_square();
  spec.orientation.rotations.pop_back();
  const Result<CameraPath> path = CameraPath::build(spec);
  ASSERT_FALSE(path);
  EXPECT_EQ(path.error().what, "Orientation: keyed needs one rotation per knot");
}

}  // namespace
}  // namespace flythrough
