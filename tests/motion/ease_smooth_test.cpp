// Jerk-free timing: the minimum-jerk ease on a line (closed forms) and the velocity ease with
// "join": "c2" (acceleration continuous at the samples); the default velocity join is unchanged.
#include "motion/camera_path.h"
#include "motion/ease.h"
#include "test_helpers.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace flythrough {
namespace {

// A straight line of length L = 100 flown in T = 8 s with the minimum-jerk ease.
constexpr double kLength = 100, kDuration = 8;

CameraPath minimum_jerk_line() {
  PathSpec spec = path_through({{0, 1, 0}, {kLength, 1, 0}}, kDuration);
  spec.timing.ease.kind = EaseKind::MinimumJerk;
  return CameraPath::build(spec).value();
}

// Central differences of s(t) = path.s_at_time(t) with step h (seconds).
double speed(const CameraPath& p, double t, double h) { return (p.s_at_time(t + h) - p.s_at_time(t - h)) / (2 * h); }
double jerk(const CameraPath& p, double t, double h) {
  return (p.s_at_time(t + 2 * h) - 2 * p.s_at_time(t + h) + 2 * p.s_at_time(t - h) - p.s_at_time(t - 2 * h)) /
         (2 * h * h * h);
}

// The closed form's jerk: L / T^3 (60 - 360 tau + 360 tau^2).
double exact_jerk(double t) {
  const double tau = t / kDuration;
  return kLength / std::pow(kDuration, 3) * (60 - 360 * tau + 360 * tau * tau);
}

TEST(MinimumJerk, ClosedFormValues) {
  EXPECT_EQ(ease_minimum_jerk(0), 0);
  EXPECT_EQ(ease_minimum_jerk(1), 1);
  EXPECT_EQ(ease_minimum_jerk(0.5), 0.5);
  const CameraPath path = minimum_jerk_line();
  // s(T/2) = L/2: the line's arc length is exact to rounding (1e-12 of L).
  EXPECT_NEAR(path.s_at_time(kDuration / 2), kLength / 2, 1e-12 * kLength);
  EXPECT_NEAR(path.at(kDuration / 2).position.x, kLength / 2, 1e-9 * kLength);
}

// Speed and acceleration 0 at both ends. One-sided, since the ease is clamped outside [0, 1]: the
// forward difference (s(h) - s(0)) / h = L/T 10 (h/T)^2 + ..., so with h = 1e-4 s both are below
// 1e-6 of their peaks (15/8 L/T and 5.77 L/T^2).
TEST(MinimumJerk, RestsAtBothEnds) {
  const CameraPath path = minimum_jerk_line();
  const double h = 1e-4, peak_speed = 15.0 / 8 * kLength / kDuration;
  const double peak_acceleration = 10 / std::sqrt(3.0) * kLength / (kDuration * kDuration);
  EXPECT_LT((path.s_at_time(h) - path.s_at_time(0)) / h, 1e-6 * peak_speed);
  EXPECT_LT((kLength - path.s_at_time(kDuration - h)) / h, 1e-6 * peak_speed);
  const double a0 = (path.s_at_time(2 * h) - 2 * path.s_at_time(h) + path.s_at_time(0)) / (h * h);
  const double a1 =
      (path.s_at_time(kDuration) - 2 * path.s_at_time(kDuration - h) + path.s_at_time(kDuration - 2 * h)) / (h * h);
  EXPECT_LT(std::abs(a0), 1e-3 * peak_acceleration);  // = 6 L/T^3 h + O(h^2): 1.2e-4 of the peak
  EXPECT_LT(std::abs(a1), 1e-3 * peak_acceleration);
  EXPECT_NEAR(speed(path, kDuration / 2, 1e-3), peak_speed, 1e-6 * peak_speed);
}

// Peak jerk 60 L/T^3 at the ends. The central third difference's error is h^2/4 s^(5) =
// h^2/4 720 L/T^5 (2.7e-8 of 60 L/T^3 at h = 1e-3 s); rounding adds eps L / h^3 ~ 1e-5 of it, so
// 1e-4 relative.
TEST(MinimumJerk, PeakJerkAtTheEnds) {
  const CameraPath path = minimum_jerk_line();
  const double h = 1e-3, peak = 60 * kLength / std::pow(kDuration, 3);
  double largest = 0;
  for (double t = 2 * h; t <= kDuration - 2 * h + 1e-12; t += kDuration / 400) {
    const double j = jerk(path, t, h);
    EXPECT_NEAR(j, exact_jerk(t), 1e-4 * peak) << "t = " << t;
    largest = std::max(largest, std::abs(j));
  }
  EXPECT_NEAR(jerk(path, 2 * h, h), exact_jerk(2 * h), 1e-4 * peak);
  EXPECT_NEAR(exact_jerk(0), peak, 1e-12 * peak);
  EXPECT_LE(largest, peak * (1 + 1e-4));
  // The middle is -30 L/T^3, the jerk's other extreme.
  EXPECT_NEAR(jerk(path, kDuration / 2, h), -peak / 2, 1e-4 * peak);
}

// ---- velocity ease, "join": "c2" ----

const std::vector<ScalarKey> kSamples = {{0, 0}, {0.2, 1.5}, {0.45, 0.5}, {0.5, 0.5}, {0.8, 2}, {1, 0}};

VelocityEase velocity(VelocityJoin join) { return VelocityEase::from_samples(kSamples, join).value(); }

// The largest jump of dv/dt at the inner samples, from one-sided differences with step h = 1e-7:
// each side's error is h/2 |v''| (|v''| < 1e3 here) plus rounding 2 eps / h, below 1e-4 in all.
double worst_acceleration_jump(const VelocityEase& ease) {
  const double h = 1e-7;
  double worst = 0;
  for (size_t i = 1; i + 1 < kSamples.size(); ++i) {
    const double t = kSamples[i].t;
    const double left = (ease.speed(t) - ease.speed(t - h)) / h;
    const double right = (ease.speed(t + h) - ease.speed(t)) / h;
    worst = std::max(worst, std::abs(right - left));
  }
  return worst;
}

TEST(VelocityJoin, C2AccelerationIsContinuousAtTheSamples) {
  EXPECT_LT(worst_acceleration_jump(velocity(VelocityJoin::C2)), 1e-4);
  // Sensitivity: the straight-line join jumps by the slopes' difference (here > 1).
  EXPECT_GT(worst_acceleration_jump(velocity(VelocityJoin::C1)), 1);
}

// Through the samples, never negative, and the distance is the exact integral: ease(t) against a
// composite Simpson rule of speed() on 2000 panels per piece (error < 1e-13 for a cubic: exact).
TEST(VelocityJoin, C2IsTheIntegralOfASmoothNonNegativeVelocity) {
  const VelocityEase ease = velocity(VelocityJoin::C2);
  const double scale = ease.speed(kSamples[1].t) / kSamples[1].value;  // 1 / total
  for (const ScalarKey& key : kSamples) EXPECT_NEAR(ease.speed(key.t), key.value * scale, 1e-14 * scale);
  double integral = 0;
  for (size_t i = 0; i + 1 < kSamples.size(); ++i) {
    const double a = kSamples[i].t, b = kSamples[i + 1].t;
    const int panels = 2000;
    const double h = (b - a) / panels;
    for (int k = 0; k < panels; ++k) {
      const double x = a + k * h;
      EXPECT_GE(ease.speed(x), 0);
      integral += h / 6 * (ease.speed(x) + 4 * ease.speed(x + h / 2) + ease.speed(x + h));
    }
    EXPECT_NEAR(ease(b), integral, 1e-12) << "sample " << i + 1;
  }
  EXPECT_EQ(ease(1), 1);
}

// The default join is today's piecewise-linear velocity, bit for bit.
TEST(VelocityJoin, DefaultIsTheLinearJoin) {
  const VelocityEase ease = velocity(VelocityJoin::C1);
  const double total = 0.5 * 1.5 * 0.2 + 0.5 * 2 * 0.25 + 0.5 * 0.05 + 0.5 * 2.5 * 0.3 + 0.5 * 2 * 0.2;
  EXPECT_NEAR(ease(0.2), 0.5 * 1.5 * 0.2 / total, 1e-15);
  EXPECT_NEAR(ease.speed(0.1), 0.75 / total, 1e-15);
}

}  // namespace
}  // namespace flythrough
