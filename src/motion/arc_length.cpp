#include "motion/arc_length.h"

#include "motion/interval_search.h"
#include "motion/quadrature.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace flythrough {

double segment_speed(const HermiteSegment& segment, double u) { return glm::length(segment.derivative(u)); }

std::string to_string(ArcLengthMethod method) {
  switch (method) {
    case ArcLengthMethod::ChordTable: return "chord-table";
    case ArcLengthMethod::AdaptiveChord: return "adaptive-chord";
    case ArcLengthMethod::Gauss: return "gauss";
    case ArcLengthMethod::AdaptiveGauss: return "adaptive-gauss";
  }
  return "?";
}

std::string to_string(RootFinder finder) {
  switch (finder) {
    case RootFinder::Bisection: return "bisection";
    case RootFinder::Newton: return "newton";
    case RootFinder::Secant: return "secant";
    case RootFinder::NewtonBisection: return "newton-bisection";
  }
  return "?";
}

namespace {

// A table of (param, s) breakpoints read by linear interpolation, or by rounding to the nearest
// entry: the chord methods.
class ChordArcLength final : public ArcLength {
 public:
  ChordArcLength(std::vector<double> params, std::vector<double> s, TableLookup lookup)
      : params_(std::move(params)), s_(std::move(s)), lookup_(lookup) {}

  double length() const override { return s_.back(); }
  size_t table_size() const override { return s_.size(); }

  double s_at(double param) const override {
    param = std::clamp(param, params_.front(), params_.back());
    const size_t j = interval_index(params_, param);
    const double f = (param - params_[j]) / (params_[j + 1] - params_[j]);
    if (lookup_ == TableLookup::Round) return f < 0.5 ? s_[j] : s_[j + 1];
    return s_[j] + f * (s_[j + 1] - s_[j]);
  }

  double param_at(double s) const override {
    s = std::clamp(s, 0.0, length());
    const size_t j = interval_index(s_, s);
    const double ds = s_[j + 1] - s_[j];
    const double f = ds > 0 ? (s - s_[j]) / ds : 0.0;
    if (lookup_ == TableLookup::Round) return f < 0.5 ? params_[j] : params_[j + 1];
    return params_[j] + f * (params_[j + 1] - params_[j]);
  }

 private:
  std::vector<double> params_, s_;
  TableLookup lookup_;
};

// Breakpoints aligned to the knots with the exact length of each interval; s inside an interval
// by one more quadrature, the inverse by a root finder on that interval's bracket.
class QuadratureArcLength final : public ArcLength {
 public:
  QuadratureArcLength(const MotionCurve& curve, std::vector<double> params, std::vector<double> s,
                      const ArcLengthSettings& settings)
      : curve_(curve),
        params_(std::move(params)),
        s_(std::move(s)),
        settings_(settings),
        rule_(gauss_legendre_rule(settings.gauss_order)) {}

  double length() const override { return s_.back(); }
  size_t table_size() const override { return s_.size(); }

  double s_at(double param) const override {
    param = std::clamp(param, 0.0, curve_.param_end());
    const size_t j = interval_index(params_, param);
    return s_[j] + partial(j, param);
  }

  double param_at(double s) const override {
    s = std::clamp(s, 0.0, length());
    const size_t j = interval_index(s_, s);
    const double a = params_[j], b = params_[j + 1];
    const double target = s - s_[j];
    const int index = curve_.locate(0.5 * (a + b)).index;  // intervals never straddle a knot
    const HermiteSegment& seg = curve_.segment(index);
    auto f = [&](double p) { return partial_on(seg, index, a, p) - target; };
    auto df = [&](double p) { return segment_speed(seg, p - index); };
    const RootSettings rs{settings_.inverse_tolerance * length(), settings_.max_iterations};
    switch (settings_.root_finder) {
      case RootFinder::Bisection: return bisection(f, a, b, rs).x;
      case RootFinder::Newton: {
        const double ds = s_[j + 1] - s_[j];
        const double guess = ds > 0 ? a + (b - a) * target / ds : a;
        return newton(f, df, guess, a, b, rs).x;
      }
      case RootFinder::Secant: return secant(f, a, b, rs).x;
      case RootFinder::NewtonBisection:
        // The table already knows f at both ends: -target and the entry's length - target.
        return newton_bisection(f, df, a, b, -target, (s_[j + 1] - s_[j]) - target, rs).x;
    }
    return a;
  }

 private:
  double partial(size_t j, double param) const {
    const double a = params_[j];
    if (param <= a) return 0;
    const int index = curve_.locate(0.5 * (a + params_[j + 1])).index;
    return partial_on(curve_.segment(index), index, a, param);
  }
  double partial_on(const HermiteSegment& seg, int index, double a, double param) const {
    return integrate(
        rule_, [&](double p) { return segment_speed(seg, p - index); }, a, param);
  }

  MotionCurve curve_;
  std::vector<double> params_, s_;
  ArcLengthSettings settings_;
  const GaussLegendreRule& rule_;
};

double chord(const MotionCurve& curve, double a, double b) {
  return glm::length(curve.position(b) - curve.position(a));
}

// Chord-sum table of [a, b], refined until halving an interval changes its length by less than
// tolerance * reference * width (so length errors add up to about tolerance * reference) and its
// midpoint in param is within tolerance * reference of its midpoint in length; appends interval
// end points to params/s.
void adaptive_chords(const MotionCurve& curve, double a, double b, double reference, const ArcLengthSettings& settings,
                     std::vector<double>& params, std::vector<double>& s) {
  struct Pending {
    double a, b;
    int depth;
  };
  std::vector<Pending> stack{{a, b, 0}};
  while (!stack.empty()) {
    const Pending p = stack.back();
    stack.pop_back();
    const double m = 0.5 * (p.a + p.b);
    const double whole = chord(curve, p.a, p.b);
    const double halves = chord(curve, p.a, m) + chord(curve, m, p.b);
    // Two forced levels: an S-shaped piece can have its midpoint on the chord. The second test
    // catches uneven speed: the table interpolates param linearly in s, which is exact only if the
    // param midpoint is also the length midpoint (a straight piece has exact chords but may not).
    // Length errors add up over intervals (budget per width); the interpolation error is
    // pointwise (a fixed budget).
    const double budget = settings.chord_tolerance * reference;
    const bool refine = p.depth < 2 || std::abs(halves - whole) > budget * (p.b - p.a) ||
                        std::abs(chord(curve, p.a, m) - 0.5 * halves) > budget;
    if (refine && p.depth < settings.chord_max_depth) {
      stack.push_back({m, p.b, p.depth + 1});
      stack.push_back({p.a, m, p.depth + 1});
      continue;
    }
    params.push_back(p.b);
    s.push_back(s.back() + whole);
  }
}

}  // namespace

std::unique_ptr<const ArcLength> make_arc_length(const MotionCurve& curve, const ArcLengthSettings& settings) {
  const int segments = curve.segment_count();
  std::vector<double> params{0.0}, s{0.0};
  switch (settings.method) {
    case ArcLengthMethod::ChordTable: {
      const int n = std::max(1, settings.chord_samples);
      dvec3 previous = curve.position(0);
      for (int k = 1; k <= n; ++k) {
        const double param = curve.param_end() * k / n;
        const dvec3 p = curve.position(param);
        params.push_back(param);
        s.push_back(s.back() + glm::length(p - previous));
        previous = p;
      }
      return std::make_unique<ChordArcLength>(std::move(params), std::move(s), settings.lookup);
    }
    case ArcLengthMethod::AdaptiveChord: {
      for (int i = 0; i < segments; ++i) {
        // Reference length: the segment's chord polygon at 8 pieces, enough to set a scale.
        double reference = 0;
        for (int k = 0; k < 8; ++k) reference += chord(curve, i + k / 8.0, i + (k + 1) / 8.0);
        adaptive_chords(curve, i, i + 1, reference, settings, params, s);
      }
      return std::make_unique<ChordArcLength>(std::move(params), std::move(s), TableLookup::Linear);
    }
    case ArcLengthMethod::Gauss: {
      const GaussLegendreRule& rule = gauss_legendre_rule(settings.gauss_order);
      const int n = std::max(1, settings.gauss_intervals);
      for (int i = 0; i < segments; ++i) {
        const HermiteSegment& seg = curve.segment(i);
        for (int k = 0; k < n; ++k) {
          const double a = double(k) / n, b = double(k + 1) / n;
          s.push_back(s.back() + integrate(
                                     rule, [&](double u) { return segment_speed(seg, u); }, a, b));
          params.push_back(k + 1 == n ? i + 1.0 : i + b);
        }
      }
      break;
    }
    case ArcLengthMethod::AdaptiveGauss: {
      const GaussLegendreRule& coarse = gauss_legendre_rule(settings.gauss_order);
      for (int i = 0; i < segments; ++i) {
        const HermiteSegment& seg = curve.segment(i);
        auto speed = [&](double u) { return segment_speed(seg, u); };
        // Error budget relative to the segment's own length, so tiny and huge paths behave alike.
        const double estimate = integrate(coarse, speed, 0.0, 1.0);
        const AdaptiveQuadratureSettings qs{settings.gauss_order, settings.tolerance * estimate, settings.max_depth};
        for (const auto& interval : adaptive_intervals(speed, 0.0, 1.0, qs)) {
          s.push_back(s.back() + interval.value);
          params.push_back(interval.b == 1.0 ? i + 1.0 : i + interval.b);
        }
      }
      break;
    }
  }
  return std::make_unique<QuadratureArcLength>(curve, std::move(params), std::move(s), settings);
}

}  // namespace flythrough
