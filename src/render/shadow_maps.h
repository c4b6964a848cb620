// The shadow maps of a frame: depth layers for each shadowed light (the first pbr::kShadowMaxLights
// of the frame's lights: one for a directional or spot light, 6 cube faces for a point light), rendered
// depth-only from opaque and MASK draws (MASK with its alpha test; BLEND casts no shadow) before
// the scene pass, then bound for pbr.frag (shaders/shadows.glsl) as a sampler2DArrayShadow at
// pbr::kShadowMapTextureUnit plus the Shadows uniform block. The fitting math is shadow_fit.h.
// A map is re-rendered only when its light projection changes (a directional map fitted to the
// view is snapped to a grid, so it changes only now and then while the camera moves); the scene is
// static unless the scene is posed: SceneRenderer::set_pose calls invalidate().
//
//   flythrough::ShadowMaps shadows;  // in the renderer, made with its context
//   Status s = shadows.prepare(context, {.gpu = gpu, .casters = opaque, .lights = lights,
//                                        .view = frame.view, .frustum = frame.frustum, .options = o});
//   ... draw the scene with programs compiled with shadow_feature(o, lights) ...
//   shadows.unbind(context);
#pragma once

#include "base/error.h"
#include "render/gl_context.h"
#include "render/gl_objects.h"
#include "render/gpu_scene.h"
#include "render/shadow_fit.h"
#include "scene/scene.h"

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>

#include <cstdint>
#include <optional>
#include <vector>

namespace flythrough {

// The layer budget: the first pbr::kShadowMaxLights lights (counted in lights, whatever their type)
// cast, each on consecutive layers in light order: 1 for a directional or spot light, kPointFaces (6)
// for a point light (1, unused, with ShadowOptions::point_lights false). The number of layers these
// lights and options need: 0 when shadows are off or none of those lights casts, else that sum
// (at most 24).
int shadow_layer_count(const ShadowOptions& options, const std::vector<Light>& lights);

// The PBR feature bits (pbr_program.h kShadows, kShadowSoft, kShadowPoint) the programs need for these lights
// and options; `software_rasterizer` picks the automatic filter (ShadowOptions::filter_taps 0).
std::uint32_t shadow_feature(const ShadowOptions& options, const std::vector<Light>& lights, bool software_rasterizer);

struct ShadowFrame {
  const GpuScene& gpu;
  const std::vector<DrawItem>& casters;  // opaque and MASK draws
  const std::vector<Light>& lights;      // frame_lights(...) of this frame
  const glm::dmat4& view;                // the camera's world to eye
  const FrustumPlanes& frustum;          // the camera's (standard-depth) frustum
  const ShadowOptions& options;
};

class ShadowMaps {
 public:
  // Renders the maps that changed (or all, after invalidate()), uploads the Shadows block for this
  // frame's camera and binds the maps; with shadows off or no casting light it does nothing (no GL
  // call). Leaves the framebuffer binding, viewport and depth state for the scene pass to set,
  // program 0, polygon offset off, unit 0 active. Fails when the maps cannot be made (e.g. out of
  // memory for map_size) or the depth programs do not compile.
  [[nodiscard]] Status prepare(GlContext& context, const ShadowFrame& frame);
  // Unbinds what prepare() bound (texture unit, sampler); nothing when it bound nothing.
  void unbind(GlContext& context);
  // Drops the cached maps: the next prepare() renders them all (scene geometry moved).
  void invalidate() { cached_.clear(); }
  // Shadow-pass draw calls of the last prepare() (0 when every map was reused).
  std::size_t last_draw_calls() const { return draw_calls_; }

 private:
  Status ensure_objects(GlContext& context, int size, int layers);
  Status build_programs(GlContext& context);
  void render_map(GlContext& context, const ShadowFrame& frame, int layer, const glm::dmat4& world_to_clip);
  void fit_layers(const ShadowFrame& frame, int size);
  void upload_block(GlContext& context, const ShadowFrame& frame);

  struct DepthProgram {
    GlProgram program;
    GLint model_view_projection = -1, uv_transform = -1, uv_set = -1, vertex_color = -1;
    GLint base_color_factor = -1, alpha_cutoff = -1, has_texture = -1;
  };
  std::optional<DepthProgram> opaque_program_, mask_program_;
  GlTexture maps_;
  GlFramebuffer fbo_;
  GlBuffer block_;
  int size_ = 0, layers_ = 0;
  bool bound_ = false;
  std::size_t draw_calls_ = 0;
  std::vector<std::optional<ShadowProjection>> projections_;  // this frame's, per layer
  std::vector<int> first_layer_;                              // this frame's, per shadowed light
  std::vector<std::optional<glm::dmat4>> cached_;             // world to clip each layer holds
  glm::vec2 cached_bias_{0.0f};                               // the polygon offset they were drawn with
};

}  // namespace flythrough
