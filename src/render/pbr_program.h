// The PBR shader program and its variants: which features a draw needs (textures present, vertex
// colors, alpha mode, unlit), the GLSL #defines that select them, and the compiled program with its
// uniform locations. Every number shared with the shaders comes from pbr_shader_interface.h.
//
//   flythrough::PbrVariant variant = flythrough::pbr_variant(material, primitive);
//   auto program = flythrough::build_pbr_program(ctx, variant.features, {2});  // one directional light
//   if (!program) { std::cerr << "flythrough: " << program.error().message() << "\n"; return 1; }
//   ctx.gl().UseProgram(program->program.id());
//   ctx.gl().Uniform1f(program->exposure, 1.0f);
#pragma once

#include "base/error.h"
#include "render/gl_context.h"
#include "render/gl_objects.h"
#include "render/material_extensions.h"
#include "scene/scene.h"

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace flythrough {

// Features of a program variant, one bit each; each is a #define in the shaders.
enum PbrFeature : std::uint32_t {
  kBaseColorTexture = 1u << 0,
  kMetallicRoughnessTexture = 1u << 1,
  kNormalTexture = 1u << 2,
  kOcclusionTexture = 1u << 3,
  kEmissiveTexture = 1u << 4,
  kVertexColor = 1u << 5,
  kAlphaMask = 1u << 6,
  kAlphaBlend = 1u << 7,
  kUnlit = 1u << 8,
  kSkinned = 1u << 9,       // shaders/skinning.glsl: joints and weights, joint matrices from a texture
  kMorphed = 1u << 10,      // morph target deltas and weights from textures
  kInstanced = 1u << 11,    // EXT_mesh_gpu_instancing: a per-instance matrix attribute
  kShadows = 1u << 12,      // shadow maps (shadow_maps.h); set per frame by the renderer, not by pbr_variant
  kShadowSoft = 1u << 13,   // with kShadows: 4 filter lookups instead of 1
  kShadowPoint = 1u << 14,  // with kShadows: a shadowed point light (6 cube-face layers, shadows.glsl)
  // Bits 16-24: the KHR_materials_* variants (material_extensions.h).
  kEnvironmentLight = 1u << 25,  // image-based lighting (environment_light.h); set by the renderer
  // The tone mapper (tone_map.glsl), compiled in: none of these bits is PBR Neutral. llvmpipe runs
  // both sides of every branch, so a uniform choosing among them cost each fragment all three
  // mappers (15% of a lit fullscreen layer; docs/performance-lighting.md). Set by the renderer.
  kToneMapAces = 1u << 26,
  kToneMapAgx = 1u << 27,
  kToneMapNone = 1u << 28,  // clamp only
};
inline constexpr std::uint32_t kShadowFeatures = kShadows | kShadowSoft | kShadowPoint;
inline constexpr std::uint32_t kToneMapFeatures = kToneMapAces | kToneMapAgx | kToneMapNone;
// The bits the renderer sets per frame (SceneRenderer's frame_features), not per draw.
inline constexpr std::uint32_t kFrameFeatures = kShadowFeatures | kToneMapFeatures;
inline constexpr std::uint32_t kAnyTexture =
    kBaseColorTexture | kMetallicRoughnessTexture | kNormalTexture | kOcclusionTexture | kEmissiveTexture;

struct PbrVariant {
  std::uint32_t features = 0;
  // The material has a normal map but the primitive no tangents: the variant leaves the map out.
  bool normal_map_dropped = false;
};

// The variant that draws `primitive` with `material` (unlit materials use only base color).
PbrVariant pbr_variant(const Material& material, const Primitive& primitive);

// The #define lines of a variant compiled for lights of `light_types` (light_type_index values of
// frame_lights.h),
// after the interface's: LIGHT_COUNT, LIGHT_TYPES, HAS_UV and one per feature bit, e.g.
//   #define LIGHT_COUNT 1 / #define LIGHT_TYPES 2 / #define HAS_UV / #define HAS_BASE_COLOR_TEXTURE
std::string pbr_variant_defines(std::uint32_t features, const std::vector<int>& light_types);
// The variant's name in error messages: "pbr" or e.g. "pbr[HAS_BASE_COLOR_TEXTURE,ALPHA_MASK]".
std::string pbr_variant_name(std::uint32_t features);

// `source` with `defines` inserted after its first (#version) line and a `#line 2` after them, so
// driver logs keep the file's own line numbers.
std::string with_defines(std::string_view source, const std::string& defines);

// `source` with each line `#include "NAME"` replaced by the embedded shaders/NAME (kShaderFiles of
// render/embedded_shaders.h), so each lighting or material feature keeps its GLSL in its own file.
// The piece is framed by `#line 1 K` (K = its index in kShaderFiles + 1, the "source string" number
// in driver logs) and `#line N 0` (N = the number of the line after the #include), so logs name
// both files' own lines. One level: a piece's own #include lines become `#error` lines, as does an
// unknown NAME, so the compile fails naming it.
std::string expand_includes(std::string_view source);

// A compiled variant and its uniform locations (-1 where the variant does not use one).
struct PbrProgram {
  std::uint32_t features = 0;
  GlProgram program;
  GLint model_view = -1, normal_matrix = -1, handedness = -1;
  GLint base_color_factor = -1, metallic_factor = -1, roughness_factor = -1, normal_scale = -1;
  GLint occlusion_strength = -1, emissive = -1, alpha_cutoff = -1, double_sided = -1;
  GLint uv_transform = -1, uv_set = -1;
  GLint exposure = -1;
  GLint linear_output = -1;  // shaders/linear_output.glsl
  GLint joint_base = -1, morph_count = -1, morph_weight_base = -1, morph_vertex_count = -1, morph_slots = -1;
  MaterialExtensionUniforms mx;  // KHR_materials_* variants only
};

// Compiles shaders/pbr.vert + pbr.frag (embedded) for `features` and `light_types`, binds the
// uniform blocks and the material samplers to pbr_shader_interface.h's binding points and units.
// `fragment`: another embedded fragment stage in place of pbr.frag (the dataset passes' passes.frag).
Result<PbrProgram> build_pbr_program(GlContext& context, std::uint32_t features, const std::vector<int>& light_types,
                                     std::string_view fragment = {});

// The transparent-output pass (shaders/fullscreen.vert + unpremultiply.frag), reading the frame
// from texture unit pbr::kStagingTextureUnit.
Result<GlProgram> build_unpremultiply_program(GlContext& context);

}  // namespace flythrough
