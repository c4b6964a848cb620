// The lights a frame is drawn with and their std140 image for the shaders' Lights uniform block:
// the scene's KHR_lights_punctual lights (or a default key light when it has none), moved into eye
// space, behind a header holding the hemisphere fill. GL-free. Lighting features (environment
// maps, shadows) add their per-frame data next to this.
//
//   std::vector<flythrough::Light> lights = flythrough::frame_lights(scene.lights, options.default_lighting);
//   std::vector<flythrough::LightStd140> block;
//   flythrough::pack_light_block(lights, view, {.sky = sky_radiance, .ground = ground_radiance}, block);
//   gl.BufferData(GL_UNIFORM_BUFFER, block.size() * sizeof(flythrough::LightStd140), block.data(), GL_STREAM_DRAW);
#pragma once

#include "scene/scene.h"

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <vector>

namespace flythrough {

// Light for scenes without KHR_lights_punctual lights: one directional key light (a sun). The
// hemisphere fill (RendererOptions::ambient) lights every scene besides. Units as the extension's:
// the key's illuminance is in lux, like a directional light's intensity.
struct DefaultLighting {
  bool enabled_when_scene_has_none = true;
  // World direction the light travels (normalized on use): from above, behind and left of a camera
  // on +Z looking down -Z, so a +Y-up model facing +Z (glTF's front) gets a lit top, front and left.
  glm::vec3 key_direction{0.35f, -0.8f, -0.5f};
  glm::vec3 key_color{1.0f, 0.96f, 0.9f};  // linear RGB, slightly warm like daylight
  float key_illuminance = 3.0f;            // lux; 3 gives white (albedo 0.8) surfaces facing it ~0.76
};

// Light types as the shader numbers them (LIGHT_TYPES and direction_type.w): 0 point, 1 spot,
// 2 directional.
int light_type_index(Light::Type type);

// `scene_lights` when there are any, else the default key light when enabled, else none.
std::vector<Light> frame_lights(const std::vector<Light>& scene_lights, const DefaultLighting& default_lighting);

// One std140 vec4 quadruple of the Lights block (shaders/pbr.frag's struct Light), 64 bytes.
struct LightStd140 {
  float position_range[4];  // eye-space position, range (0: infinite)
  float direction_type[4];  // eye-space unit direction, light_type_index
  float color[4];           // linear rgb * intensity
  float spot[4];            // angle scale and offset
};
static_assert(sizeof(LightStd140) == 64);

// The hemisphere fill radiances (linear RGB), from above and from below.
struct HemisphereFill {
  glm::vec3 sky{0.0f};
  glm::vec3 ground{0.0f};
};

// Fills `block` with the Lights block for `lights` seen through `view` (world to eye): entry 0 is
// the header (eye-space up, sky, ground, light count in spot's first int), then one entry per
// light, at least one (an unused zero entry when there are no lights).
void pack_light_block(const std::vector<Light>& lights, const glm::dmat4& view, const HemisphereFill& fill,
                      std::vector<LightStd140>& block);

}  // namespace flythrough
