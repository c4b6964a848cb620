// GpuScene: the GPU copy of a Scene: one texture per (image, color space) the materials use, one
// sampler object per distinct glTF sampler, the materials' factors and texture bindings, one vertex
// array per primitive, and the draw list with world matrices and world bounds. Upload only; the
// renderer (scene_renderer.h) picks shader variants and draws it. Animation (skinning, morph
// targets) adds its per-frame uploads (joint matrices, morph weights) as a part next to this one.
//
//   std::vector<std::string> warnings;
//   flythrough::GpuScene gpu = flythrough::GpuScene::upload(context, scene, warnings);  // validated scene
//   gpu.set_max_anisotropy(context.gl(), 8.0f);
//   for (const flythrough::DrawItem& item : gpu.draws) { /* bind gpu.primitives[item.primitive].vao ... */ }
//
// Lifetime: like every GL handle, destroy it before its context.
#pragma once

#include "render/camera_view.h"
#include "render/gl_context.h"
#include "render/gl_objects.h"
#include "render/material_extensions.h"
#include "render/pbr_shader_interface.h"
#include "scene/scene.h"

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace flythrough {

struct GpuPrimitive {
  GlVertexArray vao;  // attributes at pbr_shader_interface.h's locations, in consecutive blocks of `vertices`
  GlBuffer vertices;
  GlBuffer indices;
  GLsizei index_count = 0;
  GLenum index_type = GL_UNSIGNED_INT;
  bool has_tangents = false;
  bool has_colors = false;
  bool has_uv1 = false;
};

// A material as the PBR program's uniforms and texture units take it; slot k is texture unit k.
struct GpuMaterial {
  std::array<GLuint, pbr::kMaterialSlotCount> textures{};  // 0: slot unused
  std::array<GLuint, pbr::kMaterialSlotCount> samplers{};
  std::array<glm::mat3, pbr::kMaterialSlotCount> uv_transforms{};
  std::array<GLint, pbr::kMaterialSlotCount> uv_sets{};
  glm::vec4 base_color_factor{1.0f};
  float metallic = 1.0f, roughness = 1.0f, normal_scale = 1.0f, occlusion_strength = 1.0f;
  glm::vec3 emissive{0.0f};  // emissive factor * KHR_materials_emissive_strength
  float alpha_cutoff = 0.5f;
  bool double_sided = false;
  AlphaMode alpha_mode = AlphaMode::Opaque;
  GpuMaterialExtensions ext;  // KHR_materials_* (material_extensions.h)
};

// One draw of a primitive with its instance transform.
struct DrawItem {
  int primitive = 0;
  int material = 0;
  int program = 0;  // the renderer's program variant; 0 until it assigns one
  int node = -1;    // the glTF node that places it (DrawInstance::node): ScenePose, the passes' object id
  glm::dmat4 world{1.0};
  glm::dmat3 normal_world{1.0};  // inverse transpose of the world matrix' 3x3
  bool flips_winding = false;
  DoubleAabb bounds;  // world space, from the vertices the indices use
  glm::dvec3 center{0.0};
  std::size_t triangles = 0;
  int scene_draw = -1;                // index into Scene::draws
  int deform = -1;                    // index into GpuDeform::draws (render/deform.h); -1: not deformed
  std::uint32_t deform_features = 0;  // kSkinned / kMorphed / kInstanced (pbr_program.h)
};

struct GpuScene {
  std::vector<GpuPrimitive> primitives;      // by scene primitive index
  std::vector<GlTexture> textures;           // by (image, sRGB) as created
  std::vector<GlSampler> samplers;           // one per distinct glTF sampler
  std::vector<bool> sampler_mipmapped;       // per sampler: its min filter reads mip levels
  std::vector<GpuMaterial> materials;        // by scene material index
  std::vector<DrawItem> draws;               // scene.draws order; draws of empty primitives left out
  DoubleAabb world_bounds;                   // of all draws
  std::vector<DoubleAabb> primitive_bounds;  // local, by primitive: of the vertices its indices use

  // Uploads `scene`, which must pass validate_scene (scene/validate_scene.h), on `context` (current):
  // mipmaps where a sampler needs them, sRGB for base color and emissive, linear for the rest, images
  // larger than GL_MAX_TEXTURE_SIZE halved until they fit (a line in `warnings` says so). GL errors
  // are left queued for the caller to check; earlier ones are drained first.
  static GpuScene upload(GlContext& context, const Scene& scene, std::vector<std::string>& warnings);

  // Sets GL_TEXTURE_MAX_ANISOTROPY of the mipmapped samplers to `anisotropy` (others get 1).
  void set_max_anisotropy(const GladGLContext& gl, float anisotropy) const;
};

}  // namespace flythrough
