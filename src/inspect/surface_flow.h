// Optical flow from the posed geometry on the CPU (docs/dataset.md, the `flow` and `backward_flow`
// passes): for each pixel centre of one camera, the surface its ray hits first (Embree), that same
// triangle and barycentric point posed at the other frame's time (found by its source id, so triangles
// dropped for non-finite vertices do not shift the others), projected with the other frame's camera,
// minus the pixel centre. Occluded: the point is off screen or behind the other camera's near plane,
// or the other camera's ray to it meets another triangle first (kOcclusionTolerance).
//
//   auto here = posed_surfaces(scene, &pose_k);        // once per frame time; const, shareable
//   auto there = posed_surfaces(scene, &pose_k1);
//   FlowField f = surface_flow(**here, camera_k, **there, camera_k1);   // f.x[i], f.y[i]: pixels
#pragma once

#include "base/error.h"
#include "inspect/geometry_index.h"
#include "inspect/posed_geometry.h"

#include <glm/vec3.hpp>

#include <cstdint>
#include <memory>
#include <vector>

namespace flythrough {

// A pinhole camera as the renderer draws it: OpenGL axes in world space (orthonormal: right, up, and
// back = -forward), the vertical fov, the image size and the near plane (eye-space depth).
struct FlowCamera {
  glm::dvec3 eye{0}, right{1, 0, 0}, up{0, 1, 0}, back{0, 0, 1};
  double tan_half_fov_y = 0.5;
  int width = 0, height = 0;
  double near_plane = 0;
};

// The scene's triangles at one time with their BVH and the map from source id to soup triangle.
struct PosedSurfaces {
  static constexpr std::uint32_t kDropped = 0xffffffffu;
  TriangleSoup soup;
  GeometryIndex index;
  std::vector<std::uint32_t> triangle_of_source;  // kDropped: not in this pose's soup
};

// Poses the scene (pose_triangles; nullptr: the rest pose) and builds its index. An Error when
// Embree cannot start.
Result<std::shared_ptr<const PosedSurfaces>> posed_surfaces(const Scene& scene, const ScenePose* pose);

// Per pixel, top row first: flow in pixels (x right, y down), valid (a surface is under the pixel
// centre and is posed at the other time) and occluded (valid, but hidden or off screen there).
struct FlowField {
  int width = 0, height = 0;
  std::vector<float> x, y;
  std::vector<std::uint8_t> valid, occluded;
};

// Zero flow, nothing valid: the last frame's forward flow and the first frame's backward flow.
FlowField empty_flow(int width, int height);

// A point nearer to the other camera than (1 - tolerance) times its distance hides the surface point:
// 1e-3 of the distance (1 cm at 10 m) is far above Embree's float hit error (~1e-6 relative) and
// below any gap a scene models on purpose.
inline constexpr double kOcclusionTolerance = 1e-3;

// The flow of `from`'s pixels to `to`'s image, `here` posed at from's time and `there` at to's.
FlowField surface_flow(const PosedSurfaces& here, const FlowCamera& from, const PosedSurfaces& there,
                       const FlowCamera& to);

}  // namespace flythrough
