#include "render/environment_sun.h"

#include "render/environment_map.h"

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace flythrough {

namespace {

// Rec. 709 luminance: the weight of each texel's excess in the sun's direction.
float luminance(glm::vec3 c) { return 0.2126f * c.x + 0.7152f * c.y + 0.0722f * c.z; }

}  // namespace

std::optional<EnvironmentSun> extract_sun(HdrImage& image, float threshold) {
  if (!(threshold > 0.0f) || image.width <= 0 || image.height <= 0) return std::nullopt;
  constexpr double kPi = std::numbers::pi;
  // Sums in double: a 2k map has 2M texels, and the sun's few hundred carry 1e5 each.
  glm::dvec3 irradiance(0.0), weighted_direction(0.0);
  double weight = 0.0;
  int texels = 0;
  const double texel_width = 2.0 * kPi / image.width, texel_height = kPi / image.height;
  for (int y = 0; y < image.height; ++y) {
    const double solid_angle = texel_width * texel_height * std::sin(kPi * (y + 0.5) / image.height);
    for (int x = 0; x < image.width; ++x) {
      float* px = &image.rgb[(std::size_t(y) * std::size_t(image.width) + std::size_t(x)) * 3];
      const glm::vec3 excess(std::max(0.0f, px[0] - threshold), std::max(0.0f, px[1] - threshold),
                             std::max(0.0f, px[2] - threshold));
      if (excess == glm::vec3(0.0f)) continue;
      for (int c = 0; c < 3; ++c) px[c] = std::min(px[c], threshold);
      const glm::vec3 d =
          equirect_direction({(float(x) + 0.5f) / float(image.width), (float(y) + 0.5f) / float(image.height)});
      const double w = double(luminance(excess)) * solid_angle;
      irradiance += glm::dvec3(excess) * solid_angle;
      weighted_direction += glm::dvec3(d) * w;
      weight += w;
      ++texels;
    }
  }
  if (texels == 0) return std::nullopt;
  EnvironmentSun sun;
  sun.texels = texels;
  sun.irradiance = glm::vec3(irradiance);
  const double length = glm::length(weighted_direction);
  // Texels spread evenly around the whole sphere have no mean direction: straight up then.
  sun.direction = length > 0.0 ? glm::vec3(weighted_direction / length) : glm::vec3(0.0f, 1.0f, 0.0f);
  // For a uniform disc of radius r the mean of cos is (1 + cos r) / 2.
  const double mean_cos = weight > 0.0 ? std::clamp(length / weight, -1.0, 1.0) : 1.0;
  sun.angular_radius = float(std::acos(std::clamp(2.0 * mean_cos - 1.0, -1.0, 1.0)));
  return sun;
}

Light environment_sun_light(const EnvironmentSun& sun, const EnvironmentOptions& options) {
  // The environment turned by +rotation about +Y shows its direction d at R(+rotation) d.
  const glm::mat3 turn(glm::rotate(glm::mat4(1.0f), glm::radians(options.rotation_deg), glm::vec3(0, 1, 0)));
  Light light;
  light.name = "environment sun";
  light.type = Light::Type::Directional;
  const float peak = std::max({sun.irradiance.x, sun.irradiance.y, sun.irradiance.z});
  light.color = peak > 0.0f ? sun.irradiance / peak : glm::vec3(1.0f);
  light.intensity = peak * options.intensity;
  light.direction = -glm::normalize(turn * sun.direction);  // the direction the light travels
  return light;
}

}  // namespace flythrough
