// SceneRenderer: draws a loaded Scene (scene/scene.h) from a ViewCamera into a RenderTarget or into
// whatever framebuffer is bound (the GLFW viewer's window), with metallic-roughness PBR, glTF alpha
// modes, KHR_lights_punctual, KHR_texture_transform, KHR_materials_emissive_strength and _unlit.
// One object per scene and context, no global state; the offscreen backends and the viewer share
// every drawing path.
//
//   auto renderer = flythrough::SceneRenderer::create(*context, scene, {.exposure = 1.0f});
//   if (!renderer) { std::cerr << "flythrough: " << renderer.error().message() << "\n"; return 1; }
//   flythrough::ViewCamera camera{.position = {0, 1.7, 25}, .forward = {0, 0, -1}};
//   renderer->draw(target, camera);              // target: a RenderTarget of the same context
//   auto rgba = target.read_rgba8();             // straight-alpha RGBA8, sRGB-encoded
//
// How a frame is made, in one pass straight into the destination (so MSAA is the target's): clear
// to the background (or to alpha 0); draw opaque, then MASK primitives near to far by their
// farthest bounds corner (llvmpipe's early depth test then skips hidden fragments), skipping
// redundant program, material, texture, VAO and culling changes; then BLEND primitives back to
// front by the distance of their world bounds' center to the camera, depth writes off. Draws whose
// world bounds miss the view frustum are skipped. Shading is in linear light; each fragment then
// applies exposure, the tone mapper and sRGB encoding (tone_map.h has the same formulas in C++) and
// writes premultiplied display color, alpha = coverage. So BLEND composites and MSAA edges resolve
// in display space: the known compromise of tone mapping in the material shader, chosen because an
// RGBA16F intermediate plus a fullscreen tone-mapping pass cost llvmpipe a third of a 720p 4x MSAA
// frame of the default scene (160 of 440 ms CPU, measured). With `transparent`, a last pass
// resolves a copy and writes it back un-premultiplied, so the target holds straight alpha.
// Depth: reversed-Z (clip_planes with kReversedZFarOverNear) when the destination's depth is float
// (RenderTargetDesc::depth = DepthFormat::Depth32F) and the context has GL_ARB_clip_control, else
// the standard mapping with kDepth24FarOverNear. Light types are compiled into the shaders (the
// light loop unrolls; twice as fast on llvmpipe), so toggling the default light recompiles them.
//
// Lifetime: like every GL object, destroy the renderer before its context. A moved-from renderer
// may only be destroyed or assigned to.
//
// Parts (each its own file, so a feature adds a part rather than growing this one):
//   scene/validate_scene.h   the index and size checks create() runs first
//   gpu_scene.h              the GPU copy of the scene: textures, samplers, materials, meshes, draws
//   pbr_program.h            shader variants and uniform locations; pbr_shader_interface.h holds the
//                            attribute locations, block bindings and texture units the GLSL shares
//   frame_lights.h           the lights of a frame and their uniform block
//   deform.h                 skins, morph targets, EXT_mesh_gpu_instancing: joint and weight
//                            textures per pose (set_pose), morph delta textures, instanced draws
//   shadow_maps.h            shadow maps (fitting math: shadow_fit.h), rendered before the scene
//                            pass when RendererOptions::shadows.enabled, cached across frames
//   scene_renderer.cpp       create(): the parts put together; options
//   scene_pass.cpp           a frame: uniforms, GL state, culling, sorting, draws, transparent output
//   draw_pose.h              rigid node animation: set_pose moves draws, bounds and lights (scene/pose.h)
// Lighting (environment maps, shadow maps) adds a part next to frame_lights.h whose passes render()
// runs before the scene pass, and binds its textures after the material units; animation
// (skinning, morph targets) adds a part next to gpu_scene.h that uploads joint matrices and morph
// weights per frame, before render().
//
// GL state: draw() sets all state it relies on and leaves the context with GL_DEPTH_TEST,
// GL_CULL_FACE, GL_BLEND off, depth mask on, glFrontFace GL_CCW, depth func GL_LESS, clear depth 1,
// clip control at the GL default, program 0, vertex array 0, textures and samplers of units 0..5
// unbound (and the shadow maps' unit, pbr::kShadowMapTextureUnit), polygon offset off, active unit
// 0, and the destination framebuffer bound with the viewport covering it.
#pragma once

#include "base/error.h"
#include "render/camera_view.h"
#include "render/environment_map.h"
#include "render/frame_lights.h"
#include "render/gl_context.h"
#include "render/render_target.h"
#include "render/shadow_fit.h"
#include "render/tone_map.h"
#include "scene/pose.h"
#include "scene/scene.h"

#include <glm/vec3.hpp>

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace flythrough {

struct RendererOptions {
  glm::vec3 background_srgb{0.5f, 0.5f, 0.5f};  // solid background, display (sRGB) values in [0, 1]
  // Clear to alpha 0: output alpha is coverage (0 background, 1 opaque geometry, a BLEND surface's
  // alpha over nothing) and color is straight (not premultiplied), as PNG stores it.
  bool transparent = false;
  // Linear multiplier on radiance before tone mapping (2 = one stop brighter; 2^EV for an EV offset).
  // With the lights' units (lux, candela) and exposure 1, a white surface under 3 lux reaches ~0.76
  // before tone mapping: glTF sample models and their lights are authored for about this.
  float exposure = 1.0f;
  ToneMapper tone_mapper = ToneMapper::PbrNeutral;
  // Image-based lighting (environment_light.h), applied at create(): null keeps the default key
  // light and the hemisphere fill below; an environment replaces both (scene lights stay).
  std::shared_ptr<const PrefilteredEnvironment> environment;
  EnvironmentOptions environment_options;  // rotation, intensity, background; each draw
  DefaultLighting default_lighting;
  // Hemisphere fill light in every scene (there is no image-based lighting): the sky's radiance from
  // above, `ambient * ambient_sky_color`, and the ground's from below, `ambient *
  // ambient_ground_color`. A white Lambert surface facing up reflects ambient * sky color; occlusion
  // textures darken only this term. 0 turns it off (then unlit sides of objects are black).
  // The defaults put the sky fill (0.25 * 0.9) at about a quarter of what the default 3-lux key gives
  // a surface facing it (3 / pi = 0.95), like a clear day, so sides turned from the sun keep shape.
  float ambient = 0.25f;
  glm::vec3 ambient_sky_color{0.80f, 0.90f, 1.10f};     // linear RGB, bluish sky
  glm::vec3 ambient_ground_color{0.50f, 0.45f, 0.40f};  // linear RGB, warm ground bounce
  // Largest anisotropy for textures whose samplers use mipmaps (GL_ARB/EXT_texture_filter_anisotropic
  // when present), which keeps a ground plane seen at a grazing angle sharp. 1 disables it; 0 means
  // automatic: 8 on GPUs, 1 on software rasterizers (llvmpipe, softpipe), where 4x made a 720p
  // frame of the default scene 8 times slower (3.7 s instead of 0.44 s of CPU time).
  float max_anisotropy = 0.0f;
  // Use reversed-Z when the destination has float depth and the context has GL_ARB_clip_control.
  bool reversed_z = true;
  // Scene lights beyond this are dropped at create() (a warning says so), 1..255: the Lights uniform
  // block must fit GL 3.3's 16 KiB.
  int max_lights = 16;
  // Write premultiplied linear radiance times exposure, before tone mapping and sRGB encoding (into
  // a float target: pass_outputs.h, `render --format exr`); the background is cleared to its linear
  // value and transparent output stays premultiplied.
  bool linear_output = false;
  // Shadow maps of directional and spot lights (shadow_fit.h): off here, on in `render` and `view`
  // unless --shadows off; map_size is each map's resolution.
  ShadowOptions shadows;
};

class SceneRenderer {
 public:
  // Validates the scene's indices and sizes (a scene built in memory gets the same checks as a
  // loaded one), uploads meshes and textures (mipmaps as the samplers need, sRGB for base color and
  // emissive, linear for the rest, images larger than GL_MAX_TEXTURE_SIZE halved until they fit),
  // makes sampler objects and compiles the embedded shader variants the scene's materials use.
  // Makes `context` current. Errors are one line, e.g.
  //   scene "box.glb": primitives[0]: indices[5] = 9 is out of range (8 vertices)
  static Result<SceneRenderer> create(GlContext& context, const Scene& scene, const RendererOptions& options);

  SceneRenderer(SceneRenderer&&) noexcept;
  SceneRenderer& operator=(SceneRenderer&&) noexcept;
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;
  ~SceneRenderer();

  // Binds target, clears, draws opaque + MASK, then BLEND back to front, tone mapped to sRGB (see
  // the header comment). Fails, the Error's what saying why, when the target belongs to another
  // context, the shaders fail to recompile for changed default lighting, or (transparent output)
  // the staging copy for this size cannot be made.
  [[nodiscard]] Status draw(RenderTarget& target, const ViewCamera& camera);
  // The same into the framebuffer bound to GL_DRAW_FRAMEBUFFER now (e.g. a window's default one),
  // `width` x `height` pixels from its lower-left corner. It needs a depth buffer; transparent
  // output from a multisampled one needs RGBA8 color (the resolve blit copies into RGBA8).
  [[nodiscard]] Status draw_to_bound_framebuffer(int width, int height, const ViewCamera& camera);
  // The dataset passes (pass_outputs.h: world normal + depth into color attachment 0, object id into
  // attachment 1) of the same frame into the bound framebuffer, single-sample; PassTarget calls it.
  [[nodiscard]] Status draw_passes_to_bound_framebuffer(int width, int height, const ViewCamera& camera);
  // Later pass draws show only glTF node `node`'s draws (-1: every node, the default): an object
  // drawn alone, for --visibility's unoccluded box and visible fraction (PassTarget::draw_node_alone).
  void set_pass_node(int node);

  // The pose later draws show, until the next call (scene/pose.h; scene/animate.h makes one per
  // frame time): each rigid draw moves to pose.node_world[its glTF node], culling bounds, sort
  // keys, clip planes and the scene's lights with it; skins take their joint matrices from
  // pose.node_world (the skinned node's own transform ignored, as glTF says), morphs their weights
  // from pose.node_weights (an empty or wrong-length entry: the draw's defaults), and deformed
  // draws' culling bounds follow (render/deform.h). Cached shadow maps are redrawn. An empty pose
  // (node_world empty) is the rest pose; a renderer that never gets a pose draws the rest pose too,
  // the same bytes.
  void set_pose(const ScenePose& pose);

  struct Stats {
    std::size_t draw_calls = 0;  // glDrawElements calls of the scene (culled draws not counted)
    std::size_t triangles = 0;   // triangles those calls submitted
    std::size_t culled = 0;      // draws skipped because their bounds are outside the frustum
  };
  Stats last_stats() const;

  // Everything but max_lights (applied at create()) takes effect on the next draw; turning the
  // default light on or off recompiles the shaders then.
  const RendererOptions& options() const;
  void set_options(const RendererOptions& options);

  // What the scene asked for that is not drawn as asked (more lights than max_lights, an image
  // scaled down to fit, a normal map on a primitive without tangents), one line each.
  const std::vector<std::string>& warnings() const;
  // True when options().reversed_z and the context has GL_ARB_clip_control: then frames into a
  // Depth32F target (or a bound framebuffer with float depth) use reversed-Z.
  bool reversed_z_available() const;

 private:
  struct Impl;
  explicit SceneRenderer(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace flythrough
