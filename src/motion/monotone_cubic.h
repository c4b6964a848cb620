// MonotoneCubic: the Fritsch-Carlson monotone cubic interpolant through (x[i], y[i]): no overshoot
// between keys, held constant before the first and after the last key. Used for time as a motion
// curve (param(t) in knot-times mode) and for the fov and roll keys.
//
//   Result<MonotoneCubic> u_of_t = MonotoneCubic::from_keys({0, 2, 5}, {0, 1, 2});
//   double u = (*u_of_t)(3.0);   // between 1 and 2, never decreasing in t
#pragma once

#include "base/error.h"

#include <vector>

namespace flythrough {

class MonotoneCubic {
 public:
  // xs strictly increasing (callers validate); no keys, or sizes that differ, is an Error.
  static Result<MonotoneCubic> from_keys(std::vector<double> xs, std::vector<double> ys);
  double operator()(double x) const;
  double derivative(double x) const;
  const std::vector<double>& slopes() const { return slopes_; }

 private:
  MonotoneCubic(std::vector<double> xs, std::vector<double> ys);  // checked by from_keys

  std::vector<double> xs_, ys_, slopes_;
};

}  // namespace flythrough
