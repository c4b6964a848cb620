#include "motion/monotone_cubic.h"

#include "motion/interval_search.h"

#include <cmath>

namespace flythrough {

Result<MonotoneCubic> MonotoneCubic::from_keys(std::vector<double> xs, std::vector<double> ys) {
  if (xs.empty() || ys.size() != xs.size()) return fail("", "", "MonotoneCubic: bad keys");
  return MonotoneCubic(std::move(xs), std::move(ys));
}

MonotoneCubic::MonotoneCubic(std::vector<double> xs, std::vector<double> ys) : xs_(std::move(xs)), ys_(std::move(ys)) {
  const size_t n = xs_.size();
  slopes_.assign(n, 0.0);
  if (n == 1) return;
  std::vector<double> secant(n - 1);
  for (size_t i = 0; i + 1 < n; ++i) secant[i] = (ys_[i + 1] - ys_[i]) / (xs_[i + 1] - xs_[i]);
  // Initial slopes: mean of the neighbouring secants, one-sided at the ends; zero where the data
  // stops or turns (a zero secant, or secants of opposite sign), which keeps each piece monotone.
  slopes_[0] = secant[0];
  slopes_[n - 1] = secant[n - 2];
  for (size_t i = 1; i + 1 < n; ++i)
    slopes_[i] = secant[i - 1] * secant[i] <= 0 ? 0.0 : 0.5 * (secant[i - 1] + secant[i]);
  for (size_t i = 0; i + 1 < n; ++i) {
    if (secant[i] == 0) {
      slopes_[i] = slopes_[i + 1] = 0;
      continue;
    }
    const double alpha = slopes_[i] / secant[i], beta = slopes_[i + 1] / secant[i];
    // Fritsch-Carlson: alpha^2 + beta^2 <= 9 is sufficient for monotonicity.
    const double r2 = alpha * alpha + beta * beta;
    if (r2 > 9) {
      const double tau = 3 / std::sqrt(r2);
      slopes_[i] = tau * alpha * secant[i];
      slopes_[i + 1] = tau * beta * secant[i];
    }
  }
}

double MonotoneCubic::operator()(double x) const {
  if (xs_.size() == 1 || x <= xs_.front()) return ys_.front();
  if (x >= xs_.back()) return ys_.back();
  const size_t i = interval_index(xs_, x);
  const double h = xs_[i + 1] - xs_[i], s = (x - xs_[i]) / h;
  // Hermite form around y[i], so a flat piece (equal keys, zero slopes) is exactly flat.
  return ys_[i] + (ys_[i + 1] - ys_[i]) * s * s * (3 - 2 * s) +
         h * s * (1 - s) * ((1 - s) * slopes_[i] - s * slopes_[i + 1]);
}

double MonotoneCubic::derivative(double x) const {
  if (xs_.size() == 1 || x <= xs_.front() || x >= xs_.back()) return 0;
  const size_t i = interval_index(xs_, x);
  const double h = xs_[i + 1] - xs_[i], s = (x - xs_[i]) / h;
  const double s2 = s * s;
  return ((6 * s2 - 6 * s) * ys_[i] + (3 * s2 - 4 * s + 1) * h * slopes_[i] + (-6 * s2 + 6 * s) * ys_[i + 1] +
          (3 * s2 - 2 * s) * h * slopes_[i + 1]) /
         h;
}

}  // namespace flythrough
