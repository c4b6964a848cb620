#include "inspect/path_check.h"

#include "inspect/geometry_index.h"
#include "inspect/posed_geometry.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace flythrough {

namespace {

struct ViewResult {
  double coverage = 0;
  bool near_clip = false;
};

// The point q seen by the camera at a depth below `near` (inside the frustum's part before the near plane).
bool inside_near_pyramid(const CameraSample& camera, double tan_y, double tan_x, const glm::dvec3& q, double near) {
  const glm::dvec3 e = q - camera.position;
  const double depth = glm::dot(e, camera.frame.forward);
  return depth > 0 && depth < near && std::abs(glm::dot(e, camera.frame.right())) <= depth * tan_x &&
         std::abs(glm::dot(e, camera.frame.up)) <= depth * tan_y;
}

ViewResult view_rays(const GeometryIndex& index, const CameraSample& camera, const CheckSettings& settings, double near,
                     const std::optional<NearestPoint>& nearest) {
  const double tan_y = std::tan(camera.fov_deg * 3.14159265358979323846 / 360), tan_x = tan_y * settings.aspect;
  ViewResult result;
  if (nearest && near > 0) result.near_clip = inside_near_pyramid(camera, tan_y, tan_x, nearest->point, near);
  if (!settings.coverage && !(near > 0 && nearest && nearest->distance < near * std::hypot(1, tan_x, tan_y)))
    return result;
  const int w = std::max(1, settings.grid_width), h = std::max(1, settings.grid_height);
  const glm::dvec3 right = camera.frame.right();
  int hits = 0;
  for (int j = 0; j < h; ++j) {
    for (int i = 0; i < w; ++i) {
      const double x = (2 * (i + 0.5) / w - 1) * tan_x, y = (1 - 2 * (j + 0.5) / h) * tan_y;
      const glm::dvec3 dir = glm::normalize(camera.frame.forward + x * right + y * camera.frame.up);
      const auto d = index.ray_distance(camera.position, dir, std::numeric_limits<float>::max());
      if (!d) continue;
      ++hits;
      if (near > 0 && *d * glm::dot(dir, camera.frame.forward) < near) result.near_clip = true;
    }
  }
  result.coverage = double(hits) / (double(w) * h);
  return result;
}

// The crossings between frame `frame` and the next grid frame, as the frames nearest each crossing.
void segment_crossings(const GeometryIndex& index, const CameraPath& path, int frame, double fps,
                       std::optional<double> clearance, std::vector<int>& out) {
  const double t0 = frame / fps, t1 = std::min((frame + 1) / fps, path.duration());
  if (!(t1 > t0)) return;
  const glm::dvec3 p0 = path.at(t0).position, p1 = path.at(t1).position;
  const double chord = glm::length(p1 - p0);
  int steps = kMinSubsteps;
  if (clearance && *clearance > 0)
    steps = int(std::clamp(std::ceil(chord / *clearance), double(kMinSubsteps), double(kMaxSubsteps)));
  else if (clearance) steps = kMaxSubsteps;
  glm::dvec3 from = p0;
  for (int k = 1; k <= steps; ++k) {
    const double ta = t0 + (t1 - t0) * (k - 1) / steps, tb = t0 + (t1 - t0) * k / steps;
    const glm::dvec3 to = k == steps ? p1 : path.at(tb).position;
    if (const auto hit = index.first_hit(from, to)) {
      const int nearest_frame = int(std::lround((ta + *hit * (tb - ta)) * fps));
      if (out.empty() || out.back() != nearest_frame) out.push_back(nearest_frame);
    }
    from = to;
  }
}

Aabb soup_bounds(const TriangleSoup& soup) {
  Aabb bounds;
  for (const std::uint32_t i : soup.indices) bounds.add(soup.vertices[i]);
  return bounds;
}

}  // namespace

Result<PathCheck> check_path(const CameraPath& path, const Scene& scene, const AnimationSelection* selection,
                             const CheckSettings& settings) {
  Result<GeometryIndex> index = GeometryIndex::create();
  if (!index) return fail(index.error());
  PathCheck check;
  check.animated = selection && !selection->empty() && scene_moves(scene);
  TriangleSoup soup;
  pose_triangles(scene, nullptr, soup);
  check.triangles = soup.triangle_count();
  index->set_triangles(soup);
  Aabb bounds = soup_bounds(soup);
  ScenePose pose;
  for (size_t n = 0; n < settings.frames.size(); ++n) {
    FrameCheck row;
    row.frame = settings.frames[n];
    row.time = row.frame / settings.fps;
    if (check.animated) {
      evaluate_pose(scene, *selection, row.time, pose);
      pose_triangles(scene, &pose, soup);
      index->set_triangles(soup);
      bounds = soup_bounds(soup);
    }
    const CameraSample camera = path.at(row.time);
    if (settings.motion) row.motion = motion_derivatives(path, row.time);
    else row.motion.position = camera.position;
    const std::optional<NearestPoint> nearest = index->nearest(camera.position);
    if (nearest) row.clearance = nearest->distance;
    const double near = settings.near_plane ? settings.near_plane(camera, bounds) : 0;
    const ViewResult view = view_rays(*index, camera, settings, near, nearest);
    row.coverage = view.coverage;
    row.near_clip = view.near_clip;
    if (row.near_clip) check.near_clip_frames.push_back(row.frame);
    if (row.time < path.duration())
      segment_crossings(*index, path, row.frame, settings.fps, row.clearance, check.collision_frames);
    check.frames.push_back(std::move(row));
  }
  std::sort(check.collision_frames.begin(), check.collision_frames.end());
  check.collision_frames.erase(std::unique(check.collision_frames.begin(), check.collision_frames.end()),
                               check.collision_frames.end());
  return check;
}

}  // namespace flythrough
