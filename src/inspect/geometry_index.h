// GeometryIndex: a triangle soup (posed_geometry.h) in an Embree 3 BVH, and the queries `check` makes of
// it: the nearest point of any triangle to a point (rtcPointQuery: clearance), the first triangle a segment
// crosses (rtcIntersect1: collision, coverage, near clip). A static scene is built once; set_triangles again
// with the same triangle count refits the BVH in place (RTC_BUILD_QUALITY_REFIT), any other count rebuilds.
// Queries are const and may run from several threads at once.
//
//   Result<GeometryIndex> index = GeometryIndex::create();
//   index->set_triangles(soup);
//   std::optional<NearestPoint> near = index->nearest(glm::dvec3(0, 1, 0));   // nullopt: no triangles
//   std::optional<double> hit = index->first_hit(from, to);                   // fraction of the way, 0..1
#pragma once

#include "base/error.h"
#include "inspect/posed_geometry.h"

#include <glm/vec3.hpp>

#include <cstdint>
#include <memory>
#include <optional>

namespace flythrough {

// A ray's first triangle: the distance along the ray and the triangle's place in the soup.
struct RayHit {
  double distance = 0;
  std::uint32_t triangle = 0;
};

struct NearestPoint {
  glm::dvec3 point{0};
  double distance = 0;
};

class GeometryIndex {
 public:
  // An Error when Embree cannot start (its message in `what`).
  static Result<GeometryIndex> create();
  GeometryIndex(GeometryIndex&&) noexcept;
  GeometryIndex& operator=(GeometryIndex&&) noexcept;
  ~GeometryIndex();

  // Copies the soup in (the index keeps its own vertices) and commits the BVH.
  void set_triangles(const TriangleSoup& soup);
  std::size_t triangle_count() const;

  std::optional<NearestPoint> nearest(const glm::dvec3& p) const;
  // The first crossing of the segment from -> to, as a fraction of its length in [0, 1].
  std::optional<double> first_hit(const glm::dvec3& from, const glm::dvec3& to) const;
  // Distance along the unit direction `dir` from `origin` to the first triangle, up to `max_distance`.
  std::optional<double> ray_distance(const glm::dvec3& origin, const glm::dvec3& dir, double max_distance) const;
  // The same, with which triangle it is; hits nearer than `min_distance` are ignored (a near plane).
  std::optional<RayHit> ray_hit(const glm::dvec3& origin, const glm::dvec3& dir, double min_distance,
                                double max_distance) const;

  struct State;  // the Embree handles and the index's copy of the soup (geometry_index.cpp)

 private:
  explicit GeometryIndex(std::unique_ptr<State> state);
  std::unique_ptr<State> state_;
};

// The point of triangle (a, b, c) nearest to p (Ericson, Real-Time Collision Detection, 5.1.5).
glm::dvec3 closest_point_on_triangle(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b,
                                     const glm::dvec3& c);

}  // namespace flythrough
