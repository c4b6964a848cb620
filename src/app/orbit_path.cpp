#include "app/orbit_path.h"

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>
#include <vector>

namespace flythrough {
namespace {

using std::numbers::pi;

constexpr double kInfinity = std::numeric_limits<double>::infinity();

struct Aim {
  dvec3 forward, right, up;  // unit; up in the plane of forward and world +Y (a level horizon)
};

Aim look_along(const dvec3& direction) {
  const dvec3 forward = glm::normalize(direction);
  const dvec3 right = glm::normalize(glm::cross(forward, dvec3(0, 1, 0)));
  return {forward, right, glm::cross(right, forward)};
}

struct Lens {
  double tan_x, tan_y;  // tangents of the half field of view, across and up
};

// The points seen from eye, into `seen` (reused: this runs thousands of times per orbit):
// double-sided ones, and single-sided ones from their front.
const std::vector<dvec3>& seen_from(const std::vector<FramingPoint>& points, const dvec3& eye,
                                    std::vector<dvec3>& seen) {
  seen.clear();
  for (const FramingPoint& p : points)
    if (p.normal == dvec3(0) || glm::dot(eye - p.position, p.normal) > 0) seen.push_back(p.position);
  if (seen.empty())  // only back faces: frame them anyway rather than nothing
    for (const FramingPoint& p : points) seen.push_back(p.position);
  return seen;
}

// The aim from eye at the middle of the points' projected extent, starting from the center: each
// step turns the view to the middle of the extent seen along the last (the perspective makes it a
// fixed point, not a single solve; three steps leave well under 1% of the frame).
Aim centered_aim(const std::vector<dvec3>& seen, const dvec3& eye, const dvec3& center, const Lens& lens) {
  Aim aim = look_along(center - eye);
  for (int step = 0; step < 3; ++step) {
    double x0 = kInfinity, x1 = -kInfinity, y0 = kInfinity, y1 = -kInfinity;
    for (const dvec3& p : seen) {
      const dvec3 d = p - eye;
      const double z = glm::dot(d, aim.forward);
      if (z <= 0) continue;  // behind the eye: the scale solve moves the eye back first
      const double x = glm::dot(d, aim.right) / (z * lens.tan_x), y = glm::dot(d, aim.up) / (z * lens.tan_y);
      x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
    }
    if (!(x0 <= x1)) break;
    aim =
        look_along(aim.forward + aim.right * (0.5 * (x0 + x1) * lens.tan_x) + aim.up * (0.5 * (y0 + y1) * lens.tan_y));
  }
  return aim;
}

// The least scale s of the orbit offset (eye = center + s * offset) at which every point is within
// `fill` of the half-frame along `aim`. Per point and frame edge the condition is linear in s:
// sigma (a - s b) <= k (z - s e) with a, z the point's and b, e the offset's coordinates.
double least_scale(const std::vector<dvec3>& seen, const dvec3& center, const dvec3& offset, const Aim& aim,
                   const Lens& lens, double fill) {
  const double e = glm::dot(offset, aim.forward);
  double scale = 0;
  for (const dvec3& p : seen) {
    const dvec3 q = p - center;
    const double z = glm::dot(q, aim.forward);
    for (const auto& [axis, tan_half] : {std::pair{aim.right, lens.tan_x}, std::pair{aim.up, lens.tan_y}}) {
      const double k = fill * tan_half, a = glm::dot(q, axis), b = glm::dot(offset, axis);
      for (const double sigma : {-1.0, 1.0}) {
        const double slope = k * e - sigma * b;  // negative while the offset is inside the view
        if (slope < 0) scale = std::max(scale, (k * z - sigma * a) / slope);
      }
    }
  }
  return scale;
}

// The scale for one view direction. Visibility and aim depend on where the eye is, so the scale
// the points ask for, f(s), depends on s: the answer is the least s with f(s) <= s. From the
// sphere's scale, step to f(s) while that is valid; where the visible set changes on the way (the
// eye crossing the plane of a one-sided face) bisect between the last valid and the invalid scale.
double view_scale(const std::vector<FramingPoint>& points, const dvec3& center, const dvec3& offset, const Lens& lens,
                  double fill) {
  std::vector<dvec3> buffer;
  auto wanted = [&](double scale) {
    const dvec3 eye = center + scale * offset;
    const std::vector<dvec3>& seen = seen_from(points, eye, buffer);
    return least_scale(seen, center, offset, centered_aim(seen, eye, center, lens), lens, fill);
  };
  constexpr double kTolerance = 1e-3;  // relative: a thousandth of the distance is far below a pixel's worth of fill
  constexpr double kFloor = 0.1;       // never nearer than a tenth of the sphere fit (a model flat to nearly a point)
  double valid = 1, wanted_at_valid = wanted(1);
  if (wanted_at_valid == 0) return 1;  // everything at the center: any distance fits; keep the sphere's
  for (int i = 0; i < 60 && wanted_at_valid > valid; ++i) wanted_at_valid = wanted(valid *= 2);
  for (int round = 0; round < 8; ++round) {
    const double next = std::max(wanted_at_valid, kFloor);
    if (!(next < valid * (1 - kTolerance))) break;  // settled
    if (const double w = wanted(next); w <= next * (1 + kTolerance)) {
      valid = next, wanted_at_valid = w;
      continue;
    }
    double invalid = next;  // the visible set changes between next and valid
    while (valid - invalid > kTolerance * valid) {
      const double mid = 0.5 * (invalid + valid);
      (wanted(mid) <= mid * (1 + kTolerance) ? valid : invalid) = mid;
    }
    break;
  }
  return valid;
}

std::vector<FramingPoint> box_corners(const Aabb& bounds, const dvec3& center) {
  if (bounds.empty()) return {FramingPoint{center, dvec3(0)}};
  const dvec3 lo(bounds.min), hi(bounds.max);
  std::vector<FramingPoint> corners;
  for (int i = 0; i < 8; ++i)
    corners.push_back({dvec3(i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z), dvec3(0)});
  return corners;
}

// The orbit's fixed geometry: the eye at angle a and scale s is center + s * offset(a).
struct Ring {
  dvec3 center;
  double horizontal, height;
  Lens lens;
  int knots;
  double step() const { return 2 * pi / knots; }
  dvec3 offset(double a) const { return dvec3(horizontal * std::sin(a), height, horizontal * std::cos(a)); }
};

Aim aim_of(const dquat& q) { return {q * dvec3(0, 0, -1), q * dvec3(1, 0, 0), q * dvec3(0, 1, 0)}; }

// Camera-to-world, glTF camera axes: right, up, and the view down local -Z.
dquat rotation_of(const Aim& aim) {
  return glm::normalize(glm::quat_cast(glm::dmat3(aim.right, aim.up, -aim.forward)));
}

// Knot scales and aims. First each knot's scale fits its own views from halfway to the knot before
// to halfway to the knot after (5 directions, each aimed at the middle of what it sees), and its
// aim centers its own view.
void fit_knots(const std::vector<FramingPoint>& points, const Ring& ring, double fill, std::vector<double>& scales,
               std::vector<dquat>& rotations) {
  const int n = ring.knots;
  const double step = ring.step();
  for (int i = 0; i < n; ++i) {
    double scale = 0;
    for (int j = -2; j <= 2; ++j)
      scale = std::max(scale, view_scale(points, ring.center, ring.offset(step * (i + j / 4.0)), ring.lens, fill));
    scales.push_back(scale);
  }
  for (int i = 0; i < n; ++i) {
    const dvec3 eye = ring.center + scales[i] * ring.offset(step * i);
    std::vector<dvec3> seen;
    rotations.push_back(rotation_of(centered_aim(seen_from(points, eye, seen), eye, ring.center, ring.lens)));
  }
}

// The closed Hermite ring through the knots at their scales. Central differences, scaled so that a
// constant distance gives the Hermite arc closest to the circle (tangents of length 4 r tan(a / 4)
// for an arc of angle a; the difference is 2 r sin a).
std::vector<KnotSpec> ring_knots(const Ring& ring, const std::vector<double>& scales) {
  const int n = ring.knots;
  auto point = [&](int i) { return ring.center + scales[(i % n + n) % n] * ring.offset(ring.step() * i); };
  const double tangent_scale = 4 * std::tan(ring.step() / 4) / (2 * std::sin(ring.step()));
  std::vector<KnotSpec> knots;
  for (int i = 0; i < n; ++i) {
    KnotSpec knot;
    knot.p = point(i);
    knot.out = knot.in = (point(i + 1) - point(i - 1)) * tangent_scale;
    knots.push_back(knot);
  }
  return knots;
}

dvec3 hermite(const KnotSpec& a, const KnotSpec& b, double t) {
  const double t2 = t * t, t3 = t2 * t;
  return (2 * t3 - 3 * t2 + 1) * a.p + (t3 - 2 * t2 + t) * *a.out + (-2 * t3 + 3 * t2) * b.p + (t3 - t2) * *b.in;
}

// Then the views between knots are checked as the path shows them: the eye on the Hermite ring and
// the aim slerped, at the same curve parameter, and what is visible from there. Where one needs the
// eye further back along its ray (a one-sided face turning towards the camera between two knots,
// an aim that swings fast) both knots of the interval move back by that factor; three rounds, as
// moving changes what is seen.
void fit_between_knots(const std::vector<FramingPoint>& points, const Ring& ring, double fill,
                       std::vector<double>& scales, const std::vector<dquat>& rotations) {
  constexpr int kViews = 8;  // per interval: 1.9 degrees apart at 24 knots
  const int n = ring.knots;
  std::vector<dvec3> seen;
  for (int round = 0; round < 3; ++round) {
    const std::vector<KnotSpec> knots = ring_knots(ring, scales);
    for (int i = 0; i < n; ++i) {
      const int k = (i + 1) % n;
      double factor = 1;
      for (int v = 0; v < kViews; ++v) {
        const double t = static_cast<double>(v) / kViews;
        const dvec3 offset = hermite(knots[i], knots[k], t) - ring.center;  // the eye at scale 1
        const Aim aim = aim_of(glm::slerp(rotations[i], rotations[k], t));
        factor = std::max(factor, least_scale(seen_from(points, ring.center + offset, seen), ring.center, offset, aim,
                                              ring.lens, fill));
      }
      scales[i] *= factor, scales[k] *= factor;
    }
  }
}

}  // namespace

PathSpec orbit_path(const OrbitTarget& target, const OrbitSettings& settings) {
  // Float center and size as always, redone in double where float overflows (corners near +-3e38).
  const Aabb& bounds = target.bounds;
  const auto finite = [](const dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); };
  const dvec3 lo(bounds.min), hi(bounds.max);
  const dvec3 float_center(bounds.center()), float_size(bounds.size());
  const dvec3 center = bounds.empty() ? dvec3(0) : finite(float_center) ? float_center : 0.5 * (lo + hi);
  const dvec3 size = finite(float_size) ? float_size : hi - lo;
  const double radius = bounds.empty() ? 1.0 : std::max(0.5 * glm::length(size), 1e-6);
  // The bounding sphere fits the vertical fov at radius / sin(fov / 2): that sets the direction of
  // the eye (its elevation); the distance along it comes from the visible points.
  const double tan_y = std::tan(0.5 * settings.fov_deg * pi / 180);
  const double fit = radius / std::sin(0.5 * settings.fov_deg * pi / 180);
  const double height = settings.elevation * radius;
  const double horizontal = std::sqrt(std::max(fit * fit - height * height, 0.25 * fit * fit));
  const Ring ring{center, horizontal, height, Lens{tan_y * settings.aspect, tan_y}, std::max(3, settings.knots)};
  std::vector<double> scales;
  std::vector<dquat> rotations;
  const std::vector<FramingPoint> points = target.points.empty() ? box_corners(bounds, center) : target.points;
  fit_knots(points, ring, settings.fill, scales, rotations);
  fit_between_knots(points, ring, settings.fill, scales, rotations);
  PathSpec spec;
  spec.duration = settings.duration;
  spec.fps = settings.fps;
  spec.fov = settings.fov_deg;
  spec.curve.closed = true;
  spec.curve.points = ring_knots(ring, scales);
  spec.orientation.mode = OrientationMode::Keyed;
  spec.orientation.center = center;  // unused by keyed; kept for callers that want the pivot
  spec.orientation.rotations = rotations;
  return spec;
}

}  // namespace flythrough
