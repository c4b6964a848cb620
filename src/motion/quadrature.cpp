#include "motion/quadrature.h"

#include <algorithm>
#include <array>
#include <mutex>
#include <numbers>

namespace flythrough {

namespace {

// Roots of the Legendre polynomial P_n by Newton's method from Chebyshev-like starting points;
// weights 2 / ((1 - x^2) P_n'(x)^2). Converges to machine precision in a handful of steps.
GaussLegendreRule make_rule(int n) {
  GaussLegendreRule rule{n, std::vector<double>(size_t(n)), std::vector<double>(size_t(n))};
  for (int i = 0; i < n; ++i) {
    double x = std::cos(std::numbers::pi * (i + 0.75) / (n + 0.5));
    double dp = 1;
    for (int iteration = 0; iteration < 100; ++iteration) {
      double p0 = 1, p1 = x;
      for (int k = 2; k <= n; ++k) {
        const double pk = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
        p0 = p1;
        p1 = pk;
      }
      if (n == 1) p0 = 1;
      dp = n * (x * p1 - p0) / (x * x - 1);
      const double step = p1 / dp;
      x -= step;
      if (std::abs(step) < 1e-16) break;
    }
    // Recompute the derivative at the converged root for the weight.
    double p0 = 1, p1 = x;
    for (int k = 2; k <= n; ++k) {
      const double pk = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
      p0 = p1;
      p1 = pk;
    }
    dp = n * (x * p1 - p0) / (x * x - 1);
    rule.nodes[size_t(i)] = x;
    rule.weights[size_t(i)] = 2 / ((1 - x * x) * dp * dp);
  }
  std::sort(rule.nodes.begin(), rule.nodes.end());  // nodes are symmetric: weights stay paired
  std::vector<double> w = rule.weights;
  for (int i = 0; i < n; ++i) rule.weights[size_t(i)] = w[size_t(n - 1 - i)];
  return rule;
}

}  // namespace

const GaussLegendreRule& gauss_legendre_rule(int order) {
  static std::array<GaussLegendreRule, kMaxGaussOrder + 1> rules;
  static std::array<std::once_flag, kMaxGaussOrder + 1> once;
  const int n = std::clamp(order, 1, kMaxGaussOrder);
  std::call_once(once[size_t(n)], [n] { rules[size_t(n)] = make_rule(n); });
  return rules[size_t(n)];
}

}  // namespace flythrough
