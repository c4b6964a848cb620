#include "inspect/surface_flow.h"

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include <cmath>
#include <limits>
#include <optional>

namespace flythrough {

Result<std::shared_ptr<const PosedSurfaces>> posed_surfaces(const Scene& scene, const ScenePose* pose) {
  auto index = GeometryIndex::create();
  if (!index) return fail(index.error());
  auto posed = std::make_shared<PosedSurfaces>(PosedSurfaces{{}, std::move(*index), {}});
  pose_triangles(scene, pose, posed->soup);
  posed->index.set_triangles(posed->soup);
  posed->triangle_of_source.assign(posed->soup.source_count, PosedSurfaces::kDropped);
  for (std::size_t t = 0; t < posed->soup.source.size(); ++t)
    posed->triangle_of_source[posed->soup.source[t]] = std::uint32_t(t);
  return std::shared_ptr<const PosedSurfaces>(std::move(posed));
}

FlowField empty_flow(int width, int height) {
  const std::size_t n = std::size_t(width) * std::size_t(height);
  return {width,
          height,
          std::vector<float>(n, 0.0f),
          std::vector<float>(n, 0.0f),
          std::vector<std::uint8_t>(n, 0),
          std::vector<std::uint8_t>(n, 0)};
}

namespace {

struct Corners {
  glm::dvec3 a, b, c;
};

Corners corners(const TriangleSoup& soup, std::uint32_t triangle) {
  const std::uint32_t* t = &soup.indices[3 * std::size_t(triangle)];
  return {glm::dvec3(soup.vertices[t[0]]), glm::dvec3(soup.vertices[t[1]]), glm::dvec3(soup.vertices[t[2]])};
}

// Barycentrics (u, v) of the ray's crossing of the triangle's plane (Moeller-Trumbore in double: Embree's
// float hit picks the triangle, this places the point), nullopt for a ray parallel to the plane.
std::optional<glm::dvec2> barycentrics(const Corners& t, const glm::dvec3& origin, const glm::dvec3& dir) {
  const glm::dvec3 e1 = t.b - t.a, e2 = t.c - t.a, p = glm::cross(dir, e2);
  const double det = glm::dot(e1, p);
  if (!(std::abs(det) > 0)) return std::nullopt;
  const glm::dvec3 s = origin - t.a, q = glm::cross(s, e1);
  return glm::dvec2(glm::dot(s, p) / det, glm::dot(dir, q) / det);
}

// The unit direction of pixel centre (x + 0.5, y + 0.5) in world space, as the projection draws it.
glm::dvec3 pixel_ray(const FlowCamera& c, int x, int y) {
  const double tan_y = c.tan_half_fov_y, tan_x = tan_y * c.width / c.height;
  const double dx = (2 * (x + 0.5) / c.width - 1) * tan_x, dy = (1 - 2 * (y + 0.5) / c.height) * tan_y;
  return glm::normalize(c.right * dx + c.up * dy - c.back);
}

// Where the camera draws world point p, in pixels (x right, y down, pixel centres at +0.5); nullopt
// behind the near plane.
std::optional<glm::dvec2> project(const FlowCamera& c, const glm::dvec3& p) {
  const glm::dvec3 rel = p - c.eye;
  const double depth = -glm::dot(rel, c.back);
  if (!(depth > c.near_plane)) return std::nullopt;
  const double tan_y = c.tan_half_fov_y, tan_x = tan_y * c.width / c.height;
  const double xn = glm::dot(rel, c.right) / (depth * tan_x), yn = glm::dot(rel, c.up) / (depth * tan_y);
  return glm::dvec2((xn + 1) * 0.5 * c.width, (1 - yn) * 0.5 * c.height);
}

// The near plane as a distance along a unit ray of the camera.
double near_along(const FlowCamera& c, const glm::dvec3& dir) { return c.near_plane / -glm::dot(dir, c.back); }

// Whether the renderer draws triangle t seen along dir: single-sided materials cull their back faces.
bool drawn_side(const TriangleSoup& soup, std::uint32_t t, const glm::dvec3& dir) {
  const std::int8_t front = t < soup.front.size() ? soup.front[t] : 0;
  if (front == 0) return true;
  const Corners c = corners(soup, t);
  const double facing = glm::dot(glm::cross(c.b - c.a, c.c - c.a), dir);  // < 0: the CCW side faces the eye
  return front > 0 ? facing < 0 : facing > 0;
}

// The first triangle along the ray that the renderer draws (culled back faces are passed through, at
// most kMaxCulledHits of them: past that the ray counts as meeting nothing).
constexpr int kMaxCulledHits = 64;
std::optional<RayHit> first_drawn(const PosedSurfaces& s, const glm::dvec3& origin, const glm::dvec3& dir,
                                  double min_distance, double max_distance) {
  for (int culled = 0; culled < kMaxCulledHits; ++culled) {
    const auto hit = s.index.ray_hit(origin, dir, min_distance, max_distance);
    if (!hit || drawn_side(s.soup, hit->triangle, dir)) return hit;
    min_distance = double(std::nextafter(float(hit->distance), std::numeric_limits<float>::infinity()));
  }
  return std::nullopt;
}

// Whether `to` does not see p on `triangle`: its culled back, or another drawn triangle in front.
bool hidden(const PosedSurfaces& there, const FlowCamera& to, const glm::dvec3& p, std::uint32_t triangle) {
  const double d = glm::length(p - to.eye);
  if (!(d > 0)) return true;
  const glm::dvec3 dir = (p - to.eye) / d;
  if (!drawn_side(there.soup, triangle, dir)) return true;
  const auto hit = first_drawn(there, to.eye, dir, near_along(to, dir), d * (1 - kOcclusionTolerance));
  return hit && hit->triangle != triangle;
}

struct PixelFlow {
  glm::dvec2 flow{0};
  bool valid = false, occluded = false;
};

PixelFlow pixel_flow(const PosedSurfaces& here, const FlowCamera& from, const PosedSurfaces& there,
                     const FlowCamera& to, int x, int y) {
  const glm::dvec3 dir = pixel_ray(from, x, y);
  const auto hit = first_drawn(here, from.eye, dir, near_along(from, dir), std::numeric_limits<double>::infinity());
  if (!hit) return {};
  const auto uv = barycentrics(corners(here.soup, hit->triangle), from.eye, dir);
  const std::uint32_t source = here.soup.source[hit->triangle];
  const std::uint32_t moved =
      source < there.triangle_of_source.size() ? there.triangle_of_source[source] : PosedSurfaces::kDropped;
  if (!uv) return {};
  if (moved == PosedSurfaces::kDropped) return {{0, 0}, false, true};  // gone at the other time
  const Corners t = corners(there.soup, moved);
  const glm::dvec3 p = (1 - uv->x - uv->y) * t.a + uv->x * t.b + uv->y * t.c;
  const auto seen = project(to, p);
  if (!seen) return {{0, 0}, false, true};  // behind the other camera: no image position to move to
  PixelFlow out{*seen - glm::dvec2(x + 0.5, y + 0.5), true, false};
  out.occluded =
      seen->x < 0 || seen->y < 0 || seen->x >= to.width || seen->y >= to.height || hidden(there, to, p, moved);
  return out;
}

}  // namespace

FlowField surface_flow(const PosedSurfaces& here, const FlowCamera& from, const PosedSurfaces& there,
                       const FlowCamera& to) {
  FlowField out = empty_flow(from.width, from.height);
  for (int y = 0; y < from.height; ++y) {
    for (int x = 0; x < from.width; ++x) {
      const PixelFlow f = pixel_flow(here, from, there, to, x, y);
      const std::size_t i = std::size_t(y) * std::size_t(from.width) + std::size_t(x);
      out.x[i] = float(f.flow.x);
      out.y[i] = float(f.flow.y);
      out.valid[i] = f.valid ? 1 : 0;
      out.occluded[i] = f.occluded ? 1 : 0;
    }
  }
  return out;
}

}  // namespace flythrough
