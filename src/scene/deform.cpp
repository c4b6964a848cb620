#include "scene/deform.h"

#include <algorithm>
#include <cstddef>
#include <string>

namespace flythrough {

namespace {

void add_corners(const glm::mat4& m, const Aabb& box, Aabb& out) {
  for (int c = 0; c < 8; ++c) {
    const glm::vec3 corner((c & 1) ? box.max.x : box.min.x, (c & 2) ? box.max.y : box.min.y,
                           (c & 4) ? box.max.z : box.min.z);
    out.add(glm::vec3(m * glm::vec4(corner, 1.0f)));
  }
}

}  // namespace

std::size_t usable_joints(const Skin& skin) { return std::min(skin.joints.size(), kMaxUsableJoints); }

std::vector<glm::mat4> joint_matrices(const Skin& skin, const std::vector<glm::mat4>& node_world) {
  std::vector<glm::mat4> out(usable_joints(skin), glm::mat4(1.0f));
  for (std::size_t k = 0; k < out.size(); ++k) {
    const int j = skin.joints[k];
    const glm::mat4 world = j >= 0 && static_cast<std::size_t>(j) < node_world.size() ? node_world[j] : glm::mat4(1.0f);
    out[k] = world * (k < skin.inverse_bind.size() ? skin.inverse_bind[k] : glm::mat4(1.0f));
  }
  return out;
}

const std::vector<float>& draw_weights(const DrawInstance& draw, const std::vector<float>& pose_weights) {
  return !pose_weights.empty() && pose_weights.size() == draw.weights.size() ? pose_weights : draw.weights;
}

Aabb morphed_bounds(const Primitive& prim, const std::vector<float>& weights) {
  Aabb box = prim.bounds;
  if (box.empty()) return box;
  for (std::size_t t = 0; t < prim.targets.size() && t < weights.size(); ++t) {
    const Aabb& d = prim.targets[t].bounds;
    const float w = weights[t];
    if (d.empty() || w == 0) continue;
    box.min += glm::min(w * d.min, w * d.max);
    box.max += glm::max(w * d.min, w * d.max);
  }
  return box;
}

Aabb deformed_bounds(const Scene& scene, const DrawInstance& draw, const std::vector<glm::mat4>& node_world,
                     const std::vector<float>& pose_weights) {
  const Primitive& prim = scene.primitives[static_cast<std::size_t>(draw.primitive)];
  const Aabb local = morphed_bounds(prim, draw_weights(draw, pose_weights));
  Aabb out;
  if (local.empty()) return out;
  if (draw.skin >= 0 && static_cast<std::size_t>(draw.skin) < scene.skins.size()) {
    for (const glm::mat4& j : joint_matrices(scene.skins[static_cast<std::size_t>(draw.skin)], node_world)) {
      add_corners(j, local, out);
    }
    return out;
  }
  const bool posed = draw.skin < 0 && draw.node >= 0 && static_cast<std::size_t>(draw.node) < node_world.size();
  const glm::mat4 world = posed ? node_world[static_cast<std::size_t>(draw.node)] : draw.world;
  if (draw.instances.empty()) {
    add_corners(world, local, out);
  } else {
    for (const glm::mat4& inst : draw.instances) add_corners(world * inst, local, out);
  }
  return out;
}

namespace {

std::string indexed(const char* array, std::size_t i) { return std::string(array) + "[" + std::to_string(i) + "]"; }

Status validate_skinned_primitive(const Primitive& p, const std::string& where) {
  const std::size_t n = p.positions.size();
  const bool sizes_ok = (p.joints0.size() == n && p.weights0.size() == n) || (p.joints0.empty() && p.weights0.empty());
  const bool set1_ok = (p.joints1.size() == p.joints0.size() && p.weights1.size() == p.joints0.size()) ||
                       (p.joints1.empty() && p.weights1.empty());
  if (!sizes_ok || !set1_ok) return fail("", where, "joints / weights do not have one entry per vertex");
  for (std::size_t t = 0; t < p.targets.size(); ++t) {
    const MorphTarget& m = p.targets[t];
    for (const std::vector<glm::vec3>* a : {&m.positions, &m.normals, &m.tangents}) {
      if (!a->empty() && a->size() != n) {
        return fail("", where + ".targets[" + std::to_string(t) + "]", "does not have one delta per vertex");
      }
    }
  }
  return {};
}

Status validate_deformed_draw(const Scene& scene, const DrawInstance& d, const std::string& where) {
  const Primitive& p = scene.primitives[static_cast<std::size_t>(d.primitive)];
  if (!d.weights.empty() && d.weights.size() != p.targets.size()) {
    return fail(
        "", where,
        std::to_string(d.weights.size()) + " morph weights for " + std::to_string(p.targets.size()) + " targets");
  }
  if (d.skin < 0) return {};
  if (static_cast<std::size_t>(d.skin) >= scene.skins.size()) {
    return fail(
        "", where,
        "skin " + std::to_string(d.skin) + " is out of range (" + std::to_string(scene.skins.size()) + " skins)");
  }
  const std::size_t count = scene.skins[static_cast<std::size_t>(d.skin)].joints.size();
  if (p.joints0.empty()) return fail("", where, "has a skin but its primitive has no joints");
  for (const std::vector<glm::u16vec4>* set : {&p.joints0, &p.joints1}) {
    for (const glm::u16vec4& j : *set) {
      if (std::max({j.x, j.y, j.z, j.w}) >= count) {
        return fail("", where,
                    "uses joint " + std::to_string(std::max({j.x, j.y, j.z, j.w})) + " of a skin with " +
                        std::to_string(count) + " joints");
      }
    }
  }
  return {};
}

}  // namespace

Status validate_deformation(const Scene& scene) {
  for (std::size_t i = 0; i < scene.skins.size(); ++i) {
    if (scene.skins[i].inverse_bind.size() != scene.skins[i].joints.size()) {
      return fail("", indexed("skins", i), "needs one inverse bind matrix per joint");
    }
  }
  for (std::size_t i = 0; i < scene.primitives.size(); ++i) {
    if (Status valid = validate_skinned_primitive(scene.primitives[i], indexed("primitives", i)); !valid) return valid;
  }
  for (std::size_t i = 0; i < scene.draws.size(); ++i) {
    if (Status valid = validate_deformed_draw(scene, scene.draws[i], indexed("draws", i)); !valid) return valid;
  }
  return {};
}

}  // namespace flythrough
