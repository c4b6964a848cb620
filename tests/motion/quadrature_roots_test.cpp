#include "motion/quadrature.h"
#include "motion/root_finding.h"

#include <gtest/gtest.h>

#include <cmath>

namespace flythrough {
namespace {

TEST(GaussLegendre, WeightsSumToTwoAndNodesAreSymmetric) {
  for (int n = 1; n <= kMaxGaussOrder; ++n) {
    const auto& rule = gauss_legendre_rule(n);
    double sum = 0;
    for (double w : rule.weights) sum += w;
    // Summing n weights of size ~2/n rounds at a few ulps of 2.
    EXPECT_NEAR(sum, 2.0, 1e-13) << "order " << n;
    for (int i = 0; i < n; ++i)
      EXPECT_NEAR(rule.nodes[size_t(i)], -rule.nodes[size_t(n - 1 - i)], 1e-15) << "order " << n;
  }
}

TEST(GaussLegendre, ExactForPolynomialsUpToDegree2nMinus1) {
  for (int n = 1; n <= 20; ++n) {
    const auto& rule = gauss_legendre_rule(n);
    for (int degree = 0; degree <= 2 * n - 1; ++degree) {
      const double got = integrate(
          rule, [&](double x) { return std::pow(x, degree); }, 0.0, 2.0);
      const double exact = std::pow(2.0, degree + 1) / (degree + 1);
      // Exact in exact arithmetic; rounding of n terms of size up to 2^degree.
      EXPECT_NEAR(got, exact, 1e-13 * exact) << "order " << n << " degree " << degree;
    }
  }
}

TEST(GaussLegendre, AdaptiveMeetsToleranceOnAKink) {
  // |x - 1/3| has a kink no fixed rule integrates well; the adaptive one must reach the tolerance.
  auto f = [](double x) { return std::abs(x - 1.0 / 3.0); };
  const double exact = (1.0 / 9 + 4.0 / 9) / 2;  // two triangles
  for (double tol : {1e-6, 1e-9, 1e-12}) {
    const double got = integrate_adaptive(f, 0.0, 1.0, {8, tol, 50});
    EXPECT_NEAR(got, exact, tol) << "tolerance " << tol;
  }
}

struct RootCase {
  const char* name;
  double (*f)(double);
  double (*df)(double);
  double a, b, root;
};

const RootCase kRootCases[] = {
    {"cube minus two", [](double x) { return x * x * x - 2; }, [](double x) { return 3 * x * x; }, 0, 2,
     std::cbrt(2.0)},
    {"flat at root (cusp of s(u))", [](double x) { return std::pow(x - 0.3, 3); },
     [](double x) { return 3 * std::pow(x - 0.3, 2); }, 0, 1, 0.3},
    {"steep", [](double x) { return std::tanh(50 * (x - 0.7)); },
     [](double x) { return 50 / std::pow(std::cosh(50 * (x - 0.7)), 2); }, 0, 1, 0.7},
};

TEST(RootFinding, BisectionAndNewtonBisectionAlwaysConvergeInsideTheBracket) {
  for (const auto& c : kRootCases) {
    const RootSettings settings{1e-14, 200};
    const Root bis = bisection(c.f, c.a, c.b, settings);
    const Root nb = newton_bisection(c.f, c.df, c.a, c.b, settings);
    for (const Root& r : {bis, nb}) {
      EXPECT_TRUE(r.converged) << c.name;
      EXPECT_GE(r.x, c.a) << c.name;
      EXPECT_LE(r.x, c.b) << c.name;
      // |f| <= 1e-14 is what was asked; the flat case can only locate x to cbrt(1e-14).
      EXPECT_LE(std::abs(c.f(r.x)), 1e-14) << c.name;
      EXPECT_NEAR(r.x, c.root, 3e-5) << c.name;
    }
  }
}

TEST(RootFinding, NewtonBisectionIsFasterThanBisectionOnSmoothRoots) {
  const auto& c = kRootCases[0];
  const RootSettings settings{1e-15, 200};
  const Root bis = bisection(c.f, c.a, c.b, settings);
  const Root nb = newton_bisection(c.f, c.df, c.a, c.b, settings);
  EXPECT_LT(nb.iterations, bis.iterations / 4) << "bisection " << bis.iterations << " vs " << nb.iterations;
}

TEST(RootFinding, NewtonAndSecantConvergeOnSmoothRoots) {
  const auto& c = kRootCases[0];
  const RootSettings settings{1e-14, 100};
  const Root n = newton(c.f, c.df, 1.0, c.a, c.b, settings);
  const Root s = secant(c.f, c.a, c.b, settings);
  EXPECT_TRUE(n.converged);
  EXPECT_TRUE(s.converged);
  EXPECT_NEAR(n.x, c.root, 1e-13);
  EXPECT_NEAR(s.x, c.root, 1e-13);
}

}  // namespace
}  // namespace flythrough
