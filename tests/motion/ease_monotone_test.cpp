#include "motion/ease.h"
#include "motion/monotone_cubic.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <random>

namespace flythrough {
namespace {

using std::numbers::pi;

struct NamedEase {
  std::string name;
  std::function<double(double)> f;
};

std::vector<NamedEase> all_eases() {
  std::vector<NamedEase> all;
  all.push_back({"linear", [](double t) { return Ease::from_spec({}).value()(t); }});
  all.push_back({"sine", ease_sine});
  for (auto [k1, k2] : {std::pair{0.2, 0.8}, {0.05, 0.1}, {0.5, 0.9}})
    all.push_back({"sine-line-sine " + std::to_string(k1) + "," + std::to_string(k2),
                   [k1, k2](double t) { return ease_sine_line_sine(t, k1, k2); }});
  for (auto [t1, t2] : {std::pair{0.2, 0.8}, {0.3, 0.3}, {0.01, 0.99}})
    all.push_back({"parabolic " + std::to_string(t1) + "," + std::to_string(t2),
                   [t1, t2](double t) { return ease_parabolic(t, t1, t2); }});
  EaseSpec velocity;
  velocity.kind = EaseKind::Velocity;
  velocity.velocity = {{0, 0}, {0.3, 2}, {0.5, 0}, {0.6, 0}, {1, 1}};
  all.push_back({"velocity", [e = Ease::from_spec(velocity).value()](double t) { return e(t); }});
  velocity.join = VelocityJoin::C2;
  all.push_back({"velocity c2", [e = Ease::from_spec(velocity).value()](double t) { return e(t); }});
  all.push_back({"minimum-jerk", ease_minimum_jerk});
  return all;
}

TEST(Ease, EndsAtZeroAndOneAndNeverGoesBack) {
  for (const auto& ease : all_eases()) {
    EXPECT_NEAR(ease.f(0), 0.0, 1e-15) << ease.name;
    EXPECT_NEAR(ease.f(1), 1.0, 1e-15) << ease.name;
    double previous = 0;
    for (int i = 0; i <= 10000; ++i) {
      const double v = ease.f(i / 10000.0);
      EXPECT_GE(v, previous - 1e-15) << ease.name << " t=" << i / 10000.0;
      previous = v;
    }
  }
}

TEST(Ease, ContinuousFirstDerivative) {
  // Central differences on both sides of every point; a jump in slope shows as a gap far above
  // the O(h^2) difference error (h = 1e-6, values O(1): error ~1e-6 with curvature up to ~100).
  const double h = 1e-6;
  for (const auto& ease : all_eases()) {
    for (int i = 1; i < 1000; ++i) {
      const double t = i / 1000.0;
      const double left = (ease.f(t) - ease.f(t - h)) / h, right = (ease.f(t + h) - ease.f(t)) / h;
      EXPECT_NEAR(left, right, 5e-4) << ease.name << " t=" << t;
    }
  }
}

TEST(Ease, ClosedForms) {
  EXPECT_NEAR(ease_sine(0.5), 0.5, 1e-15);
  EXPECT_NEAR(ease_sine(0.25), (std::sin(-pi / 4) + 1) / 2, 1e-15);
  // Sine-line-sine: the middle is a line of slope 1/f.
  const double k1 = 0.2, k2 = 0.8, f = k1 * 2 / pi + (k2 - k1) + (1 - k2) * 2 / pi;
  EXPECT_NEAR(ease_sine_line_sine(0.5, k1, k2), (k1 * 2 / pi + 0.5 - k1) / f, 1e-15);
  EXPECT_NEAR((ease_sine_line_sine(0.6, k1, k2) - ease_sine_line_sine(0.4, k1, k2)) / 0.2, 1 / f, 1e-12);
  // Parabolic: distance at t1 is v0 t1 / 2, speed in the middle is v0 = 2 / (1 + t2 - t1).
  const double t1 = 0.2, t2 = 0.8, v0 = 2 / (1 + t2 - t1);
  EXPECT_NEAR(ease_parabolic(t1, t1, t2), v0 * t1 / 2, 1e-15);
  EXPECT_NEAR(ease_parabolic(t2, t1, t2), v0 * t1 / 2 + v0 * (t2 - t1), 1e-15);
  EXPECT_NEAR(ease_parabolic(0.1, t1, t2), v0 * 0.01 / (2 * t1), 1e-15);
}

TEST(Ease, ParabolicFixesTheNotesLastPiece) {
  // The notes' third piece, v0 t1/2 + (v0 - v0 (t-t2)/(1-t2)/2)(t - t2), ends at 0.25 for these.
  const double t1 = 0.2, t2 = 0.8, v0 = 2 / (1 + t2 - t1);
  const double notes_end = v0 * t1 / 2 + (v0 - v0 * (1 - t2) / (1 - t2) / 2) * (1 - t2);
  EXPECT_NEAR(notes_end, 0.25, 1e-12);
  EXPECT_NEAR(ease_parabolic(1.0, t1, t2), 1.0, 1e-15);
}

TEST(Ease, VelocityIntegratesExactly) {
  // v = 2t on [0, 1]: ease = t^2 exactly.
  EaseSpec spec;
  spec.kind = EaseKind::Velocity;
  spec.velocity = {{0, 0}, {1, 2}};
  const Ease ease = Ease::from_spec(spec).value();
  for (double t : {0.0, 0.1, 0.33, 0.5, 0.9, 1.0}) EXPECT_NEAR(ease(t), t * t, 1e-15) << "t=" << t;
  // A stop: zero speed between 0.4 and 0.6 holds the distance.
  spec.velocity = {{0, 1}, {0.4, 1}, {0.4000001, 0}, {0.6, 0}, {0.6000001, 1}, {1, 1}};
  const Ease stop = Ease::from_spec(spec).value();
  EXPECT_NEAR(stop(0.45), stop(0.55), 1e-15);
  // Constant relative speed is linear whatever its level: the distance is always the path length.
  spec.velocity = {{0, 7}, {1, 7}};
  EXPECT_NEAR(Ease::from_spec(spec).value()(0.3), 0.3, 1e-15);
}

TEST(MonotoneCubic, InterpolatesHoldsAndNeverOvershoots) {
  const std::vector<double> xs{0, 1, 2, 3, 4, 5}, ys{0, 0, 1, 1.1, 5, 5};
  const MonotoneCubic m = MonotoneCubic::from_keys(xs, ys).value();
  for (size_t i = 0; i < xs.size(); ++i) EXPECT_DOUBLE_EQ(m(xs[i]), ys[i]);
  EXPECT_EQ(m(-3), 0.0);
  EXPECT_EQ(m(99), 5.0);
  double previous = -1;
  for (int i = 0; i <= 5000; ++i) {
    const double x = 5.0 * i / 5000, y = m(x);
    EXPECT_GE(y, previous) << "x=" << x;  // monotone data gives a monotone curve
    // No overshoot: between keys the value stays within the keys' values.
    const size_t k = std::min<size_t>(size_t(x), 4);
    EXPECT_GE(y, std::min(ys[k], ys[k + 1]) - 1e-15) << "x=" << x;
    EXPECT_LE(y, std::max(ys[k], ys[k + 1]) + 1e-15) << "x=" << x;
    previous = y;
  }
  // Flat pieces stay flat: a zero secant forces zero slopes at both of its ends.
  EXPECT_EQ(m(0.5), 0.0);
  EXPECT_EQ(m(4.5), 5.0);
}

TEST(MonotoneCubic, FritschCarlsonConstraint) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> step(0.01, 3), rise(0, 5);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<double> xs{0}, ys{0};
    for (int i = 0; i < 8; ++i) {
      xs.push_back(xs.back() + step(rng));
      ys.push_back(ys.back() + (i % 3 == 0 ? 0 : rise(rng)));
    }
    const MonotoneCubic m = MonotoneCubic::from_keys(xs, ys).value();
    for (size_t i = 0; i + 1 < xs.size(); ++i) {
      const double secant = (ys[i + 1] - ys[i]) / (xs[i + 1] - xs[i]);
      if (secant == 0) continue;
      const double a = m.slopes()[i] / secant, b = m.slopes()[i + 1] / secant;
      EXPECT_LE(a * a + b * b, 9 + 1e-9) << "trial " << trial << " piece " << i;
    }
    for (int k = 1; k < 2000; ++k) {
      const double x = xs.back() * k / 2000;
      EXPECT_GE(m.derivative(x), -1e-12) << "trial " << trial << " x=" << x;
    }
  }
}

TEST(MonotoneCubic, InitialSlopesAreMeanSecants) {
  // Keys where the limiter does not bite: interior slope = mean of the neighbouring secants.
  const MonotoneCubic m = MonotoneCubic::from_keys({0, 1, 3}, {0, 1, 2}).value();
  EXPECT_DOUBLE_EQ(m.slopes()[0], 1.0);
  EXPECT_DOUBLE_EQ(m.slopes()[1], 0.75);
  EXPECT_DOUBLE_EQ(m.slopes()[2], 0.5);
}

}  // namespace
}  // namespace flythrough
