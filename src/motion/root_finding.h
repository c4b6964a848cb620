// Root finders for the arc-length inverse u(s): solve f(x) = 0 on a bracket [a, b] with
// f(a) <= 0 <= f(b) (f increasing, as s(u) - s is). Each stops when |f(x)| <= f_tolerance or after
// max_iterations, and reports which. The safeguarded newton_bisection is the default: it keeps the
// bracket, so it converges whenever bisection would, and quadratically once Newton behaves.
//
//   auto root = newton_bisection([](double x) { return x * x - 2; }, [](double x) { return 2 * x; },
//                                0.0, 2.0, {1e-15, 100});   // root.x ~ sqrt(2)
#pragma once

#include <algorithm>
#include <cmath>

namespace flythrough {

enum class RootFinder { Bisection, Newton, Secant, NewtonBisection };

struct RootSettings {
  double f_tolerance = 0;  // stop when |f(x)| <= this
  int max_iterations = 100;
};

struct Root {
  double x = 0;
  int iterations = 0;
  bool converged = false;
};

// Halves the bracket; x-resolution 2^-iterations of b - a.
template <class F>
Root bisection(F&& f, double a, double b, const RootSettings& settings) {
  double fa = f(a);
  if (std::abs(fa) <= settings.f_tolerance) return {a, 0, true};
  if (std::abs(f(b)) <= settings.f_tolerance) return {b, 0, true};
  for (int i = 1; i <= settings.max_iterations; ++i) {
    const double m = 0.5 * (a + b), fm = f(m);
    // m == a or m == b: the bracket is down to adjacent doubles, nothing finer exists.
    if (std::abs(fm) <= settings.f_tolerance || m == a || m == b) return {m, i, true};
    if ((fa < 0) == (fm < 0)) {
      a = m;
      fa = fm;
    } else {
      b = m;
    }
  }
  return {0.5 * (a + b), settings.max_iterations, false};
}

// Plain Newton-Raphson from x0, iterates clamped into [a, b] (the curve is not defined outside).
// Can stall where f' vanishes (a cusp): that is what newton_bisection guards against.
template <class F, class DF>
Root newton(F&& f, DF&& df, double x0, double a, double b, const RootSettings& settings) {
  double x = x0;
  for (int i = 1; i <= settings.max_iterations; ++i) {
    const double fx = f(x);
    if (std::abs(fx) <= settings.f_tolerance) return {x, i, true};
    const double d = df(x);
    if (!(d != 0) || !std::isfinite(d)) return {x, i, false};
    const double next = std::clamp(x - fx / d, a, b);
    if (next == x) return {x, i, false};
    x = next;
  }
  return {x, settings.max_iterations, std::abs(f(x)) <= settings.f_tolerance};
}

// Secant (chord) method kept inside the bracket: each step is the chord's root through the two
// latest bracketing points (false position), with the Illinois weighting that halves a stale end's
// value so convergence stays superlinear. No derivative needed; never leaves [a, b].
template <class F>
Root secant(F&& f, double a, double b, const RootSettings& settings) {
  double fa = f(a), fb = f(b);
  if (std::abs(fa) <= settings.f_tolerance) return {a, 0, true};
  if (std::abs(fb) <= settings.f_tolerance) return {b, 0, true};
  int stale_side = 0;  // -1: a kept twice in a row, +1: b kept twice
  for (int i = 1; i <= settings.max_iterations; ++i) {
    double x = (fb != fa) ? b - fb * (b - a) / (fb - fa) : 0.5 * (a + b);
    if (!(x > a && x < b)) x = 0.5 * (a + b);
    const double fx = f(x);
    if (std::abs(fx) <= settings.f_tolerance || x == a || x == b) return {x, i, true};
    if ((fx < 0) == (fa < 0)) {
      a = x;
      fa = fx;
      if (stale_side == 1) fb *= 0.5;
      stale_side = 1;
    } else {
      b = x;
      fb = fx;
      if (stale_side == -1) fa *= 0.5;
      stale_side = -1;
    }
  }
  return {0.5 * (a + b), settings.max_iterations, false};
}

// Newton inside a bisection bracket: a Newton step that leaves the bracket, or does not halve
// |f|, is replaced by a bisection step. Never leaves [a, b].
// fa = f(a), fb = f(b) when the caller knows them (an arc-length table does): saves two calls.
template <class F, class DF>
Root newton_bisection(F&& f, DF&& df, double a, double b, double fa, double fb, const RootSettings& settings) {
  if (std::abs(fa) <= settings.f_tolerance) return {a, 0, true};
  if (std::abs(fb) <= settings.f_tolerance) return {b, 0, true};
  double x = (std::abs(fb - fa) > 0) ? std::clamp(a - fa * (b - a) / (fb - fa), a, b) : 0.5 * (a + b);
  double previous_f = HUGE_VAL;
  for (int i = 1; i <= settings.max_iterations; ++i) {
    const double fx = f(x);
    if (std::abs(fx) <= settings.f_tolerance) return {x, i, true};
    if ((fa < 0) == (fx < 0)) {
      a = x;
      fa = fx;
    } else {
      b = x;
      fb = fx;
    }
    const double d = df(x);
    double next = (d > 0 && std::isfinite(d)) ? x - fx / d : a - 1;
    if (!(next > a && next < b) || std::abs(fx) > 0.5 * previous_f) next = 0.5 * (a + b);
    previous_f = std::abs(fx);
    if (next == x || b - a <= 0) return {x, i, false};
    x = next;
  }
  return {x, settings.max_iterations, false};
}

template <class F, class DF>
Root newton_bisection(F&& f, DF&& df, double a, double b, const RootSettings& settings) {
  return newton_bisection(f, df, a, b, f(a), f(b), settings);
}

}  // namespace flythrough
