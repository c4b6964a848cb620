#include "inspect/posed_geometry.h"

#include "scene/deform.h"

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include <cmath>

namespace flythrough {

namespace {

// Positions with the morph weights applied (the rest positions when there are none).
void morphed_positions(const Primitive& prim, const std::vector<float>& weights, std::vector<glm::vec3>& out) {
  out = prim.positions;
  for (size_t t = 0; t < prim.targets.size() && t < weights.size(); ++t) {
    const std::vector<glm::vec3>& deltas = prim.targets[t].positions;
    if (weights[t] == 0 || deltas.size() != out.size()) continue;
    for (size_t v = 0; v < out.size(); ++v) out[v] += weights[t] * deltas[v];
  }
}

// sum_k w_k J_k p over both joint sets; a joint index past the matrices counts as identity.
glm::vec3 skinned(const Primitive& prim, size_t v, const std::vector<glm::mat4>& joints, const glm::vec3& p) {
  glm::vec4 sum(0.0f);
  const auto add = [&](const std::vector<glm::u16vec4>& js, const std::vector<glm::vec4>& ws) {
    if (v >= js.size() || v >= ws.size()) return;
    for (int k = 0; k < 4; ++k) {
      if (ws[v][k] == 0) continue;
      const glm::mat4 m = js[v][k] < joints.size() ? joints[js[v][k]] : glm::mat4(1.0f);
      sum += ws[v][k] * (m * glm::vec4(p, 1.0f));
    }
  };
  add(prim.joints0, prim.weights0);
  add(prim.joints1, prim.weights1);
  return glm::vec3(sum);
}

bool finite(const glm::vec3& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

// Appends the primitive's triangles with its world-space vertices `world`, leaving out non-finite ones.
void append(const Primitive& prim, const std::vector<glm::vec3>& world, std::int8_t front, TriangleSoup& out) {
  const auto base = static_cast<std::uint32_t>(out.vertices.size());
  out.vertices.insert(out.vertices.end(), world.begin(), world.end());
  for (size_t i = 0; i + 2 < prim.indices.size(); i += 3) {
    const std::uint32_t source = out.source_count++;
    const std::uint32_t a = prim.indices[i], b = prim.indices[i + 1], c = prim.indices[i + 2];
    if (a >= world.size() || b >= world.size() || c >= world.size()) continue;
    if (!finite(world[a]) || !finite(world[b]) || !finite(world[c])) continue;
    out.indices.insert(out.indices.end(), {base + a, base + b, base + c});
    out.source.push_back(source);
    out.front.push_back(front);
  }
}

}  // namespace

void pose_triangles(const Scene& scene, const ScenePose* pose, TriangleSoup& out) {
  out.vertices.clear();
  out.indices.clear();
  out.source.clear();
  out.front.clear();
  out.source_count = 0;
  const std::vector<glm::mat4>& node_world = pose ? pose->node_world : scene.node_world;
  static const std::vector<float> no_weights;
  std::vector<glm::vec3> local, world;
  for (const DrawInstance& draw : scene.draws) {
    if (draw.primitive < 0 || size_t(draw.primitive) >= scene.primitives.size()) continue;
    const Primitive& prim = scene.primitives[size_t(draw.primitive)];
    const bool has_node = draw.node >= 0 && size_t(draw.node) < node_world.size();
    const std::vector<float>& pose_weights = pose && draw.node >= 0 && size_t(draw.node) < pose->node_weights.size()
                                                 ? pose->node_weights[size_t(draw.node)]
                                                 : no_weights;
    const bool double_sided = prim.material >= 0 && size_t(prim.material) < scene.materials.size() &&
                              scene.materials[size_t(prim.material)].double_sided;
    morphed_positions(prim, draw_weights(draw, pose_weights), local);
    world.resize(local.size());
    if (draw.skin >= 0 && size_t(draw.skin) < scene.skins.size()) {
      const std::vector<glm::mat4> joints = joint_matrices(scene.skins[size_t(draw.skin)], node_world);
      for (size_t v = 0; v < local.size(); ++v) world[v] = skinned(prim, v, joints, local[v]);
      // The renderer keeps a skinned draw's rest winding (render/draw_pose.cpp).
      append(prim, world, double_sided ? 0 : draw.flips_winding ? -1 : 1, out);
      continue;
    }
    const glm::mat4 placed = has_node && pose ? node_world[size_t(draw.node)] : draw.world;
    // As render/draw_pose.cpp: the node's transform (not an instance's) mirrors the winding.
    const std::int8_t front = double_sided ? 0 : glm::determinant(glm::dmat4(placed)) < 0 ? -1 : 1;
    const std::vector<glm::mat4> one{glm::mat4(1.0f)};
    for (const glm::mat4& instance : draw.instances.empty() ? one : draw.instances) {
      const glm::mat4 m = placed * instance;
      for (size_t v = 0; v < local.size(); ++v) world[v] = glm::vec3(m * glm::vec4(local[v], 1.0f));
      append(prim, world, front, out);
    }
  }
}

bool scene_moves(const Scene& scene) { return !scene.animations.empty() && !scene.draws.empty(); }

}  // namespace flythrough
