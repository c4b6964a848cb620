// The GPU side of the KHR_materials_* extensions (clearcoat, specular, ior, sheen, transmission,
// volume, iridescence, anisotropy; shaders/materials.glsl draws them): the feature bits a material's variant needs, the
// uniforms and texture units of those variants, and the copy of the opaque frame that transmission
// refracts. Materials without an extension get none of the bits and draw exactly as before.
//
//   std::uint32_t bits = flythrough::material_extension_features(material, primitive);  // | pbr bits
//   GpuMaterialExtensions ext = make_material_extensions(material, texture_of);  // at upload
//   MaterialExtensionUniforms u = find_material_extension_uniforms(gl, program);  // at build
//   bind_material_extensions(gl, u, ext);                                         // per material
//   background.capture(gl, frame_fbo, width, height);  // after the opaque draws, before transmissive ones
#pragma once

#include "base/error.h"
#include "render/gl_context.h"
#include "render/gl_objects.h"
#include "render/pbr_shader_interface.h"
#include "scene/scene.h"

#include <glm/mat3x3.hpp>
#include <glm/vec4.hpp>

#include <array>
#include <cstdint>
#include <functional>
#include <utility>

namespace flythrough {

// Feature bits (pbr_program.h's PbrFeature continues here; the high bits keep clear of the core ones).
enum MaterialExtensionFeature : std::uint32_t {
  kClearcoat = 1u << 16,
  kSheen = 1u << 17,
  kSpecularIor = 1u << 18,  // KHR_materials_specular and/or KHR_materials_ior
  kTransmission = 1u << 19,
  kVolume = 1u << 20,             // only with kTransmission
  kExtensionTextures = 1u << 21,  // an extension slot holds a texture: the variant needs UVs
  kExtensionTangents = 1u << 22,  // the clearcoat normal map or the anisotropy needs the tangent frame
  kIridescence = 1u << 23,
  kAnisotropy = 1u << 24,  // only with tangents (the primitive's or generated)
};
inline constexpr std::uint32_t kAnyMaterialExtension =
    kClearcoat | kSheen | kSpecularIor | kTransmission | kIridescence | kAnisotropy;

// The bits `material` needs on `primitive` (0 for core materials and unlit ones).
std::uint32_t material_extension_features(const Material& material, const Primitive& primitive);

// The extension slots of a material in MaterialExtensionSlot order, each with whether it holds color (sRGB).
std::array<std::pair<const TextureSlot*, bool>, pbr::kMaterialExtensionSlotCount> material_extension_slots(
    const Material& m);

// A material's extension uniforms and textures, as materials.glsl takes them.
struct GpuMaterialExtensions {
  std::array<GLuint, pbr::kMaterialExtensionSlotCount> textures{};  // 0: slot unused
  std::array<GLuint, pbr::kMaterialExtensionSlotCount> samplers{};
  std::array<glm::mat3, pbr::kMaterialExtensionSlotCount> uv_transforms{};
  std::array<GLint, pbr::kMaterialExtensionSlotCount> uv_sets{};
  GLint texture_mask = 0;
  glm::vec4 clearcoat{0.0f, 0.0f, 1.0f, 0.0f};  // factor, roughness, normal scale
  glm::vec4 specular{1.0f};                     // color, factor
  float ior = 1.5f;
  glm::vec4 sheen{0.0f};  // color, roughness
  float transmission = 0.0f;
  glm::vec4 attenuation{1.0f, 1.0f, 1.0f, 0.0f};  // color, distance (0: none)
  float thickness = 0.0f;
  glm::vec4 iridescence{0.0f, 1.3f, 100.0f, 400.0f};  // factor, ior, thickness min, max (nm)
  glm::vec3 anisotropy{1.0f, 0.0f, 0.0f};             // cos rotation, sin rotation, strength
  bool transmits = false;                             // drawn after the opaque frame is captured
};

// The (GL texture, GL sampler) that `slot` samples with color space `srgb` (GpuScene's upload knows).
using TextureLookup = std::function<std::pair<GLuint, GLuint>(const TextureSlot& slot, bool srgb)>;
GpuMaterialExtensions make_material_extensions(const Material& m, const TextureLookup& texture_of);

struct MaterialExtensionUniforms {
  GLint clearcoat = -1, specular = -1, ior = -1, sheen = -1, transmission = -1, attenuation = -1;
  GLint thickness = -1, iridescence = -1, anisotropy = -1, uv_transform = -1, uv_set = -1, texture_mask = -1;
};
// Finds the uniforms and points the samplers at their units; `program` must be in use.
MaterialExtensionUniforms find_material_extension_uniforms(const GladGLContext& gl, const GlProgram& program);
void bind_material_extensions(const GladGLContext& gl, const MaterialExtensionUniforms& u,
                              const GpuMaterialExtensions& m);
// Unbinds the extension and background units (back to GL defaults after the scene pass).
void unbind_material_extensions(const GladGLContext& gl);

// The opaque frame as transmission sees it: a single-sample RGBA8 copy with a full mip chain, on
// unit pbr::kMaterialBackgroundUnit, resized with the frame.
class TransmissionBackground {
 public:
  // Resolves and copies `source` (width x height, MSAA or not), builds the mips and binds the copy.
  Status capture(GlContext& context, GLuint source, int width, int height);

 private:
  int width_ = 0, height_ = 0;
  GlFramebuffer fbo_;
  GlTexture color_;
};

}  // namespace flythrough
