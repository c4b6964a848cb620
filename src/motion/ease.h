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

// Minimum jerk (Flash and Hogan 1985): 10 t^3 - 15 t^4 + 6 t^5, zero speed and acceleration at both
// ends; the profile of least integrated squared jerk between two rests.
double ease_minimum_jerk(double t);

// The ease of a piecewise-linear velocity curve v(t) through `samples` (t from 0 to 1, v >= 0):
// ease(t) = integral_0^t v / integral_0^1 v, so the distance travelled is exactly the path length.
// VelocityJoin::C2 joins the samples by the monotone cubic through them instead (monotone_cubic.h):
// v is C1, so the acceleration is continuous at the samples, and v stays between neighbouring
// samples (never below 0).
class VelocityEase {
 public:
  // Fewer than two samples, or no distance travelled, is an Error.
  static Result<VelocityEase> from_samples(std::vector<ScalarKey> samples, VelocityJoin join = VelocityJoin::C1);
  double operator()(double t) const;
  double speed(double t) const;  // d ease / dt

 private:
  VelocityEase() = default;

  double partial(size_t j, double t) const;  // integral of v from samples_[j].t to t

  std::vector<ScalarKey> samples_;
  std::vector<double> slopes_;      // dv/dt at the samples; all zero for VelocityJoin::C1 (unused)
  bool cubic_ = false;              // VelocityJoin::C2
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
