#include "motion/ease.h"

#include "motion/interval_search.h"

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

namespace {
constexpr auto key_time = [](const ScalarKey& key) { return key.t; };
}  // namespace

Result<VelocityEase> VelocityEase::from_samples(std::vector<ScalarKey> samples) {
  if (samples.size() < 2) return fail("", "", "VelocityEase: needs two samples");
  VelocityEase ease;
  ease.samples_ = std::move(samples);
  ease.cumulative_.push_back(0);
  for (size_t i = 1; i < ease.samples_.size(); ++i) {
    const auto& a = ease.samples_[i - 1];
    const auto& b = ease.samples_[i];
    ease.cumulative_.push_back(ease.cumulative_.back() + 0.5 * (a.value + b.value) * (b.t - a.t));
  }
  if (!(ease.cumulative_.back() > 0)) return fail("", "", "VelocityEase: zero total distance");
  return ease;
}

double VelocityEase::speed(double t) const {
  t = std::clamp(t, samples_.front().t, samples_.back().t);
  const size_t j = interval_index(samples_, t, key_time);
  const auto& a = samples_[j];
  const auto& b = samples_[j + 1];
  const double v = a.value + (b.value - a.value) * (t - a.t) / (b.t - a.t);
  return v / cumulative_.back();
}

double VelocityEase::operator()(double t) const {
  t = std::clamp(t, samples_.front().t, samples_.back().t);
  const size_t j = interval_index(samples_, t, key_time);
  const auto& a = samples_[j];
  const auto& b = samples_[j + 1];
  const double dt = t - a.t;
  const double slope = (b.value - a.value) / (b.t - a.t);
  // Exact integral of the linear piece from a.t to t.
  const double partial = a.value * dt + 0.5 * slope * dt * dt;
  return std::min(1.0, (cumulative_[j] + partial) / cumulative_.back());
}

Result<Ease> Ease::from_spec(const EaseSpec& spec) {
  Ease ease;
  ease.spec_ = spec;
  if (spec.kind == EaseKind::Velocity) {
    Result<VelocityEase> velocity = VelocityEase::from_samples(spec.velocity);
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
  }
  return t;
}

}  // namespace flythrough
