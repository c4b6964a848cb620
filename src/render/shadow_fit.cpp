#include "render/shadow_fit.h"

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/mat3x3.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace flythrough {

namespace {

// A light's view with its eye at `eye`, looking along `forward` (unit); world +Y is up unless the
// light travels (nearly) vertically, then +Z.
glm::dmat4 light_view(const glm::dvec3& eye, const glm::dvec3& forward) {
  const glm::dvec3 up = std::abs(forward.y) > 0.99 ? glm::dvec3(0.0, 0.0, 1.0) : glm::dvec3(0.0, 1.0, 0.0);
  return glm::lookAt(eye, eye + forward, up);
}

std::array<glm::dvec3, 8> box_corners(const DoubleAabb& box) {
  std::array<glm::dvec3, 8> c;
  for (int i = 0; i < 8; ++i) {
    c[i] = {(i & 1) ? box.max.x : box.min.x, (i & 2) ? box.max.y : box.min.y, (i & 4) ? box.max.z : box.min.z};
  }
  return c;
}

DoubleAabb bounds_in(const glm::dmat4& view, const std::array<glm::dvec3, 8>& points) {
  DoubleAabb box;
  for (const glm::dvec3& p : points) box.add(glm::dvec3(view * glm::dvec4(p, 1.0)));
  return box;
}

// The point where three planes (a, b, c, d: a x + b y + c z + d = 0) meet; the origin when two are
// parallel (a degenerate frustum).
glm::dvec3 meet(const glm::dvec4& p, const glm::dvec4& q, const glm::dvec4& r) {
  const glm::dvec3 n1(p), n2(q), n3(r);
  const double det = glm::dot(n1, glm::cross(n2, n3));
  if (std::abs(det) < 1e-300) return glm::dvec3(0.0);
  return (-p.w * glm::cross(n2, n3) - q.w * glm::cross(n3, n1) - r.w * glm::cross(n1, n2)) / det;
}

// The 12 edges of a box-like solid given by its 8 corners (index bits 0, 1, 2 for the 3 axes).
constexpr int kEdges[12][2] = {{0, 1}, {2, 3}, {4, 5}, {6, 7}, {0, 2}, {1, 3},
                               {4, 6}, {5, 7}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};

bool in_box(const DoubleAabb& box, const glm::dvec3& p, double eps) {
  return p.x >= box.min.x - eps && p.x <= box.max.x + eps && p.y >= box.min.y - eps && p.y <= box.max.y + eps &&
         p.z >= box.min.z - eps && p.z <= box.max.z + eps;
}

// The 6 planes of the box, inside >= 0, in frustum_planes' form.
FrustumPlanes box_planes(const DoubleAabb& b) {
  return {glm::dvec4(1, 0, 0, -b.min.x), glm::dvec4(-1, 0, 0, b.max.x), glm::dvec4(0, 1, 0, -b.min.y),
          glm::dvec4(0, -1, 0, b.max.y), glm::dvec4(0, 0, 1, -b.min.z), glm::dvec4(0, 0, -1, b.max.z)};
}

bool inside(const FrustumPlanes& planes, const glm::dvec3& p, double eps) {
  for (const glm::dvec4& q : planes) {
    if (glm::dot(glm::dvec3(q), p) + q.w < -eps * glm::length(glm::dvec3(q))) return false;
  }
  return true;
}

// Where the edges of `solid` (8 corners) cross the planes of `other`, kept when inside both.
void edge_crossings(const std::array<glm::dvec3, 8>& solid, const FrustumPlanes& other, const FrustumPlanes& mine,
                    double eps, std::vector<glm::dvec3>& out) {
  for (const auto& e : kEdges) {
    const glm::dvec3 a = solid[e[0]], b = solid[e[1]];
    for (const glm::dvec4& q : other) {
      const double da = glm::dot(glm::dvec3(q), a) + q.w, db = glm::dot(glm::dvec3(q), b) + q.w;
      if ((da < 0) == (db < 0) || da == db) continue;
      const glm::dvec3 p = a + (b - a) * (da / (da - db));
      if (inside(other, p, eps) && inside(mine, p, eps)) out.push_back(p);
    }
  }
}

}  // namespace

std::vector<glm::dvec3> view_in_bounds(const std::array<glm::dvec3, 8>& view_corners, const DoubleAabb& bounds) {
  std::vector<glm::dvec3> points;
  if (bounds.empty()) return points;
  const double eps = 1e-9 * std::max(1.0, glm::length(bounds.max - bounds.min));
  const std::array<glm::dvec3, 8> box = box_corners(bounds);
  const FrustumPlanes box_faces = box_planes(bounds);
  // The frustum's own planes, from its corners: inward normals of the faces named in frustum_corners.
  const glm::dvec3 center = [&] {
    glm::dvec3 c(0.0);
    for (const glm::dvec3& p : view_corners) c += p / 8.0;
    return c;
  }();
  constexpr int kFaces[6][3] = {{0, 2, 4}, {1, 5, 3}, {0, 4, 1}, {2, 3, 6}, {0, 1, 2}, {4, 6, 5}};
  FrustumPlanes frustum;
  for (int f = 0; f < 6; ++f) {
    const glm::dvec3 a = view_corners[kFaces[f][0]], b = view_corners[kFaces[f][1]], c = view_corners[kFaces[f][2]];
    glm::dvec3 n = glm::cross(b - a, c - a);
    if (glm::dot(n, center - a) < 0) n = -n;  // inward, whatever the winding
    frustum[f] = glm::dvec4(n, -glm::dot(n, a));
  }
  for (const glm::dvec3& p : view_corners) {
    if (in_box(bounds, p, eps)) points.push_back(p);
  }
  for (const glm::dvec3& p : box) {
    if (inside(frustum, p, eps)) points.push_back(p);
  }
  edge_crossings(view_corners, box_faces, frustum, eps, points);
  edge_crossings(box, frustum, box_faces, eps, points);
  return points;
}

std::array<glm::dvec3, 8> frustum_corners(const FrustumPlanes& planes) {
  std::array<glm::dvec3, 8> corners;
  for (int i = 0; i < 8; ++i) {
    corners[i] = meet(planes[(i & 1) ? 1 : 0], planes[(i & 2) ? 3 : 2], planes[(i & 4) ? 5 : 4]);
  }
  return corners;
}

std::optional<ShadowProjection> fit_directional_shadow(const DoubleAabb& scene_bounds, const glm::dvec3& direction,
                                                       const std::array<glm::dvec3, 8>* view_corners, int map_size) {
  if (scene_bounds.empty() || !(glm::length(direction) > 0.0) || map_size < 1) return std::nullopt;
  ShadowProjection out;
  // Rotation only (eye at the world origin): the snapping grid below is then fixed in the world.
  out.view = light_view(glm::dvec3(0.0), glm::normalize(direction));
  const DoubleAabb scene = bounds_in(out.view, box_corners(scene_bounds));
  double x0 = scene.min.x, x1 = scene.max.x, y0 = scene.min.y, y1 = scene.max.y;
  if (view_corners) {
    // The part of the scene the camera can see, as light-space extents (nothing seen: the whole).
    DoubleAabb seen;
    for (const glm::dvec3& p : view_in_bounds(*view_corners, scene_bounds))
      seen.add(glm::dvec3(out.view * glm::dvec4(p, 1.0)));
    if (!seen.empty()) {
      x0 = std::max(x0, seen.min.x), x1 = std::min(x1, seen.max.x);
      y0 = std::max(y0, seen.min.y), y1 = std::min(y1, seen.max.y);
    }
  }
  // A square of side 2^(k/4) >= the extent (at most 19% more), on a grid of side / 8.
  const double extent = std::max({x1 - x0, y1 - y0, 1e-6 * std::max(1.0, glm::length(scene.max - scene.min))});
  const double quantized = std::exp2(std::ceil(4.0 * std::log2(extent)) / 4.0);
  const double grid = quantized / 8.0;
  const double side = quantized + grid;  // floor() below moves the start back by less than one grid step
  const double left = std::floor(x0 / grid) * grid, bottom = std::floor(y0 / grid) * grid;
  // Depth: the whole scene along the light, with a margin so no caster touches a clip plane.
  const double margin = 0.01 * (scene.max.z - scene.min.z) + 1e-6 * std::max(1.0, std::abs(scene.min.z));
  out.projection = glm::ortho(left, left + side, bottom, bottom + side, -scene.max.z - margin, -scene.min.z + margin);
  out.texel_world = side / map_size;
  return out;
}

std::optional<ShadowProjection> fit_spot_shadow(const DoubleAabb& scene_bounds, const glm::dvec3& position,
                                                const glm::dvec3& direction, double outer_cone, int map_size) {
  if (scene_bounds.empty() || !(glm::length(direction) > 0.0) || map_size < 1) return std::nullopt;
  const glm::dvec3 forward = glm::normalize(direction);
  double nearest = std::numeric_limits<double>::max(), farthest = -std::numeric_limits<double>::max();
  for (const glm::dvec3& c : box_corners(scene_bounds)) {
    const double d = glm::dot(c - position, forward);
    nearest = std::min(nearest, d);
    farthest = std::max(farthest, d);
  }
  if (!(farthest > 0.0)) return std::nullopt;
  constexpr double kMaxFarOverNear = 1.0e4;
  const double far_plane = farthest * 1.01;
  const double near_plane = std::max(far_plane / kMaxFarOverNear, nearest > 0.0 ? nearest * 0.9 : 0.0);
  // Two texels of margin so the filter's taps at the cone's rim stay inside the map.
  const double half = std::clamp(outer_cone, 1e-3, 80.0 * M_PI / 180.0);
  const double tan_half = std::tan(half) * (1.0 + 4.0 / map_size);
  ShadowProjection out;
  out.view = light_view(position, forward);
  out.projection = glm::perspective(2.0 * std::atan(tan_half), 1.0, near_plane, far_plane);
  out.perspective = true;
  out.texel_world = 2.0 * tan_half / map_size;
  return out;
}

int point_shadow_face(const glm::dvec3& d) {
  const glm::dvec3 a = glm::abs(d);
  const int axis = a.x >= a.y && a.x >= a.z ? 0 : a.y >= a.z ? 1 : 2;
  return 2 * axis + (d[axis] < 0.0 ? 1 : 0);
}

std::optional<ShadowProjection> fit_point_shadow(const DoubleAabb& scene_bounds, const glm::dvec3& position,
                                                 double range, int face, int map_size) {
  if (scene_bounds.empty() || face < 0 || face >= kPointFaces || map_size < 1) return std::nullopt;
  double farthest = 0.0;
  for (const glm::dvec3& c : box_corners(scene_bounds)) farthest = std::max(farthest, glm::length(c - position));
  const glm::dvec3 closest = glm::clamp(position, scene_bounds.min, scene_bounds.max);
  const double nearest = glm::length(closest - position);  // 0 with the light inside the bounds
  constexpr double kMaxFarOverNear = 1.0e4;
  double far_plane = farthest * 1.01 + 1e-6;
  if (range > 0.0) far_plane = std::min(far_plane, range);
  const double near_plane = std::max(far_plane / kMaxFarOverNear, 0.9 * std::min(nearest, far_plane / 2));
  const int axis = face / 2, b = (axis + 1) % 3, c = (axis + 2) % 3;
  const double sign = face % 2 == 0 ? 1.0 : -1.0;
  const double scale = 1.0 + 4.0 / map_size;
  // Column-major: m[column][row]. Rows: x = d[b] / scale, y = d[c] / scale, w = sign * d[axis],
  // z = the usual perspective depth of w (-1 at near, +1 at far).
  glm::dmat4 m(0.0);
  m[b][0] = 1.0 / scale;
  m[c][1] = 1.0 / scale;
  m[axis][2] = sign * (far_plane + near_plane) / (far_plane - near_plane);
  m[3][2] = -2.0 * far_plane * near_plane / (far_plane - near_plane);
  m[axis][3] = sign;
  ShadowProjection out;
  out.view = glm::translate(glm::dmat4(1.0), -position);
  out.projection = m;
  out.perspective = true;
  out.texel_world = 2.0 * scale / map_size;
  return out;
}

}  // namespace flythrough
