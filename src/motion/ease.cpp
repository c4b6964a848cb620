#include "motion/ease.h"

#include "motion/interval_search.h"
#include "motion/monotone_cubic.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace flythrough {

using std::numbers::pi;

double ease_sine(double t) { return (std::sin(pi * t - pi / 2) + 1) / 2; }

double ease_sine_line_sine(double t, double k1, double k2) {
  const double f = k1 * 2 / pi + (k2 - k1) + (1 - k2) * 2 / pi;
  if (t < k1) return k1 * (2 / pi) * (std::sin(t / k1 * pi / 2 - pi / 2) + 1) / f;
  if (t <= k2) return (k1 * 2 / pi + t - k1) / f;
  return (k1 * 2 / pi + k2 - k1 + (1 - k2) * (2 / pi) * std::sin((t - k2) / (1 - k2) * pi / 2)) / f;
}

double ease_parabolic(double t, double t1, double t2) {
  const double v0 = 2 / (1 + t2 - t1);
  if (t < t1) return v0 * t * t / (2 * t1);
  if (t <= t2) return v0 * t1 / 2 + v0 * (t - t1);
  return v0 * t1 / 2 + v0 * (t2 - t1) + (v0 - v0 * (t - t2) / (2 * (1 - t2))) * (t - t2);
}

double ease_minimum_jerk(double t) { return t * t * t * (10 + t * (-15 + 6 * t)); }

namespace {
constexpr auto key_time = [](const ScalarKey& key) { return key.t; };
}  // namespace

Result<VelocityEase> VelocityEase::from_samples(std::vector<ScalarKey> samples, VelocityJoin join) {
  if (samples.size() < 2) return fail("", "", "VelocityEase: needs two samples");
  VelocityEase ease;
  ease.samples_ = std::move(samples);
  ease.slopes_.assign(ease.samples_.size(), 0.0);
  ease.cubic_ = join == VelocityJoin::C2;
  if (ease.cubic_) {
    std::vector<double> ts, vs;
    for (const ScalarKey& key : ease.samples_) {
      ts.push_back(key.t);
      vs.push_back(key.value);
    }
    Result<MonotoneCubic> cubic = MonotoneCubic::from_keys(std::move(ts), std::move(vs));
    if (!cubic) return fail(cubic.error());
    ease.slopes_ = cubic->slopes();
  }
  ease.cumulative_.push_back(0);
  for (size_t i = 1; i < ease.samples_.size(); ++i) {
    const auto& a = ease.samples_[i - 1];
    const auto& b = ease.samples_[i];
    const double piece = ease.cubic_ ? ease.partial(i - 1, b.t) : 0.5 * (a.value + b.value) * (b.t - a.t);
    ease.cumulative_.push_back(ease.cumulative_.back() + piece);
  }
  if (!(ease.cumulative_.back() > 0)) return fail("", "", "VelocityEase: zero total distance");
  return ease;
}

double VelocityEase::partial(size_t j, double t) const {
  const auto& a = samples_[j];
  const auto& b = samples_[j + 1];
  const double dt = t - a.t;
  if (!cubic_) {
    // Exact integral of the linear piece from a.t to t.
    const double slope = (b.value - a.value) / (b.t - a.t);
    return a.value * dt + 0.5 * slope * dt * dt;
  }
  // Exact integral of the Hermite cubic v = y0 H00 + h m0 H10 + y1 H01 + h m1 H11 over [0, s] in s.
  const double h = b.t - a.t, s = dt / h, s2 = s * s, s3 = s2 * s, s4 = s3 * s;
  return h * (a.value * (s - s3 + s4 / 2) + h * slopes_[j] * (s4 / 4 - 2 * s3 / 3 + s2 / 2) + b.value * (s3 - s4 / 2) +
              h * slopes_[j + 1] * (s4 / 4 - s3 / 3));
}

double VelocityEase::speed(double t) const {
  t = std::clamp(t, samples_.front().t, samples_.back().t);
  const size_t j = interval_index(samples_, t, key_time);
  const auto& a = samples_[j];
  const auto& b = samples_[j + 1];
  if (!cubic_) return (a.value + (b.value - a.value) * (t - a.t) / (b.t - a.t)) / cumulative_.back();
  const double h = b.t - a.t, s = (t - a.t) / h;
  const double v = a.value * (1 + s * s * (2 * s - 3)) + h * slopes_[j] * s * (1 - s) * (1 - s) +
                   b.value * s * s * (3 - 2 * s) + h * slopes_[j + 1] * s * s * (s - 1);
  return v / cumulative_.back();
}

double VelocityEase::operator()(double t) const {
  t = std::clamp(t, samples_.front().t, samples_.back().t);
  const size_t j = interval_index(samples_, t, key_time);
  return std::min(1.0, (cumulative_[j] + partial(j, t)) / cumulative_.back());
}

Result<Ease> Ease::from_spec(const EaseSpec& spec) {
  Ease ease;
  ease.spec_ = spec;
  if (spec.kind == EaseKind::Velocity) {
    Result<VelocityEase> velocity = VelocityEase::from_samples(spec.velocity, spec.join);
    if (!velocity) return fail(velocity.error());
    ease.velocity_.push_back(std::move(*velocity));
  }
  return ease;
}

double Ease::operator()(double t) const {
  t = std::clamp(t, 0.0, 1.0);
  switch (spec_.kind) {
    case EaseKind::Linear: return t;
    case EaseKind::Sine: return ease_sine(t);
    case EaseKind::SineLineSine: return ease_sine_line_sine(t, spec_.k1, spec_.k2);
    case EaseKind::Parabolic: return ease_parabolic(t, spec_.t1, spec_.t2);
    case EaseKind::Velocity: return velocity_.front()(t);
    case EaseKind::MinimumJerk: return ease_minimum_jerk(t);
  }
  return t;
}

}  // namespace flythrough
