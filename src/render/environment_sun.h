// The sun of an environment map, taken out of it and given back as a shadow-casting directional
// light (what EEVEE calls sun extraction): radiance above a threshold is a light source too small
// and bright for the prefiltered maps (it bleeds into every rough reflection and casts no shadow),
// so each channel of each texel is clamped at the threshold and the excess, integrated over its
// texels' solid angles, becomes one directional light at the excess's mean direction. GL-free.
//
//   flythrough::HdrImage sky = *flythrough::read_hdr_image("sky.hdr");
//   std::optional<flythrough::EnvironmentSun> sun = flythrough::extract_sun(sky, 10.0f);  // clamps sky
//   if (sun) lights.insert(lights.begin(), flythrough::environment_sun_light(*sun, options));
#pragma once

#include "image/hdr_image.h"
#include "scene/scene.h"

#include <glm/vec3.hpp>

#include <optional>

namespace flythrough {

struct EnvironmentOptions;

// EEVEE's default world sun threshold, so a frame compared with Blender's extracts the same sun.
inline constexpr float kDefaultSunThreshold = 10.0f;

struct EnvironmentSun {
  glm::vec3 direction{0.0f, 1.0f, 0.0f};  // unit, toward the sun, in the map's axes (rotation 0)
  glm::vec3 irradiance{0.0f};             // E on a surface facing it, per unit environment intensity
  float angular_radius = 0.0f;            // radians: the excess's spread about `direction`
  int texels = 0;                         // texels above the threshold
};

// Clamps every channel of `image` at `threshold` (radiance, the file's own units) and returns the
// excess as a sun, or nothing (image unchanged) when threshold <= 0 or no channel exceeds it. The
// excess of all texels becomes one sun, as in EEVEE: an environment with several bright sources
// gets one light at their weighted mean direction.
std::optional<EnvironmentSun> extract_sun(HdrImage& image, float threshold);

// The directional light of `sun` in world axes for the environment turned and scaled by `options`
// (environment_map.h EnvironmentOptions). Named "environment sun".
Light environment_sun_light(const EnvironmentSun& sun, const EnvironmentOptions& options);

}  // namespace flythrough
