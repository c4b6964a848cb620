#include "inspect/geometry_index.h"

#include <embree3/rtcore.h>
#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace flythrough {

struct GeometryIndex::State {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  RTCGeometry geometry = nullptr;
  std::vector<glm::vec3> vertices;
  std::vector<std::uint32_t> indices;
  ~State() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
  }
};

GeometryIndex::GeometryIndex(std::unique_ptr<State> state) : state_(std::move(state)) {}
GeometryIndex::GeometryIndex(GeometryIndex&&) noexcept = default;
GeometryIndex& GeometryIndex::operator=(GeometryIndex&&) noexcept = default;
GeometryIndex::~GeometryIndex() = default;

Result<GeometryIndex> GeometryIndex::create() {
  auto state = std::make_unique<State>();
  state->device = rtcNewDevice(nullptr);
  if (!state->device)
    return fail("", "",
                "Embree: cannot create a device (error " + std::to_string(int(rtcGetDeviceError(nullptr))) + ")");
  return GeometryIndex(std::move(state));
}

namespace {

// A new triangle geometry over the state's arrays (shared buffers: Embree reads our vectors, which need
// 16 bytes of padding past the last vertex for its SSE loads).
RTCGeometry make_geometry(RTCDevice device, const std::vector<glm::vec3>& vertices,
                          const std::vector<std::uint32_t>& indices) {
  RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
  rtcSetSharedGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, vertices.data(), 0,
                             sizeof(glm::vec3), vertices.size() - 1);
  rtcSetSharedGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, indices.data(), 0,
                             3 * sizeof(std::uint32_t), indices.size() / 3);
  rtcSetGeometryBuildQuality(geometry, RTC_BUILD_QUALITY_REFIT);
  rtcCommitGeometry(geometry);
  return geometry;
}

}  // namespace

void GeometryIndex::set_triangles(const TriangleSoup& soup) {
  State& s = *state_;
  const bool refit = s.scene && s.geometry && soup.indices == s.indices && soup.vertices.size() == s.vertices.size();
  if (refit) {
    std::copy(soup.vertices.begin(), soup.vertices.end(), s.vertices.begin());
    rtcUpdateGeometryBuffer(s.geometry, RTC_BUFFER_TYPE_VERTEX, 0);
    rtcCommitGeometry(s.geometry);
    rtcCommitScene(s.scene);
    return;
  }
  if (s.scene) rtcReleaseScene(s.scene);
  s.scene = rtcNewScene(s.device);
  s.geometry = nullptr;
  rtcSetSceneFlags(s.scene, RTC_SCENE_FLAG_ROBUST | RTC_SCENE_FLAG_DYNAMIC);
  s.vertices.reserve(soup.vertices.size() + 2);  // the padding make_geometry's comment asks for
  s.vertices.assign(soup.vertices.begin(), soup.vertices.end());
  s.indices = soup.indices;
  if (!s.indices.empty()) {
    s.vertices.push_back(glm::vec3(0));  // padding, not referenced
    s.geometry = make_geometry(s.device, s.vertices, s.indices);
    s.vertices.pop_back();
    rtcAttachGeometry(s.scene, s.geometry);
    rtcReleaseGeometry(s.geometry);  // the scene holds it
  }
  rtcCommitScene(s.scene);
}

std::size_t GeometryIndex::triangle_count() const { return state_->indices.size() / 3; }

glm::dvec3 closest_point_on_triangle(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b,
                                     const glm::dvec3& c) {
  const glm::dvec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const glm::dvec3 bp = p - b;
  const double d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + ab * (d1 / (d1 - d3));
  const glm::dvec3 cp = p - c;
  const double d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + ac * (d2 / (d2 - d6));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  const double denom = 1 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

namespace {

struct NearestSearch {
  const GeometryIndex::State* state;
  glm::dvec3 p;
  NearestPoint best{glm::dvec3(0), std::numeric_limits<double>::infinity()};
};

}  // namespace

// Embree calls this for each triangle whose leaf box meets the query sphere; shrinking the radius prunes.
static bool nearest_callback(RTCPointQueryFunctionArguments* args) {
  auto* search = static_cast<NearestSearch*>(args->userPtr);
  const auto& s = *search->state;
  const std::uint32_t* tri = &s.indices[3 * size_t(args->primID)];
  const glm::dvec3 q = closest_point_on_triangle(search->p, glm::dvec3(s.vertices[tri[0]]),
                                                 glm::dvec3(s.vertices[tri[1]]), glm::dvec3(s.vertices[tri[2]]));
  const double d = glm::length(q - search->p);
  if (!(d < search->best.distance)) return false;
  search->best = {q, d};
  args->query->radius = float(d);
  return true;
}

std::optional<NearestPoint> GeometryIndex::nearest(const glm::dvec3& p) const {
  if (!state_->scene || state_->indices.empty()) return std::nullopt;
  RTCPointQuery query;
  query.x = float(p.x), query.y = float(p.y), query.z = float(p.z);
  query.time = 0;
  query.radius = std::numeric_limits<float>::infinity();
  RTCPointQueryContext context;
  rtcInitPointQueryContext(&context);
  NearestSearch search{state_.get(), p};
  rtcPointQuery(state_->scene, &query, &context, nearest_callback, &search);
  if (!std::isfinite(search.best.distance)) return std::nullopt;
  return search.best;
}

std::optional<RayHit> GeometryIndex::ray_hit(const glm::dvec3& origin, const glm::dvec3& dir, double min_distance,
                                             double max_distance) const {
  if (!state_->scene || state_->indices.empty() || !(max_distance > min_distance)) return std::nullopt;
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit hit{};
  hit.ray.org_x = float(origin.x), hit.ray.org_y = float(origin.y), hit.ray.org_z = float(origin.z);
  hit.ray.dir_x = float(dir.x), hit.ray.dir_y = float(dir.y), hit.ray.dir_z = float(dir.z);
  hit.ray.tnear = float(std::max(0.0, min_distance));
  hit.ray.tfar = float(max_distance);
  hit.ray.mask = 0xffffffffu;
  hit.ray.flags = 0;
  hit.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(state_->scene, &context, &hit);
  if (hit.hit.geomID == RTC_INVALID_GEOMETRY_ID) return std::nullopt;
  return RayHit{double(hit.ray.tfar), hit.hit.primID};
}

std::optional<double> GeometryIndex::ray_distance(const glm::dvec3& origin, const glm::dvec3& dir,
                                                  double max_distance) const {
  const std::optional<RayHit> hit = ray_hit(origin, dir, 0, max_distance);
  if (!hit) return std::nullopt;
  return hit->distance;
}

std::optional<double> GeometryIndex::first_hit(const glm::dvec3& from, const glm::dvec3& to) const {
  const double length = glm::length(to - from);
  if (!(length > 0)) return std::nullopt;
  const std::optional<double> d = ray_distance(from, (to - from) / length, length);
  if (!d) return std::nullopt;
  return std::min(1.0, *d / length);
}

}  // namespace flythrough
