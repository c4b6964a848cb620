#include "motion/reference_arc_length.h"

#include <algorithm>
#include <cmath>

namespace flythrough {

// Legendre roots by Newton on the three-term recurrence, in long double.
ReferenceRule reference_rule(int n) {
  ReferenceRule rule;
  const long double pi = 3.141592653589793238462643383279502884L;
  for (int i = 1; i <= n; ++i) {
    long double x = std::cos(pi * (i - 0.25L) / (n + 0.5L)), dp = 0;
    for (int iter = 0; iter < 100; ++iter) {
      long double p0 = 1, p1 = x;
      for (int k = 2; k <= n; ++k) {
        const long double p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = n * (x * p1 - p0) / (x * x - 1);
      const long double dx = p1 / dp;
      x -= dx;
      if (std::abs(dx) < 1e-19L) break;
    }
    rule.nodes.push_back(double(x));
    rule.weights.push_back(double(2 / ((1 - x * x) * dp * dp)));
  }
  return rule;
}

double reference_speed(const HermiteSegment& g, double u) {
  const double h00 = 6 * u * u - 6 * u, h10 = 3 * u * u - 4 * u + 1;
  const double h01 = -6 * u * u + 6 * u, h11 = 3 * u * u - 2 * u;
  const dvec3 d = h00 * g.p0 + h10 * g.m0 + h01 * g.p1 + h11 * g.m1;
  return std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
}

namespace {

double reference_integral(const ReferenceRule& rule, const HermiteSegment& g, double a, double b) {
  const double half = 0.5 * (b - a), mid = 0.5 * (a + b);
  long double sum = 0;
  for (size_t i = 0; i < rule.nodes.size(); ++i)
    sum += rule.weights[i] * reference_speed(g, mid + half * rule.nodes[i]);
  return double(half * sum);
}

}  // namespace

ReferenceArcLength::ReferenceArcLength(const MotionCurve& curve, int order, int pieces)
    : curve_(curve), rule_(reference_rule(order)), pieces_(pieces) {
  long double total = 0;
  cumulative_.reserve(size_t(curve.segment_count()) * size_t(pieces));
  for (int i = 0; i < curve.segment_count(); ++i) {
    for (int k = 0; k < pieces; ++k) {
      cumulative_.push_back(double(total));  // s at the start of piece k of segment i
      total += reference_integral(rule_, curve.segment(i), double(k) / pieces, double(k + 1) / pieces);
    }
  }
  length_ = double(total);
}

double ReferenceArcLength::s_at(double param) const {
  param = std::clamp(param, 0.0, curve_.param_end());
  const int i = std::min(int(std::floor(param)), curve_.segment_count() - 1);
  const double u = param - i;
  const int k = std::clamp(int(std::floor(u * pieces_)), 0, pieces_ - 1);
  const double a = double(k) / pieces_;
  const size_t index = size_t(i) * size_t(pieces_) + size_t(k);
  return cumulative_[index] + (u > a ? reference_integral(rule_, curve_.segment(i), a, u) : 0.0);
}

}  // namespace flythrough
