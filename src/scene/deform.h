// What skins, morph targets and EXT_mesh_gpu_instancing do to a draw's place in the world, without
// GL: the joint matrices of a skin in a pose, and conservative world bounds of a deformed draw
// (for the scene's bounds at load and the renderer's culling per pose).
//
//   std::vector<glm::mat4> joints = flythrough::joint_matrices(scene.skins[0], scene.node_world);
//   flythrough::Aabb box = flythrough::deformed_bounds(scene, scene.draws[0], scene.node_world, {});
//
// Bounds, and why they contain every drawn vertex:
//   morphs: the rest box plus, per target t, w_t times the box of t's position deltas (a sum of
//     boxes contains the sum of their points);
//   skins: the union over the skin's joints of J_k applied to the morphed box's 8 corners; a skinned
//     vertex sum_k w_k J_k p (weights >= 0, sum 1, which the loader ensures) lies in the convex hull
//     of the J_k p, and each J_k p in the box of J_k's corners;
//   instances: the union over instances of (world * instance) applied to the corners.
#pragma once

#include "base/error.h"
#include "scene/scene.h"

#include <glm/mat4x4.hpp>

#include <cstddef>
#include <vector>

namespace flythrough {

// JOINTS_n are 16-bit (the loader clamps them to 65535), so a draw can reach only a skin's first 65536
// joints: the renderer uploads those, once per skin (a joint matrix does not depend on the skinned node).
inline constexpr std::size_t kMaxUsableJoints = 65536;

// min(skin.joints.size(), kMaxUsableJoints): the joint matrices a draw of `skin` can use.
std::size_t usable_joints(const Skin& skin);

// jointMatrix[k] = node_world[skin.joints[k]] * skin.inverse_bind[k] (a joint past node_world: identity),
// for k below usable_joints(skin).
std::vector<glm::mat4> joint_matrices(const Skin& skin, const std::vector<glm::mat4>& node_world);

// The draw's morph weights in a pose: `pose_weights` when it has one per target, else draw.weights.
const std::vector<float>& draw_weights(const DrawInstance& draw, const std::vector<float>& pose_weights);

// Local bounds of `prim` with morph `weights` applied (conservative, see above).
Aabb morphed_bounds(const Primitive& prim, const std::vector<float>& weights);

// World bounds of `draw` in the pose `node_world` with morph weights `pose_weights` (empty: the
// draw's defaults); conservative, see above. An unskinned draw uses node_world[draw.node] when the
// node is in range, else draw.world.
Aabb deformed_bounds(const Scene& scene, const DrawInstance& draw, const std::vector<glm::mat4>& node_world,
                     const std::vector<float>& pose_weights);

// validate_scene's checks of the skin, morph and instance fields: array lengths (one per vertex,
// one inverse bind matrix per joint, one weight per target), skin indices, joint indices below
// the skin's joint count. Status error names the draw, skin or primitive.
Status validate_deformation(const Scene& scene);

}  // namespace flythrough
