#include "render/draw_pose.h"

#include "render/pbr_program.h"

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>

#include <cstddef>

namespace flythrough {

namespace {

bool has_node(const ScenePose& pose, int node) {
  return node >= 0 && static_cast<std::size_t>(node) < pose.node_world.size();
}

glm::dvec3 unit_or_rest(const glm::dvec3& v, const glm::vec3& rest) {
  const double len = glm::length(v);
  return len > 0 ? v / len : glm::dvec3(rest);
}

}  // namespace

void DrawPose::place(const ScenePose& pose, const std::vector<DoubleAabb>& primitive_bounds, const DrawItem& rest,
                     DrawItem& item) {
  item = rest;
  // A skinned mesh's node transform is ignored (glTF): its joints place it (render/deform.h).
  if (!has_node(pose, rest.node) || (rest.deform_features & kSkinned)) return;
  item.world = glm::dmat4(pose.node_world[static_cast<std::size_t>(rest.node)]);
  item.normal_world = glm::transpose(glm::inverse(glm::dmat3(item.world)));
  item.flips_winding = glm::determinant(item.world) < 0;
  const DoubleAabb& lb = primitive_bounds[static_cast<std::size_t>(rest.primitive)];
  item.bounds = DoubleAabb{};
  for (int c = 0; c < 8; ++c) {
    const glm::dvec3 corner((c & 1) ? lb.max.x : lb.min.x, (c & 2) ? lb.max.y : lb.min.y,
                            (c & 4) ? lb.max.z : lb.min.z);
    item.bounds.add(glm::dvec3(item.world * glm::dvec4(corner, 1.0)));
  }
  item.center = (item.bounds.min + item.bounds.max) * 0.5;
}

void DrawPose::apply(const ScenePose& pose, const std::vector<DoubleAabb>& primitive_bounds,
                     std::vector<DrawItem>& opaque, std::vector<DrawItem>& blend, DoubleAabb& world_bounds,
                     std::vector<Light>& lights) {
  if (!posed_) {
    if (pose.node_world.empty()) return;  // already at rest
    rest_opaque_ = opaque;
    rest_blend_ = blend;
    rest_world_bounds_ = world_bounds;
    rest_lights_ = lights;
    posed_ = true;
  }
  if (pose.node_world.empty()) {
    opaque = rest_opaque_;
    blend = rest_blend_;
    world_bounds = rest_world_bounds_;
    lights = rest_lights_;
    return;
  }
  world_bounds = DoubleAabb{};
  for (std::size_t i = 0; i < opaque.size(); ++i) {
    place(pose, primitive_bounds, rest_opaque_[i], opaque[i]);
    world_bounds.add(opaque[i].bounds.min);
    world_bounds.add(opaque[i].bounds.max);
  }
  for (std::size_t i = 0; i < blend.size(); ++i) {
    place(pose, primitive_bounds, rest_blend_[i], blend[i]);
    world_bounds.add(blend[i].bounds.min);
    world_bounds.add(blend[i].bounds.max);
  }
  for (std::size_t i = 0; i < lights.size(); ++i) {
    lights[i] = rest_lights_[i];
    if (!has_node(pose, lights[i].node)) continue;
    const glm::dmat4 world(pose.node_world[static_cast<std::size_t>(lights[i].node)]);
    lights[i].position = glm::vec3(world[3]);
    lights[i].direction = glm::vec3(unit_or_rest(glm::dmat3(world) * glm::dvec3(0, 0, -1), rest_lights_[i].direction));
  }
}

}  // namespace flythrough
