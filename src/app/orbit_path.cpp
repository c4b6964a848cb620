#include "app/orbit_path.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace flythrough {

PathSpec orbit_path(const Aabb& bounds, const OrbitSettings& settings) {
  using std::numbers::pi;
  // Float center and size as always, redone in double where float overflows (corners near +-3e38).
  const auto finite = [](const dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); };
  const dvec3 lo(bounds.min), hi(bounds.max);
  const dvec3 float_center(bounds.center()), float_size(bounds.size());
  const dvec3 center = bounds.empty() ? dvec3(0) : finite(float_center) ? float_center : 0.5 * (lo + hi);
  const dvec3 size = finite(float_size) ? float_size : hi - lo;
  const double radius = bounds.empty() ? 1.0 : std::max(0.5 * glm::length(size), 1e-6);
  // The bounding sphere fits the vertical fov at radius / sin(fov / 2).
  const double fit = radius / std::sin(0.5 * settings.fov_deg * pi / 180) * settings.margin;
  const double height = settings.elevation * radius;
  const double horizontal = std::sqrt(std::max(fit * fit - height * height, 0.25 * fit * fit));
  const int n = std::max(3, settings.knots);
  // A cubic Hermite arc of angle a through two circle points is closest to the circle with
  // tangents of length 4 r tan(a / 4).
  const double tangent_length = 4 * horizontal * std::tan(2 * pi / n / 4);
  PathSpec spec;
  spec.duration = settings.duration;
  spec.fps = settings.fps;
  spec.fov = settings.fov_deg;
  spec.curve.closed = true;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * pi * i / n;
    KnotSpec knot;
    knot.p = center + dvec3(horizontal * std::sin(a), height, horizontal * std::cos(a));
    const dvec3 tangent = dvec3(std::cos(a), 0, -std::sin(a)) * tangent_length;
    knot.in = tangent;
    knot.out = tangent;
    spec.curve.points.push_back(knot);
  }
  spec.orientation.mode = OrientationMode::CenterOfInterest;
  spec.orientation.center = center;
  return spec;
}

}  // namespace flythrough
