#include "app/orbit_path.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

namespace flythrough {
namespace {

using std::numbers::pi;

// The largest |NDC x| or |NDC y| of the box's corners seen from eye looking at center (world up y):
// 1 is the frame's edge; infinity when a corner is at or behind the eye.
double corner_reach(const std::array<dvec3, 8>& corners, const dvec3& eye, const dvec3& center,
                    double tan_half_fov, double aspect) {
  const dvec3 forward = glm::normalize(center - eye);
  const dvec3 right = glm::normalize(glm::cross(forward, dvec3(0, 1, 0)));
  const dvec3 up = glm::cross(right, forward);
  double reach = 0;
  for (const dvec3& corner : corners) {
    const dvec3 d = corner - eye;
    const double z = glm::dot(d, forward);
    if (z <= 1e-9 * glm::length(d)) return std::numeric_limits<double>::infinity();
    reach = std::max(reach, std::abs(glm::dot(d, up)) / (z * tan_half_fov));
    reach = std::max(reach, std::abs(glm::dot(d, right)) / (z * tan_half_fov * aspect));
  }
  return reach;
}

// The scale s of the orbit offset (eye at center + s * (horizontal sin a, height, horizontal cos a))
// at which the box's corners reach settings.fill of the half-frame at the worst of `angles`.
// Bisection: the reach only shrinks as the eye backs away along its ray.
double fitted_scale(const std::array<dvec3, 8>& corners, const dvec3& center, double horizontal, double height,
                    const std::vector<double>& angles, const OrbitSettings& settings) {
  const double tan_half_fov = std::tan(0.5 * settings.fov_deg * pi / 180);
  auto worst_reach = [&](double scale) {
    double reach = 0;
    for (const double a : angles) {
      const dvec3 eye = center + scale * dvec3(horizontal * std::sin(a), height, horizontal * std::cos(a));
      reach = std::max(reach, corner_reach(corners, eye, center, tan_half_fov, settings.aspect));
    }
    return reach;
  };
  if (worst_reach(1) == 0) return 1;  // a point: any distance fits; keep the sphere's
  double low = 0, high = 1;
  for (int i = 0; i < 60 && worst_reach(high) > settings.fill; ++i) high *= 2;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (low + high);
    (worst_reach(mid) > settings.fill ? low : high) = mid;
  }
  // Never nearer than a tenth of the sphere fit (a model flat to nearly a point).
  return std::max(high, 0.1);
}

// Per knot, the scale that fits every view from the knot before to the knot after (9 angles): the
// distance follows the model's outline round the orbit, and the views between knots fit too.
std::vector<double> knot_scales(const Aabb& bounds, const dvec3& center, double horizontal, double height, int n,
                                const OrbitSettings& settings) {
  std::array<dvec3, 8> corners;
  for (int i = 0; i < 8; ++i)
    corners[i] = dvec3(i & 1 ? bounds.max.x : bounds.min.x, i & 2 ? bounds.max.y : bounds.min.y,
                       i & 4 ? bounds.max.z : bounds.min.z);
  const double step = 2 * pi / n;
  std::vector<double> scales;
  for (int i = 0; i < n; ++i) {
    std::vector<double> angles;
    for (int j = -4; j <= 4; ++j) angles.push_back(step * (i + j / 4.0));
    scales.push_back(bounds.empty() ? 1.0 : fitted_scale(corners, center, horizontal, height, angles, settings));
  }
  return scales;
}

}  // namespace

PathSpec orbit_path(const Aabb& bounds, const OrbitSettings& settings) {
  // Float center and size as always, redone in double where float overflows (corners near +-3e38).
  const auto finite = [](const dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); };
  const dvec3 lo(bounds.min), hi(bounds.max);
  const dvec3 float_center(bounds.center()), float_size(bounds.size());
  const dvec3 center = bounds.empty() ? dvec3(0) : finite(float_center) ? float_center : 0.5 * (lo + hi);
  const dvec3 size = finite(float_size) ? float_size : hi - lo;
  const double radius = bounds.empty() ? 1.0 : std::max(0.5 * glm::length(size), 1e-6);
  // The bounding sphere fits the vertical fov at radius / sin(fov / 2): that sets the direction of
  // the eye (its elevation); the distance along it comes from the box's projected corners.
  const double fit = radius / std::sin(0.5 * settings.fov_deg * pi / 180);
  const double height = settings.elevation * radius;
  const double horizontal = std::sqrt(std::max(fit * fit - height * height, 0.25 * fit * fit));
  const int n = std::max(3, settings.knots);
  const std::vector<double> scales = knot_scales(bounds, center, horizontal, height, n, settings);
  const double step = 2 * pi / n;
  auto knot_point = [&](int i) {
    const double a = step * i, s = scales[(i % n + n) % n];
    return center + s * dvec3(horizontal * std::sin(a), height, horizontal * std::cos(a));
  };
  // Central differences, scaled so that a constant distance gives the Hermite arc closest to the
  // circle (tangents of length 4 r tan(a / 4) for an arc of angle a; the difference is 2 r sin a).
  const double tangent_scale = 4 * std::tan(step / 4) / (2 * std::sin(step));
  PathSpec spec;
  spec.duration = settings.duration;
  spec.fps = settings.fps;
  spec.fov = settings.fov_deg;
  spec.curve.closed = true;
  for (int i = 0; i < n; ++i) {
    KnotSpec knot;
    knot.p = knot_point(i);
    const dvec3 tangent = (knot_point(i + 1) - knot_point(i - 1)) * tangent_scale;
    knot.in = tangent;
    knot.out = tangent;
    spec.curve.points.push_back(knot);
  }
  spec.orientation.mode = OrientationMode::CenterOfInterest;
  spec.orientation.center = center;
  return spec;
}

}  // namespace flythrough
