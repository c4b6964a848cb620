#include "render/studio_environment.h"

#include "render/environment_map.h"

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <cmath>

namespace flythrough {

namespace {

// A rectangular softbox: where it faces from, its angular half-sizes and its radiance.
struct Panel {
  glm::vec3 direction;
  float half_width_deg, half_height_deg;
  float radiance;
};

constexpr Panel kPanels[] = {
    {{-0.55f, 0.55f, 0.63f}, 24.0f, 16.0f, 6.0f},  // key: front left, high
    {{0.85f, 0.2f, 0.5f}, 28.0f, 20.0f, 1.6f},     // fill: right, low
    {{0.25f, 0.45f, -0.86f}, 18.0f, 12.0f, 3.0f},  // rim: behind
    {{0.0f, 1.0f, 0.02f}, 40.0f, 8.0f, 2.0f},      // strip overhead, along X
};

float smooth_edge(float edge, float softness, float x) {
  const float t = std::clamp((edge + softness - x) / (2.0f * softness), 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);
}

float panel_light(const Panel& panel, glm::vec3 d) {
  const glm::vec3 c = glm::normalize(panel.direction);
  const float facing = glm::dot(d, c);
  if (facing <= 0.0f) return 0.0f;
  const glm::vec3 helper = std::abs(c.y) < 0.99f ? glm::vec3(0, 1, 0) : glm::vec3(0, 0, 1);
  const glm::vec3 right = glm::normalize(glm::cross(helper, c));
  const glm::vec3 up = glm::cross(c, right);
  const float a = glm::degrees(std::atan2(std::abs(glm::dot(d, right)), facing));
  const float b = glm::degrees(std::atan2(std::abs(glm::dot(d, up)), facing));
  // Edges 4 degrees soft: broad highlights on rough materials, no aliasing on smooth ones.
  return panel.radiance * smooth_edge(panel.half_width_deg, 4.0f, a) * smooth_edge(panel.half_height_deg, 4.0f, b);
}

// The room: floor 0.1, walls 0.3 at the horizon, ceiling 0.5.
float room_light(glm::vec3 d) {
  if (d.y < 0.0f) return glm::mix(0.3f, 0.1f, std::sqrt(std::min(1.0f, -d.y * 4.0f)));
  return glm::mix(0.3f, 0.5f, std::sqrt(d.y));
}

}  // namespace

HdrImage studio_environment(int width) {
  width = std::max(width, 8);
  HdrImage image{width, width / 2, {}};
  image.rgb.resize(std::size_t(image.width) * std::size_t(image.height) * 3);
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const glm::vec3 d =
          equirect_direction({(float(x) + 0.5f) / float(image.width), (float(y) + 0.5f) / float(image.height)});
      float radiance = room_light(d);
      for (const Panel& p : kPanels) radiance += panel_light(p, d);
      float* px = &image.rgb[(std::size_t(y) * std::size_t(image.width) + std::size_t(x)) * 3];
      px[0] = px[1] = px[2] = radiance;
    }
  }
  return image;
}

}  // namespace flythrough
