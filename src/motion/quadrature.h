// Gauss-Legendre quadrature: fixed order n (exact for polynomials of degree 2n - 1) and adaptive
// with error control. Nodes and weights are computed once per order, to full double precision.
//
//   const GaussLegendreRule& rule = gauss_legendre_rule(8);
//   double area = integrate(rule, [](double x) { return x * x; }, 0.0, 1.0);   // 1/3
#pragma once

#include <cmath>
#include <vector>

namespace flythrough {

inline constexpr int kMaxGaussOrder = 64;

struct GaussLegendreRule {
  int order = 0;
  std::vector<double> nodes;    // on [-1, 1], ascending
  std::vector<double> weights;  // sum to 2
};

// The rule of `order` points, 1 <= order <= kMaxGaussOrder (clamped). Thread-safe, built once.
const GaussLegendreRule& gauss_legendre_rule(int order);

// Integral of f over [a, b] with one application of the rule.
template <class F>
double integrate(const GaussLegendreRule& rule, F&& f, double a, double b) {
  const double half = 0.5 * (b - a), mid = 0.5 * (a + b);
  double sum = 0;
  for (int i = 0; i < rule.order; ++i) sum += rule.weights[size_t(i)] * f(mid + half * rule.nodes[size_t(i)]);
  return half * sum;
}

struct AdaptiveQuadratureSettings {
  int order = 8;             // points per interval
  double tolerance = 1e-13;  // absolute error allowed per unit of interval width
  int max_depth = 40;        // halvings; 2^-40 of the interval is far below double resolution of u
};

// One accepted interval of an adaptive integration, with its integral.
struct QuadratureInterval {
  double a = 0, b = 0, value = 0;
};

// Splits [a, b] until rule(a, b) and rule(a, m) + rule(m, b) agree to tolerance * (b - a) and
// returns the accepted intervals in order (their values are the refined two-half sums). Iterative,
// so a pathological integrand costs time bounded by max_depth, never stack.
template <class F>
std::vector<QuadratureInterval> adaptive_intervals(F&& f, double a, double b,
                                                   const AdaptiveQuadratureSettings& settings) {
  const GaussLegendreRule& rule = gauss_legendre_rule(settings.order);
  struct Pending {
    double a, b, whole;
    int depth;
  };
  std::vector<QuadratureInterval> done;
  std::vector<Pending> stack{{a, b, integrate(rule, f, a, b), 0}};
  while (!stack.empty()) {
    const Pending p = stack.back();
    stack.pop_back();
    const double m = 0.5 * (p.a + p.b);
    const double left = integrate(rule, f, p.a, m), right = integrate(rule, f, m, p.b);
    if (std::abs(left + right - p.whole) <= settings.tolerance * (p.b - p.a) || p.depth >= settings.max_depth) {
      done.push_back({p.a, p.b, left + right});
      continue;
    }
    stack.push_back({m, p.b, right, p.depth + 1});  // right pushed first so left pops first
    stack.push_back({p.a, m, left, p.depth + 1});
  }
  return done;
}

template <class F>
double integrate_adaptive(F&& f, double a, double b, const AdaptiveQuadratureSettings& settings) {
  double sum = 0;
  for (const auto& interval : adaptive_intervals(f, a, b, settings)) sum += interval.value;
  return sum;
}

}  // namespace flythrough
