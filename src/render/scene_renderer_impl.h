// The inside of SceneRenderer (scene_renderer.h), shared by its two source files: scene_renderer.cpp
// (create: upload, program variants, options) and scene_pass.cpp (a frame: uniforms, GL state,
// culling, sorting, draws). Private to src/render.
//
//   Status SceneRenderer::Impl::render(...) { ... begin_scene_pass(...); draw_opaque(frame); ... }
#pragma once

#include "render/camera_view.h"
#include "render/deform.h"
#include "render/draw_pose.h"
#include "render/environment_light.h"
#include "render/frame_lights.h"
#include "render/gl_objects.h"
#include "render/gpu_scene.h"
#include "render/pbr_program.h"
#include "render/pbr_shader_interface.h"
#include "render/scene_renderer.h"
#include "render/shadow_maps.h"

#include <glm/mat4x4.hpp>

#include <array>
#include <string>
#include <utility>
#include <vector>

namespace flythrough {

inline constexpr int kRendererMaxErrorsDrained = 64;  // bounded in case of a lost context

// A single-sample RGBA8 copy of the frame for the transparent-output pass (MSAA resolved by the blit).
struct StagingBuffer {
  int width = 0, height = 0;
  GlFramebuffer fbo;
  GlTexture color;
};

// What one frame is drawn with: the camera's matrices, clip planes and frustum.
struct FrameCamera {
  bool reversed_z = false;
  glm::dmat4 view{1.0};
  glm::mat4 projection{1.0f};  // reversed-Z when reversed_z
  FrustumPlanes frustum{};     // from the standard projection: culling does not depend on depth mapping
  glm::dvec3 position{0.0};
};

// The GL state draw_items changes between draws, so it can skip redundant changes.
struct DrawState {
  int program = -1, material = -1, primitive = -1;
  int cull = -1, clockwise = -1;
  std::array<GLuint, pbr::kMaterialSlotCount> textures{}, samplers{};
};

// The renderer's parts: the scene on the GPU (gpu_scene.h), the program variants (pbr_program.h),
// the frame's lights (frame_lights.h), and the per-frame objects below. Lighting passes (environment
// maps, shadow maps) add their objects here and run before the scene pass in render(); animation
// updates GpuScene's per-frame data before it.
struct SceneRenderer::Impl {
  GlContext* context = nullptr;
  RendererOptions options;
  int max_lights = 16;
  bool clip_control = false;
  float max_anisotropy_supported = 1.0f;
  bool software_rasterizer = false;  // llvmpipe / softpipe: anisotropic filtering is very slow there
  std::vector<std::string> warnings;
  Stats stats;

  GpuScene gpu;
  GpuDeform deform;  // skins, morph targets, instancing (render/deform.h)
  ScenePose pose;    // set_pose's; drawn when has_pose
  bool has_pose = false;
  bool pose_dirty = false;
  DrawPose draw_pose;  // rigid node animation: moves the draws below (set_pose)
  std::vector<PbrProgram> programs;
  std::vector<DrawItem> opaque;  // opaque and MASK, in state-sorted order
  std::vector<DrawItem> blend;
  std::vector<DrawItem> transmissive;     // KHR_materials_transmission, not BLEND: drawn after `background`
  TransmissionBackground background;      // the opaque frame they refract
  bool material_extensions_used = false;  // a program draws KHR_materials_* (their units to unbind)
  std::vector<Light> lights;
  std::vector<int> program_light_types;      // the lights the programs are compiled for
  std::uint32_t program_frame_features = 0;  // their kShadowFeatures and kToneMapFeatures bits
  ShadowMaps shadows;
  EnvironmentLight environment;  // inactive without RendererOptions::environment

  GlProgram unpremultiply;
  GlVertexArray empty_vao;
  GlBuffer camera_ubo;
  GlBuffer lights_ubo;
  StagingBuffer staging;

  // Scratch, kept to avoid allocating every frame.
  std::vector<std::pair<double, const DrawItem*>> blend_order;
  std::vector<std::pair<double, const DrawItem*>> opaque_order;
  std::vector<const DrawItem*> visible;
  std::vector<LightStd140> light_data;

  Status upload(const Scene& scene);
  Status build_programs(const Scene& scene);
  void apply_sampler_anisotropy();
  Status ensure_staging(int width, int height);
  // Recompiles every program when the frame's light types or frame features (the shadow feature of
  // shadow_maps.h, the tone mapper) differ from the compiled ones.
  Status ensure_programs(const std::vector<Light>& frame);
  // The programs' bits chosen per frame rather than per draw: shadows for `frame`, the tone mapper.
  std::uint32_t frame_features(const std::vector<Light>& frame) const;
  // What lights this frame: the environment's sun first (so it gets a shadow slot), then the
  // scene's lights, or the default key light where neither an environment nor scene lights are.
  std::vector<Light> frame_light_list() const;

  Status render(GLuint destination, int width, int height, bool float_depth, const ViewCamera& camera);
  // The dataset passes (pass_outputs.cpp), with pass_programs[i] built from programs[i]'s features.
  struct PassProgram {
    PbrProgram pbr;
    GLint eye_to_world = -1, object_id = -1;  // shaders/passes.frag's own uniforms
  };
  std::vector<PassProgram> pass_programs;
  int pass_node = -1;  // >= 0: the passes draw only this glTF node's draws (set_pass_node)
  Status render_passes(GLuint destination, int width, int height, const ViewCamera& camera);
  void draw_pass_items(const FrameCamera& frame);
  FrameCamera frame_camera(const ViewCamera& camera, int width, int height, bool float_depth) const;
  Status upload_frame_uniforms(const FrameCamera& frame, const std::vector<Light>& lit_by);
  void begin_scene_pass(GLuint destination, int width, int height, bool reversed_z);
  void draw_opaque(const FrameCamera& frame);
  void draw_blend(const FrameCamera& frame);
  Status draw_transmissive(const FrameCamera& frame, GLuint destination, int width, int height);
  void end_scene_pass(bool reversed_z);
  Status unpremultiply_pass(GLuint destination, int width, int height);
  void draw_items(const std::vector<const DrawItem*>& items, const glm::dmat4& view);
  void bind_material(const PbrProgram& program, const GpuMaterial& m, DrawState& state);
};

}  // namespace flythrough
