// The numbers the PBR shaders (shaders/pbr.vert, pbr.frag) and the C++ that feeds them must agree
// on: vertex attribute locations, uniform block binding points, texture units. They exist only
// here: build_pbr_program (pbr_program.h) puts pbr_interface_defines() into the GLSL as #define
// lines, and the shaders use those names (`layout(location = ATTRIB_POSITION) in vec3 a_position;`).
//
//   gl.EnableVertexAttribArray(flythrough::pbr::kPositionAttribute);
//   gl.BindBufferBase(GL_UNIFORM_BUFFER, flythrough::pbr::kCameraBlockBinding, camera_ubo.id());
//   std::string defines = flythrough::pbr::pbr_interface_defines();  // "#define ATTRIB_POSITION 0\n..."
#pragma once

#include <glad/gl.h>

#include <string>

namespace flythrough::pbr {

// Vertex attributes (layout locations), one per Primitive array.
inline constexpr GLuint kPositionAttribute = 0;   // vec3
inline constexpr GLuint kNormalAttribute = 1;     // vec3
inline constexpr GLuint kTangentAttribute = 2;    // vec4, w = bitangent sign
inline constexpr GLuint kTexcoord0Attribute = 3;  // vec2
inline constexpr GLuint kTexcoord1Attribute = 4;  // vec2
inline constexpr GLuint kColor0Attribute = 5;     // vec4, linear RGBA
// Skinning and instancing (render/deform.h, shaders/skinning.glsl).
inline constexpr GLuint kJoints0Attribute = 6;    // vec4 of joint indices (uint16 as float)
inline constexpr GLuint kWeights0Attribute = 7;   // vec4
inline constexpr GLuint kJoints1Attribute = 8;    // vec4
inline constexpr GLuint kWeights1Attribute = 9;   // vec4; constant 0 without JOINTS_1
inline constexpr GLuint kInstanceAttribute = 10;  // mat4 per instance: locations 10..13, divisor 1

// Uniform block binding points (GLSL 330 has no layout(binding), so the program is told at build).
inline constexpr GLuint kCameraBlockBinding = 0;       // block Camera: the projection
inline constexpr GLuint kLightsBlockBinding = 1;       // block Lights: fill light and punctual lights
inline constexpr GLuint kEnvironmentBlockBinding = 2;  // block Environment (shaders/environment.glsl)

// Material texture slots, in TextureSlot order (base color, metallic-roughness, normal, occlusion,
// emissive): slot k samples texture unit k, and u_uv_transform / u_uv_set have one entry per slot.
inline constexpr int kMaterialSlotCount = 5;
// The texture unit the transparent-output pass reads the resolved frame from (after the slots).
inline constexpr GLuint kStagingTextureUnit = 5;
// Image-based lighting (environment_light.h): the prefiltered radiance chain, the BRDF table and
// the irradiance map (sampler u_environment_irradiance).
inline constexpr GLuint kEnvironmentSpecularTextureUnit = 6;
inline constexpr GLuint kEnvironmentBrdfTextureUnit = 7;
inline constexpr GLuint kEnvironmentIrradianceTextureUnit = 8;

// Deformation textures, read by the vertex stage (render/deform.h): high units, clear of the
// material and lighting units below them.
inline constexpr GLuint kDeformDataTextureUnit = 14;   // RGBA32F: joint matrices, morph weights
inline constexpr GLuint kDeformMorphTextureUnit = 15;  // RGBA32F: morph target deltas
inline constexpr int kDeformTextureWidth = 1024;       // texels per row of both (4 per matrix)

// Shadow maps (shadow_maps.h, shaders/shadows.glsl): the Shadows block, the depth texture array
// (unit 12, clear of the material and lighting units below it; GL 3.3 guarantees 16), and how many
// of a frame's first lights can have a map (the block's array size).
inline constexpr GLuint kShadowBlockBinding = 8;
inline constexpr GLuint kShadowMapTextureUnit = 12;
inline constexpr int kShadowMaxLights = 4;

// KHR_materials_* texture slots (shaders/materials.glsl, render/material_extensions.h), in this
// order; slot k samples unit kMaterialExtensionUnit0 + k. Units from 16 leave the ones below to
// the core slots and the lighting passes.
enum MaterialExtensionSlot : int {
  kClearcoatSlot,
  kClearcoatRoughnessSlot,
  kClearcoatNormalSlot,
  kSpecularSlot,
  kSpecularColorSlot,
  kSheenColorSlot,
  kSheenRoughnessSlot,
  kTransmissionSlot,
  kThicknessSlot,
  kIridescenceSlot,
  kIridescenceThicknessSlot,
  kAnisotropySlot,
  kMaterialExtensionSlotCount
};
inline constexpr GLuint kMaterialExtensionUnit0 = 16;
// The copy of the opaque frame that KHR_materials_transmission refracts (after the extension slots).
inline constexpr GLuint kMaterialBackgroundUnit = kMaterialExtensionUnit0 + kMaterialExtensionSlotCount;

// The constants above as GLSL #define lines, for the shaders' use.
inline std::string pbr_interface_defines() {
  const auto define = [](const char* name, unsigned value) {
    return std::string("#define ") + name + " " + std::to_string(value) + "\n";
  };
  return define("ATTRIB_POSITION", kPositionAttribute) + define("ATTRIB_NORMAL", kNormalAttribute) +
         define("ATTRIB_TANGENT", kTangentAttribute) + define("ATTRIB_TEXCOORD0", kTexcoord0Attribute) +
         define("ATTRIB_TEXCOORD1", kTexcoord1Attribute) + define("ATTRIB_COLOR0", kColor0Attribute) +
         define("MATERIAL_SLOT_COUNT", kMaterialSlotCount) + define("ATTRIB_JOINTS0", kJoints0Attribute) +
         define("ATTRIB_WEIGHTS0", kWeights0Attribute) + define("ATTRIB_JOINTS1", kJoints1Attribute) +
         define("ATTRIB_WEIGHTS1", kWeights1Attribute) + define("ATTRIB_INSTANCE", kInstanceAttribute) +
         define("DEFORM_TEXTURE_WIDTH", kDeformTextureWidth) + define("SHADOW_MAX_LIGHTS", kShadowMaxLights) +
         define("MX_SLOT_COUNT", kMaterialExtensionSlotCount);
}

}  // namespace flythrough::pbr
