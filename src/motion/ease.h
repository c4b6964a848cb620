// Ease curves: normalized distance travelled, ease(t) for t in [0, 1], with ease(0) = 0,
// ease(1) = 1, continuous with a continuous first derivative. Arc-length timing is
// s(t) = L * ease(t / duration). Each family is one function with its formula.
//
//   Result<Ease> ease = Ease::from_spec(spec.timing.ease);
//   double fraction = (*ease)(0.25);   // share of the path covered a quarter of the way in
#pragma once

#include "base/error.h"
#include "motion/path_spec.h"

#include <vector>

namespace flythrough {

// (sin(pi t - pi/2) + 1) / 2
double ease_sine(double t);

// Sine ease-in to k1, constant speed to k2, sine ease-out, normalized by
// f = k1 2/pi + (k2 - k1) + (1 - k2) 2/pi:
//   t < k1:        k1 (2/pi) (sin(t/k1 pi/2 - pi/2) + 1) / f
//   k1 <= t <= k2: (k1 2/pi + t - k1) / f
//   t > k2:        (k1 2/pi + k2 - k1 + (1 - k2)(2/pi) sin((t - k2)/(1 - k2) pi/2)) / f
double ease_sine_line_sine(double t, double k1, double k2);

// Constant acceleration to t1, constant speed v0 = 2 / (1 + t2 - t1), constant deceleration:
//   t < t1:        v0 t^2 / (2 t1)
//   t1 <= t <= t2: v0 t1/2 + v0 (t - t1)
//   t > t2:        v0 t1/2 + v0 (t2 - t1) + (v0 - v0 (t - t2) / (2 (1 - t2))) (t - t2)
// (The lecture notes' last piece drops the middle distance v0 (t2 - t1); this one ends at 1.)
double ease_parabolic(double t, double t1, double t2);

// The ease of a piecewise-linear velocity curve v(t) through `samples` (t from 0 to 1, v >= 0):
// ease(t) = integral_0^t v / integral_0^1 v, so the distance travelled is exactly the path length.
class VelocityEase {
 public:
  // Fewer than two samples, or no distance travelled, is an Error.
  static Result<VelocityEase> from_samples(std::vector<ScalarKey> samples);
  double operator()(double t) const;
  double speed(double t) const;  // d ease / dt

 private:
  VelocityEase() = default;

  std::vector<ScalarKey> samples_;
  std::vector<double> cumulative_;  // integral of v from 0 to samples_[i].t
};

// Any of the families, chosen by a path's EaseSpec.
class Ease {
 public:
  // An Error only for a velocity ease that VelocityEase::from_samples refuses.
  static Result<Ease> from_spec(const EaseSpec& spec);
  double operator()(double t) const;  // t clamped into [0, 1]

 private:
  EaseSpec spec_;
  std::vector<VelocityEase> velocity_;  // holds one when kind == Velocity
};

}  // namespace flythrough
