#include "render/camera_view.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace flythrough {

namespace {

// Unit forward, or world -Z for a zero (or non-finite) vector.
glm::dvec3 unit_forward(const glm::dvec3& forward) {
  const double len = glm::length(forward);
  if (!(len > 0.0) || !std::isfinite(len)) return {0.0, 0.0, -1.0};
  return forward / len;
}

// The 8 corners of a non-empty box, in double.
void box_corners(const Aabb& box, glm::dvec3 (&corners)[8]) {
  for (int i = 0; i < 8; ++i) {
    corners[i] =
        glm::dvec3((i & 1) ? box.max.x : box.min.x, (i & 2) ? box.max.y : box.min.y, (i & 4) ? box.max.z : box.min.z);
  }
}

}  // namespace

ClipPlanes clip_planes(const Aabb& scene_bounds, const ViewCamera& camera, const ClipPlaneOptions& options) {
  const double ratio = options.max_far_over_near > 1.0 ? options.max_far_over_near : kDepth24FarOverNear;
  const double far_margin = options.far_margin >= 1.0 ? options.far_margin : 1.01;
  const double near_margin = options.near_margin > 0.0 && options.near_margin <= 1.0 ? options.near_margin : 0.9;
  if (scene_bounds.empty()) return {0.1, 1000.0};

  const glm::dvec3 forward = unit_forward(camera.forward);
  glm::dvec3 corners[8];
  box_corners(scene_bounds, corners);
  double min_depth = std::numeric_limits<double>::infinity();
  double max_depth = -std::numeric_limits<double>::infinity();
  double max_distance = 0.0;
  for (const glm::dvec3& c : corners) {
    const glm::dvec3 d = c - camera.position;
    const double depth = glm::dot(d, forward);
    min_depth = std::min(min_depth, depth);
    max_depth = std::max(max_depth, depth);
    max_distance = std::max(max_distance, glm::length(d));
  }
  if (!(max_depth > 0.0)) {
    // Wholly behind the eye: nothing is visible, any valid planes do.
    const double far_plane = max_distance > 0.0 ? max_distance * far_margin : 1.0;
    return {far_plane / ratio, far_plane};
  }
  const double far_plane = max_depth * far_margin;
  double near_plane = far_plane / ratio;
  if (min_depth > 0.0) near_plane = std::max(near_plane, min_depth * near_margin);
  return {near_plane, far_plane};
}

glm::dmat4 view_matrix(const ViewCamera& camera) {
  const glm::dvec3 f = unit_forward(camera.forward);
  // Up made perpendicular to forward; a stand-in axis when it (nearly) has no such part.
  auto side_of = [&](const glm::dvec3& up) { return glm::cross(f, up); };
  glm::dvec3 s = side_of(camera.up);
  const double up_len = glm::length(camera.up);
  // sin(angle(forward, up)) below 1e-9: parallel for any practical purpose.
  if (!(glm::length(s) > 1e-9 * up_len)) {
    s = side_of({0.0, 1.0, 0.0});
    if (glm::length(s) < 1e-9) s = side_of({0.0, 0.0, 1.0});
  }
  s = glm::normalize(s);
  const glm::dvec3 u = glm::cross(s, f);
  glm::dmat4 view(1.0);
  // Rows are the camera axes (s, u, -f); glm indexes [column][row].
  view[0][0] = s.x;
  view[1][0] = s.y;
  view[2][0] = s.z;
  view[0][1] = u.x;
  view[1][1] = u.y;
  view[2][1] = u.z;
  view[0][2] = -f.x;
  view[1][2] = -f.y;
  view[2][2] = -f.z;
  view[3][0] = -glm::dot(s, camera.position);
  view[3][1] = -glm::dot(u, camera.position);
  view[3][2] = glm::dot(f, camera.position);
  return view;
}

namespace {

glm::dmat4 perspective_xy(double fov_y_deg, double aspect) {
  const double half = fov_y_deg * (3.14159265358979323846 / 360.0);
  const double f = 1.0 / std::tan(half);
  glm::dmat4 p(0.0);
  p[0][0] = f / aspect;
  p[1][1] = f;
  p[2][3] = -1.0;
  return p;
}

}  // namespace

glm::dmat4 projection_matrix(double fov_y_deg, double aspect, ClipPlanes clip) {
  const double n = clip.near_plane, f = clip.far_plane;
  glm::dmat4 p = perspective_xy(fov_y_deg, aspect);
  p[2][2] = (f + n) / (n - f);
  p[3][2] = 2.0 * f * n / (n - f);
  return p;
}

glm::dmat4 projection_matrix_reversed_z(double fov_y_deg, double aspect, ClipPlanes clip) {
  const double n = clip.near_plane, f = clip.far_plane;
  glm::dmat4 p = perspective_xy(fov_y_deg, aspect);
  p[2][2] = n / (f - n);
  p[3][2] = f * n / (f - n);
  return p;
}

void DoubleAabb::add(const glm::dvec3& p) {
  min = glm::min(min, p);
  max = glm::max(max, p);
}

FrustumPlanes frustum_planes(const glm::dmat4& clip) {
  auto row = [&](int r) { return glm::dvec4(clip[0][r], clip[1][r], clip[2][r], clip[3][r]); };
  const glm::dvec4 r0 = row(0), r1 = row(1), r2 = row(2), r3 = row(3);
  return {r3 + r0, r3 - r0, r3 + r1, r3 - r1, r3 + r2, r3 - r2};
}

bool box_outside_frustum(const FrustumPlanes& planes, const DoubleAabb& box) {
  for (const glm::dvec4& p : planes) {
    const glm::dvec3 far_corner(p.x >= 0 ? box.max.x : box.min.x, p.y >= 0 ? box.max.y : box.min.y,
                                p.z >= 0 ? box.max.z : box.min.z);
    if (p.x * far_corner.x + p.y * far_corner.y + p.z * far_corner.z + p.w < 0.0) return true;
  }
  return false;
}

double farthest_corner_distance(const DoubleAabb& box, const glm::dvec3& p) {
  const glm::dvec3 d = glm::max(glm::abs(box.min - p), glm::abs(box.max - p));
  return glm::length(d);
}

}  // namespace flythrough
