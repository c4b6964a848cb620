#include "motion/frame_math.h"

#include <glm/geometric.hpp>

#include <cmath>
#include <numbers>

namespace flythrough {

dvec3 CameraFrame::right() const { return glm::cross(forward, up); }

dvec3 rotate_about(const dvec3& v, const dvec3& axis, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return v * c + glm::cross(axis, v) * s + axis * (glm::dot(axis, v) * (1 - c));
}

std::optional<dvec3> perpendicular_unit(const dvec3& v, const dvec3& n, double tolerance) {
  const double len = glm::length(v);
  if (!(len > 0)) return std::nullopt;
  const dvec3 p = v / len - n * glm::dot(n, v / len);
  const double plen = glm::length(p);
  if (plen <= tolerance) return std::nullopt;
  return p / plen;
}

double signed_angle(const dvec3& a, const dvec3& b, const dvec3& n) {
  return std::atan2(glm::dot(glm::cross(a, b), n), glm::dot(a, b));
}

dvec3 first_frame_up(const dvec3& forward, double tolerance) {
  if (auto up = perpendicular_unit(dvec3(0, 0, 1), forward, tolerance)) return *up;
  return *perpendicular_unit(dvec3(1, 0, 0), forward, tolerance);
}

// Unit vectors are crossed, so tiny and huge curves neither underflow nor overflow.
std::optional<dvec3> frenet_up(const MotionCurve& curve, double param, double tolerance) {
  const dvec3 d1 = curve.derivative(param), d2 = curve.second_derivative(param);
  const double l1 = glm::length(d1), l2 = glm::length(d2);
  if (!(l1 > 0) || !(l2 > 0)) return std::nullopt;
  const dvec3 w = d1 / l1, b = glm::cross(w, d2 / l2);
  if (!(glm::length(b) > tolerance)) return std::nullopt;
  return glm::normalize(glm::cross(w, glm::normalize(b)));
}

CameraFrame orthonormal(const dvec3& forward, const dvec3& up) {
  const dvec3 f = glm::normalize(forward);
  dvec3 u = up - f * glm::dot(f, up);
  u = glm::normalize(u);
  u = glm::normalize(u - f * glm::dot(f, u));  // a second pass removes the residue of the first
  return {f, u};
}

CameraFrame rmf_step(const MotionCurve& curve, const CameraFrame& from, double from_param, double param,
                     double tolerance) {
  const dvec3 x0 = curve.position(from_param), x1 = curve.position(param);
  const dvec3 t0 = from.forward, t1 = curve.unit_tangent(param);
  dvec3 r = from.up;
  const dvec3 v1 = x1 - x0;
  const double c1 = glm::dot(v1, v1);
  if (c1 > 0) {
    const dvec3 r_l = r - (2 / c1) * glm::dot(v1, r) * v1;
    const dvec3 t_l = t0 - (2 / c1) * glm::dot(v1, t0) * v1;
    const dvec3 v2 = t1 - t_l;
    const double c2 = glm::dot(v2, v2);
    r = c2 > 0 ? r_l - (2 / c2) * glm::dot(v2, r_l) * v2 : r_l;
  }
  auto up = perpendicular_unit(r, t1, tolerance);
  return orthonormal(t1, up ? *up : first_frame_up(t1, tolerance));
}

std::optional<MonotoneCubic> roll_curve(const std::vector<ScalarKey>& keys) {
  if (keys.empty()) return std::nullopt;
  std::vector<double> ts, angles;
  for (const auto& key : keys) {
    ts.push_back(key.t);
    angles.push_back(key.value * std::numbers::pi / 180);
  }
  Result<MonotoneCubic> curve = MonotoneCubic::from_keys(std::move(ts), std::move(angles));
  if (!curve) return std::nullopt;  // unreachable: one angle per key, and keys is not empty
  return std::move(*curve);
}

CameraFrame rolled(const CameraFrame& frame, double angle) {
  return orthonormal(frame.forward, std::cos(angle) * frame.up + std::sin(angle) * frame.right());
}

}  // namespace flythrough
