#include "motion/motion_derivatives.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace flythrough {

namespace {

using std::numbers::pi;

// Whether tau is on the piece that ends at `point`: before it, or on it and asking for the limit from
// before. 1e-12 absorbs the rounding of t / duration and of the knot times' bisection.
bool on_piece_before(double tau, double point, Side side) {
  constexpr double kSlack = 1e-12;
  return tau < point - kSlack || (std::abs(tau - point) <= kSlack && side == Side::Before);
}

// u(t) and its time derivatives.
struct ParamDerivatives {
  double u = 0, d1 = 0, d2 = 0, d3 = 0;
};

EaseDerivatives sine_line_sine(double tau, double k1, double k2, Side side) {
  const double f = k1 * 2 / pi + (k2 - k1) + (1 - k2) * 2 / pi;
  const bool first = on_piece_before(tau, k1, side);
  const bool last = !on_piece_before(tau, k2, side);
  if (first) {
    const double a = pi / (2 * k1), x = tau * a;
    return {std::sin(x) / f, a * std::cos(x) / f, -a * a * std::sin(x) / f};
  }
  if (!last) return {1 / f, 0, 0};
  const double b = pi / (2 * (1 - k2)), x = (tau - k2) * b;
  return {std::cos(x) / f, -b * std::sin(x) / f, -b * b * std::cos(x) / f};
}

EaseDerivatives parabolic(double tau, double t1, double t2, Side side) {
  const double v0 = 2 / (1 + t2 - t1);
  if (on_piece_before(tau, t1, side)) return {v0 * tau / t1, v0 / t1, 0};
  if (on_piece_before(tau, t2, side)) return {v0, 0, 0};
  return {v0 - v0 * (tau - t2) / (1 - t2), -v0 / (1 - t2), 0};
}

// A piecewise-linear velocity v(tau) normalized by its integral: e' = v / total, e'' its slope.
EaseDerivatives velocity(const std::vector<ScalarKey>& keys, double tau, Side side) {
  double total = 0;
  for (size_t i = 1; i < keys.size(); ++i)
    total += 0.5 * (keys[i - 1].value + keys[i].value) * (keys[i].t - keys[i - 1].t);
  if (keys.size() < 2 || !(total > 0)) return {};
  tau = std::clamp(tau, keys.front().t, keys.back().t);
  size_t j = 0;
  while (j + 2 < keys.size() && !on_piece_before(tau, keys[j + 1].t, side)) ++j;
  const ScalarKey& a = keys[j];
  const ScalarKey& b = keys[j + 1];
  const double slope = (b.value - a.value) / (b.t - a.t);
  return {(a.value + slope * (tau - a.t)) / total, slope / total, 0};
}

// The velocity ease's C2 join (ease.h): v(tau) the Fritsch-Carlson cubic through the samples,
// normalized by its exact integral (each Hermite piece's is h (v0 + v1) / 2 + h^2 (m0 - m1) / 12).
EaseDerivatives velocity_c2(const std::vector<ScalarKey>& keys, double tau, Side side) {
  std::vector<double> xs, ys;
  for (const ScalarKey& k : keys) {
    xs.push_back(k.t);
    ys.push_back(k.value);
  }
  const Result<MonotoneCubic> cubic = MonotoneCubic::from_keys(xs, ys);
  if (!cubic || xs.size() < 2) return {};
  const std::vector<double>& m = cubic->slopes();
  double total = 0;
  for (size_t i = 0; i + 1 < xs.size(); ++i) {
    const double h = xs[i + 1] - xs[i];
    total += h * (ys[i] + ys[i + 1]) / 2 + h * h * (m[i] - m[i + 1]) / 12;
  }
  if (!(total > 0)) return {};
  tau = std::clamp(tau, xs.front(), xs.back());
  size_t i = 0;
  while (i + 2 < xs.size() && !on_piece_before(tau, xs[i + 1], side)) ++i;
  const double h = xs[i + 1] - xs[i], x = (tau - xs[i]) / h;
  const double m0 = m[i] * h, m1 = m[i + 1] * h, dy = ys[i + 1] - ys[i];
  const double c2 = 3 * dy - 2 * m0 - m1, c3 = -2 * dy + m0 + m1;
  const double v = ys[i] + m0 * x + c2 * x * x + c3 * x * x * x;
  return {v / total, (m0 + 2 * c2 * x + 3 * c3 * x * x) / (h * total), (2 * c2 + 6 * c3 * x) / (h * h * total)};
}

// Knot-times timing: the Fritsch-Carlson cubic of u(t) (motion/monotone_cubic.h), differentiated piecewise.
ParamDerivatives knot_time_param(const PathSpec& spec, double t, Side side) {
  const std::vector<double>& xs = spec.timing.times;
  std::vector<double> ys(xs.size());
  for (size_t i = 0; i < ys.size(); ++i) ys[i] = double(i);
  const Result<MonotoneCubic> cubic = MonotoneCubic::from_keys(xs, ys);
  if (!cubic || xs.size() < 2) return {};
  if (t < xs.front() || t > xs.back()) return {(*cubic)(t), 0, 0, 0};
  size_t i = 0;
  while (i + 2 < xs.size() && !on_piece_before(t / xs.back(), xs[i + 1] / xs.back(), side)) ++i;
  const double h = xs[i + 1] - xs[i], s = (t - xs[i]) / h;
  const double m0 = cubic->slopes()[i] * h, m1 = cubic->slopes()[i + 1] * h, dy = ys[i + 1] - ys[i];
  const double c2 = 3 * dy - 2 * m0 - m1, c3 = -2 * dy + m0 + m1;
  return {(*cubic)(t), (m0 + 2 * c2 * s + 3 * c3 * s * s) / h, (2 * c2 + 6 * c3 * s) / (h * h), 6 * c3 / (h * h * h)};
}

// The segment and local u of `param` on `side` of a knot: within 1e-9 of one (the arc-length inverse's
// rounding), the cubic of that side is evaluated at the same param (u slightly past 0 or 1).
SegmentPoint locate_on(const MotionCurve& curve, double param, Side side) {
  constexpr double kSnap = 1e-9;
  const SegmentPoint at = curve.locate(param);
  if (side == Side::Before && at.u < kSnap && at.index > 0) return {at.index - 1, 1.0 + at.u};
  if (side == Side::After && at.u > 1 - kSnap && at.index + 1 < curve.segment_count()) return {at.index + 1, at.u - 1};
  return at;
}

// Arc-length timing: u' = s' / g, then the chain rule of the header comment.
ParamDerivatives arc_length_param(const CameraPath& path, const HermiteSegment& seg, double u, double t, Side side) {
  const double T = path.duration(), L = path.length();
  const EaseDerivatives e = ease_derivatives(path.spec().timing.ease, t / T, side);
  const double s1 = L * e.d1 / T, s2 = L * e.d2 / (T * T), s3 = L * e.d3 / (T * T * T);
  const dvec3 c1 = seg.derivative(u), c2 = seg.second_derivative(u), c3 = seg.third_derivative();
  const double g = glm::length(c1);
  if (!(g > 0)) return {};
  const double g1 = glm::dot(c1, c2) / g;
  const double g2 = (glm::dot(c2, c2) + glm::dot(c1, c3)) / g - g1 * g1 / g;
  ParamDerivatives d;
  d.d1 = s1 / g;
  d.d2 = (s2 - g1 * d.d1 * d.d1) / g;
  d.d3 = (s3 - g2 * d.d1 * d.d1 * d.d1 - 3 * g1 * d.d1 * d.d2) / g;
  return d;
}

// w = 1/2 sum e_i x e_i', with e_i' given as (after - before) / span.
dvec3 angular_velocity(const CameraFrame& at, const CameraFrame& before, const CameraFrame& after, double span) {
  const dvec3 df = (after.forward - before.forward) / span, du = (after.up - before.up) / span;
  const dvec3 dr = (after.right() - before.right()) / span;
  return 0.5 * (glm::cross(at.forward, df) + glm::cross(at.up, du) + glm::cross(at.right(), dr));
}

CameraFrame frame(const CameraPath& path, double t) { return path.at(t).frame; }

}  // namespace

EaseDerivatives ease_derivatives(const EaseSpec& ease, double tau, Side side) {
  tau = std::clamp(tau, 0.0, 1.0);
  switch (ease.kind) {
    case EaseKind::Linear: return {1, 0, 0};
    case EaseKind::Sine:
      return {pi / 2 * std::sin(pi * tau), pi * pi / 2 * std::cos(pi * tau), -pi * pi * pi / 2 * std::sin(pi * tau)};
    case EaseKind::SineLineSine: return sine_line_sine(tau, ease.k1, ease.k2, side);
    case EaseKind::Parabolic: return parabolic(tau, ease.t1, ease.t2, side);
    case EaseKind::Velocity:
      return ease.join == VelocityJoin::C2 ? velocity_c2(ease.velocity, tau, side) : velocity(ease.velocity, tau, side);
    case EaseKind::MinimumJerk:  // 10 tau^3 - 15 tau^4 + 6 tau^5
      return {30 * tau * tau * (1 - tau) * (1 - tau), 60 * tau * (1 - tau) * (1 - 2 * tau),
              60 * (1 - 6 * tau + 6 * tau * tau)};
  }
  return {1, 0, 0};
}

MotionDerivatives motion_derivatives(const CameraPath& path, double t, Side side) {
  MotionDerivatives d;
  d.t = std::clamp(t, 0.0, path.duration());
  const CameraSample sample = path.at(d.t);
  d.position = sample.position;
  const SegmentPoint at = locate_on(path.curve(), sample.param, side);
  const HermiteSegment& seg = path.curve().segment(at.index);
  const ParamDerivatives u = path.spec().timing.mode == TimingMode::KnotTimes
                                 ? knot_time_param(path.spec(), d.t, side)
                                 : arc_length_param(path, seg, at.u, d.t, side);
  const dvec3 c1 = seg.derivative(at.u), c2 = seg.second_derivative(at.u), c3 = seg.third_derivative();
  d.velocity = c1 * u.d1;
  d.acceleration = c2 * (u.d1 * u.d1) + c1 * u.d2;
  d.jerk = c3 * (u.d1 * u.d1 * u.d1) + 3.0 * c2 * (u.d1 * u.d2) + c1 * u.d3;
  // The stencil stays inside [0, duration] (frames are clamped there): within 2h of an end it is centred
  // 2h inside, an offset of O(h) in time.
  const double h = kFrameStep;
  const double c =
      std::clamp(d.t, std::min(2 * h, path.duration() / 2), std::max(path.duration() - 2 * h, path.duration() / 2));
  const CameraFrame f0 = frame(path, c - 2 * h), f1 = frame(path, c - h), f2 = frame(path, c);
  const CameraFrame f3 = frame(path, c + h), f4 = frame(path, c + 2 * h);
  d.angular_velocity = angular_velocity(f2, f1, f3, 2 * h);
  const dvec3 w_before = angular_velocity(f1, f0, f2, 2 * h);
  const dvec3 w_after = angular_velocity(f3, f2, f4, 2 * h);
  d.angular_acceleration = (w_after - w_before) / (2 * h);
  if (!path.spec().fov_keys.empty()) {
    std::vector<double> ts, degrees;
    for (const ScalarKey& key : path.spec().fov_keys) ts.push_back(key.t), degrees.push_back(key.value);
    if (const Result<MonotoneCubic> fov = MonotoneCubic::from_keys(ts, degrees)) d.fov_rate = fov->derivative(d.t);
  }
  return d;
}

dvec3 one_sided_angular_velocity(const CameraPath& path, double t, Side side) {
  const double h = side == Side::After ? kFrameStep : -kFrameStep;
  const CameraFrame f0 = frame(path, t), f1 = frame(path, t + h), f2 = frame(path, t + 2 * h);
  // e'(t) = (-3 e(t) + 4 e(t + h) - e(t + 2h)) / (2h): second order from one side.
  const auto derivative = [&](const dvec3& a, const dvec3& b, const dvec3& c) {
    return (-3.0 * a + 4.0 * b - c) / (2 * h);
  };
  const dvec3 df = derivative(f0.forward, f1.forward, f2.forward), du = derivative(f0.up, f1.up, f2.up);
  const dvec3 dr = derivative(f0.right(), f1.right(), f2.right());
  return 0.5 * (glm::cross(f0.forward, df) + glm::cross(f0.up, du) + glm::cross(f0.right(), dr));
}

double time_at_param(const CameraPath& path, double param) {
  const PathSpec& spec = path.spec();
  if (spec.timing.mode == TimingMode::KnotTimes) {
    const size_t i = static_cast<size_t>(std::llround(param));
    if (std::abs(param - double(i)) < 1e-12 && i < spec.timing.times.size()) return spec.timing.times[i];
  }
  const double target = path.arc_length().s_at(param);
  double lo = 0, hi = path.duration();
  while (hi - lo > 1e-12 * path.duration()) {
    const double mid = 0.5 * (lo + hi);
    (path.s_at_time(mid) < target ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

namespace {

MotionJump jump_at(const CameraPath& path, double t, int knot, std::string kind) {
  MotionJump jump{knot, std::move(kind), t, 0, 0};
  const bool start = t <= 0, end = t >= path.duration();
  const dvec3 before = start ? dvec3(0) : motion_derivatives(path, t, Side::Before).acceleration;
  const dvec3 after = end ? dvec3(0) : motion_derivatives(path, t, Side::After).acceleration;
  jump.acceleration_jump = glm::length(after - before);
  if (!start && !end)
    jump.angular_velocity_jump = glm::length(one_sided_angular_velocity(path, t, Side::After) -
                                             one_sided_angular_velocity(path, t, Side::Before));
  return jump;
}

}  // namespace

std::vector<MotionJump> knot_jumps(const CameraPath& path) {
  std::vector<MotionJump> jumps;
  const int segments = path.curve().segment_count();
  for (int i = 1; i < segments; ++i) jumps.push_back(jump_at(path, time_at_param(path, i), i, "knot"));
  return jumps;
}

std::vector<MotionJump> ease_jumps(const CameraPath& path) {
  const PathSpec& spec = path.spec();
  if (spec.timing.mode == TimingMode::KnotTimes) return {};
  std::vector<double> blends;
  const EaseSpec& ease = spec.timing.ease;
  if (ease.kind == EaseKind::SineLineSine) blends = {ease.k1, ease.k2};
  if (ease.kind == EaseKind::Parabolic) blends = {ease.t1, ease.t2};
  if (ease.kind == EaseKind::Velocity)
    for (size_t i = 1; i + 1 < ease.velocity.size(); ++i) blends.push_back(ease.velocity[i].t);
  blends.erase(std::unique(blends.begin(), blends.end()), blends.end());
  const double T = path.duration();
  std::vector<MotionJump> jumps{jump_at(path, 0, -1, "ease-start")};
  for (double tau : blends) jumps.push_back(jump_at(path, tau * T, -1, "ease-blend"));
  jumps.push_back(jump_at(path, T, -1, "ease-end"));
  return jumps;
}

}  // namespace flythrough
