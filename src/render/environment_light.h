// EnvironmentLight: the GPU side of image-based lighting, a part of the renderer beside
// frame_lights. It uploads a PrefilteredEnvironment (environment_map.h) as one RGB16F
// equirectangular texture whose mip level k is the GGX-prefiltered radiance for roughness
// k / (levels - 1), an RGB32F irradiance map and the split-sum BRDF table (computed here at
// start-up, 32 x 32), fills the Environment uniform block each frame (rotation into the
// environment's axes, intensity) and draws the environment as the background when asked. GLSL: shaders/environment.glsl
// and environment_background.frag. Texture units and the block binding: pbr_shader_interface.h.
//
//   auto light = flythrough::EnvironmentLight::create(context, prefiltered);  // once per renderer
//   light->begin_frame(gl, frame.view, options.environment_options);           // before the draws
//   light->draw_background(gl, {...});   // after the clear, when the background is the environment
//   light->end_frame(gl);                // unbinds its units
#pragma once

#include "base/error.h"
#include "render/environment_map.h"
#include "render/frame_lights.h"
#include "render/gl_context.h"
#include "render/gl_objects.h"

#include <glm/mat4x4.hpp>

#include <memory>

namespace flythrough {

// The default key light is off where an environment lights the scene: the environment replaces it
// (and the hemisphere fill); a scene's own lights still draw.
DefaultLighting default_lighting_beside(const DefaultLighting& lighting, bool environment);

// Binds a program's Environment block and environment samplers to pbr_shader_interface.h's binding
// and units (no-ops for a program without them). Leaves `program` in use.
void bind_environment_interface(const GladGLContext& gl, const GlProgram& program);

// Split-sum BRDF table size and samples per entry: 32 x 32 x 512 = 524k GGX samples, once per renderer.
inline constexpr int kBrdfTableSize = 32;
inline constexpr int kBrdfTableSamples = 512;

// What the background pass needs of the frame.
struct EnvironmentBackgroundPass {
  int width = 0, height = 0;
  double fov_y_deg = 60.0;
  float exposure = 1.0f;
  int tone_mapper = 0;  // u_tone_mapper
  float lod = 0.0f;
  GLuint empty_vao = 0;
};

class EnvironmentLight {
 public:
  EnvironmentLight() = default;  // inactive: no environment
  static Result<EnvironmentLight> create(GlContext& context, std::shared_ptr<const PrefilteredEnvironment> environment);

  bool active() const { return environment_ != nullptr; }
  const std::shared_ptr<const PrefilteredEnvironment>& environment() const { return environment_; }
  // The level the Blurred background shows (roughness 0.5).
  float blurred_lod() const;
  // Whether the frame's background is the environment (not with transparent output), and its level.
  bool draws_background(const EnvironmentOptions& options, bool transparent) const;
  float background_lod(const EnvironmentOptions& options) const;

  // Fills the Environment block for `view` (world to eye) and binds it and the textures.
  void begin_frame(const GladGLContext& gl, const glm::dmat4& view, const EnvironmentOptions& options);
  // Draws the environment over the whole viewport (depth test and writes off, then on again for the
  // scene pass); leaves the background program unbound.
  void draw_background(const GladGLContext& gl, const EnvironmentBackgroundPass& pass);
  // Unbinds the environment's texture units.
  void end_frame(const GladGLContext& gl);

 private:
  std::shared_ptr<const PrefilteredEnvironment> environment_;
  GlTexture specular_;
  GlTexture brdf_;
  GlTexture irradiance_;
  GlBuffer block_;
  GlProgram background_;
  GLint viewport_ = -1, tan_half_fov_ = -1, lod_ = -1, exposure_ = -1, tone_mapper_ = -1;
};

}  // namespace flythrough
