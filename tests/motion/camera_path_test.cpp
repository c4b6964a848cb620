#include "motion/camera_path.h"

#include "test_helpers.h"

#include <gtest/gtest.h>

#include <cmath>

namespace flythrough {
namespace {

TEST(FrameGrid, CountsFramesLikeTheRenderer) {
  EXPECT_EQ(frame_count(1, 30, false), 31);       // both ends
  EXPECT_EQ(frame_count(1, 30, true), 30);        // a loop leaves out t = duration
  EXPECT_EQ(frame_count(10, 29.97, false), 300);  // floor(299.7) + 1
  EXPECT_EQ(frame_count(10, 29.97, true), 300);   // last frame is not on t = duration
  // 0.1 * 30 is 3.0000000000000004 and 0.7 * 30 is 20.999999999999996: the 1e-9 slack.
  EXPECT_EQ(frame_count(0.7, 30, false), 22);
  EXPECT_EQ(frame_count(0.7, 30, true), 21);
  const auto times = frame_times(2, 4, false);
  ASSERT_EQ(times.size(), 9u);
  for (size_t k = 0; k < times.size(); ++k) EXPECT_EQ(times[k], k / 4.0);
}

TEST(FrameGrid, StepsIncludeBothEnds) {
  const auto times = step_times(3, 4);
  ASSERT_EQ(times.size(), 5u);
  EXPECT_EQ(times.front(), 0.0);
  EXPECT_EQ(times.back(), 3.0);
  EXPECT_EQ(times[2], 1.5);
}

TEST(Timing, LinearArcLengthIsConstantSpeed) {
  PathSpec spec = path_through({{0, 0, 0}, {1, 5, 0}, {8, 5, 2}, {9, -3, 4}}, 8);
  spec.curve.type = TangentRule::Chordal;
  const CameraPath path = CameraPath::build(spec).value();
  const double L = path.length();
  for (int k = 0; k <= 80; ++k) {
    const double t = 0.1 * k;
    const CameraSample c = path.at(t);
    // s = L t / duration by construction; param inverts it to 1e-12 L (the default contract).
    EXPECT_NEAR(c.s, L * t / 8, 1e-12 * L) << "t=" << t;
    EXPECT_NEAR(path.arc_length().s_at(c.param), c.s, 1e-11 * L) << "t=" << t;
  }
}

TEST(Timing, EasedArcLengthFollowsTheEase) {
  PathSpec spec = path_through({{0, 0, 0}, {10, 0, 0}, {10, 0, 10}}, 4);
  spec.timing.ease.kind = EaseKind::Sine;
  const CameraPath path = CameraPath::build(spec).value();
  EXPECT_NEAR(path.at(1).s, path.length() * (std::sin(M_PI * 0.25 - M_PI / 2) + 1) / 2, 1e-12 * path.length());
  EXPECT_NEAR(path.at(2).s, path.length() / 2, 1e-12 * path.length());
}

TEST(Timing, KnotTimesHitEveryKnotAndNeverGoBack) {
  PathSpec spec = path_through({{0, 0, 0}, {10, 0, 0}, {10, 0, 1}, {30, 0, 1}}, 9);
  spec.timing.mode = TimingMode::KnotTimes;
  spec.timing.times = {0, 1, 7, 9};
  const CameraPath path = CameraPath::build(spec).value();
  for (size_t i = 0; i < spec.timing.times.size(); ++i) {
    const CameraSample c = path.at(spec.timing.times[i]);
    EXPECT_NEAR(c.param, double(i), 1e-12) << "knot " << i;
    EXPECT_NEAR(glm::distance(c.position, spec.curve.points[i].p), 0.0, 1e-12) << "knot " << i;
  }
  double previous_s = -1;
  for (int k = 0; k <= 900; ++k) {
    const CameraSample c = path.at(0.01 * k);
    EXPECT_GE(c.s, previous_s) << "t=" << 0.01 * k;
    previous_s = c.s;
  }
}

TEST(Timing, ClosedKnotTimesReturnToTheStart) {
  PathSpec spec = path_through({{0, 0, 0}, {10, 0, 0}, {5, 0, 8}}, 6, true);
  spec.timing.mode = TimingMode::KnotTimes;
  spec.timing.times = {0, 2, 3, 6};
  const CameraPath path = CameraPath::build(spec).value();
  EXPECT_NEAR(path.at(6).param, 3.0, 1e-12);
  EXPECT_NEAR(glm::distance(path.at(6).position, dvec3(0)), 0.0, 1e-12);
  EXPECT_NEAR(path.at(6).s, path.length(), 1e-12 * path.length());
}

TEST(Fov, ConstantOrKeyedAndHeld) {
  PathSpec spec = path_through({{0, 0, 0}, {10, 0, 0}}, 10);
  spec.fov = 45;
  EXPECT_EQ(CameraPath::build(spec).value().at(3).fov_deg, 45);
  spec.fov_keys = {{2, 30}, {4, 60}, {8, 50}};
  const CameraPath path = CameraPath::build(spec).value();
  EXPECT_EQ(path.at(0).fov_deg, 30);  // held before the first key
  EXPECT_EQ(path.at(4).fov_deg, 60);
  EXPECT_EQ(path.at(10).fov_deg, 50);  // held after the last
  for (int k = 0; k <= 100; ++k) {
    const double fov = path.at(0.1 * k).fov_deg;
    EXPECT_GE(fov, 30);  // monotone cubic: no overshoot past the keys
    EXPECT_LE(fov, 60);
  }
}

TEST(Scale, TinyAndHugePathsGiveTheSameFramesAndNoNaN) {
  const std::vector<dvec3> unit{{0, 0, 0}, {1, 0.5, 0}, {2, 0.5, 1}, {2, 2, 2}, {0, 1, 3}};
  for (OrientationMode mode : {OrientationMode::Follow, OrientationMode::Frenet, OrientationMode::RotationMinimizing,
                               OrientationMode::LookAhead, OrientationMode::CenterOfInterest}) {
    PathSpec base = path_through(unit, 5);
    base.orientation.mode = mode;
    base.orientation.center = {1, 5, 1};
    const CameraPath reference = CameraPath::build(base).value();
    for (double scale : {1e-80, 1e-20, 1e20, 1e80}) {
      PathSpec spec = base;
      for (auto& k : spec.curve.points) k.p *= scale;
      spec.orientation.center *= scale;
      const CameraPath path = CameraPath::build(spec).value();
      for (int k = 0; k <= 50; ++k) {
        const double t = 0.1 * k;
        const CameraSample a = reference.at(t), b = path.at(t);
        ASSERT_TRUE(std::isfinite(b.s) && std::isfinite(b.frame.up.x) && std::isfinite(b.frame.forward.y))
            << "scale " << scale << " t=" << t;
        // Everything is relative, so the scaled path is the same motion, to rounding.
        EXPECT_NEAR(b.s / scale, a.s, 1e-9 * reference.length()) << "scale " << scale;
        EXPECT_NEAR(glm::distance(a.frame.forward, b.frame.forward), 0.0, 1e-9) << "scale " << scale << " t=" << t;
        EXPECT_NEAR(glm::distance(a.frame.up, b.frame.up), 0.0, 1e-9) << "scale " << scale << " t=" << t;
      }
    }
  }
}

}  // namespace
}  // namespace flythrough
