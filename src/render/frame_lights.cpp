#include "render/frame_lights.h"

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace flythrough {

namespace {

void put(float (&dst)[4], glm::vec3 v, float w) {
  dst[0] = v.x;
  dst[1] = v.y;
  dst[2] = v.z;
  dst[3] = w;
}

}  // namespace

int light_type_index(Light::Type type) { return type == Light::Type::Point ? 0 : type == Light::Type::Spot ? 1 : 2; }

std::vector<Light> frame_lights(const std::vector<Light>& scene_lights, const DefaultLighting& default_lighting) {
  if (!scene_lights.empty()) return scene_lights;
  if (!default_lighting.enabled_when_scene_has_none) return {};
  Light key;
  key.name = "default key light";
  key.type = Light::Type::Directional;
  key.color = default_lighting.key_color;
  key.intensity = default_lighting.key_illuminance;
  const glm::vec3 d = default_lighting.key_direction;
  key.direction = glm::length(d) > 0.0f ? glm::normalize(d) : glm::vec3(0.0f, -1.0f, 0.0f);
  return {key};
}

void pack_light_block(const std::vector<Light>& lights, const glm::dmat4& view, const HemisphereFill& fill,
                      std::vector<LightStd140>& block) {
  const glm::dmat3 view_rotation(view);
  block.assign(1 + std::max<std::size_t>(1, lights.size()), LightStd140{});
  LightStd140& header = block[0];  // up, sky, ground, count: 64 bytes like one light
  const glm::vec3 up_eye(glm::normalize(view_rotation * glm::dvec3(0.0, 1.0, 0.0)));
  put(header.position_range, up_eye, 0.0f);
  put(header.direction_type, fill.sky, 0.0f);
  put(header.color, fill.ground, 0.0f);
  int count = 0;
  for (const Light& l : lights) {
    LightStd140& out = block[1 + static_cast<std::size_t>(count++)];
    const glm::dvec3 pos = glm::dvec3(view * glm::dvec4(glm::dvec3(l.position), 1.0));
    glm::dvec3 dir = view_rotation * glm::dvec3(l.direction);
    dir = glm::length(dir) > 0.0 ? glm::normalize(dir) : glm::dvec3(0.0, 0.0, -1.0);
    put(out.position_range, glm::vec3(pos), std::max(l.range, 0.0f));
    put(out.direction_type, glm::vec3(dir), static_cast<float>(light_type_index(l.type)));
    put(out.color, l.color * l.intensity, 0.0f);
    const float cos_outer = std::cos(l.outer_cone_angle);
    const float scale = 1.0f / std::max(0.001f, std::cos(l.inner_cone_angle) - cos_outer);
    out.spot[0] = scale;
    out.spot[1] = -cos_outer * scale;
  }
  const int count_value[4] = {count, 0, 0, 0};
  std::memcpy(header.spot, count_value, sizeof count_value);
}

}  // namespace flythrough
