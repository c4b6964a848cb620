// A scene's triangles in world space as posed at one time, on the CPU: node animation (the pose's
// node_world), morph targets (position deltas times the pose's weights), skins (sum_k w_k J_k p with
// J_k = node_world[joint k] * inverseBind k, both weight sets) and EXT_mesh_gpu_instancing (world * instance),
// the same rules the renderer's shaders apply (shaders/skinning.glsl), so the geometry that `check` queries
// is the geometry that is drawn. One flat triangle soup: what the Embree scene (geometry_index.h) holds.
//
//   TriangleSoup soup;
//   ScenePose pose = evaluate_pose(scene, selection, t);
//   pose_triangles(scene, &pose, soup);   // nullptr: the rest pose
//   index.set_triangles(soup);
#pragma once

#include "scene/pose.h"
#include "scene/scene.h"

#include <glm/vec3.hpp>

#include <cstdint>
#include <vector>

namespace flythrough {

struct TriangleSoup {
  std::vector<glm::vec3> vertices;
  std::vector<std::uint32_t> indices;  // 3 per triangle
  // Per triangle: its place in the scene's enumeration of every triangle of every draw and instance,
  // the same at every pose (dropped triangles leave gaps), so a triangle can be found at another time.
  std::vector<std::uint32_t> source;
  std::uint32_t source_count = 0;  // triangles enumerated, dropped ones included
  // Per triangle, which side the renderer draws: 0 both (double-sided material), +1 the side its
  // stored winding (a, b, c) shows counter-clockwise, -1 the other (a mirroring node transform).
  std::vector<std::int8_t> front;
  std::size_t triangle_count() const { return indices.size() / 3; }
};

// Replaces `out`'s contents (keeping its storage) with every draw of `scene` in `pose` (nullptr: the rest
// pose, Scene::node_world and the draws' own weights). Triangles with a non-finite vertex are left out.
void pose_triangles(const Scene& scene, const ScenePose* pose, TriangleSoup& out);

// Whether any draw's geometry can change with the pose: the scene has animations and something to move.
bool scene_moves(const Scene& scene);

}  // namespace flythrough
