#version 330 core
// Metallic-roughness PBR, vertex stage: positions, normals and tangent frames into eye space.
// The renderer inserts #define lines after #version (pbr_program.cpp, build_pbr_program): the
// attribute locations ATTRIB_* (src/render/pbr_shader_interface.h, their one definition) and the
// material's features HAS_UV, HAS_NORMAL_TEXTURE, HAS_TANGENTS (a material extension's tangent
// frame), HAS_VERTEX_COLOR, SHADOWS (shadows.glsl, with LIGHT_COUNT and LIGHT_TYPES).

layout(location = ATTRIB_POSITION) in vec3 a_position;
layout(location = ATTRIB_NORMAL) in vec3 a_normal;
layout(location = ATTRIB_TANGENT) in vec4 a_tangent;  // xyz, w = bitangent sign (glTF)
layout(location = ATTRIB_TEXCOORD0) in vec2 a_uv0;
layout(location = ATTRIB_TEXCOORD1) in vec2 a_uv1;
layout(location = ATTRIB_COLOR0) in vec4 a_color0;    // linear RGBA

// Shared by every program, filled once per frame (binding point pbr::kCameraBlockBinding).
layout(std140) uniform Camera {
  mat4 u_projection;
};

// Per draw. Model-view is world * view multiplied in double on the CPU, so large world coordinates
// keep their precision near the camera.
uniform mat4 u_model_view;
uniform mat3 u_normal_matrix;  // inverse transpose of mat3(u_model_view)
uniform float u_handedness;    // sign of det(model): a mirroring transform flips the bitangent

out vec3 v_position;  // eye space
out vec3 v_normal;    // eye space, not normalized
#if defined(HAS_NORMAL_TEXTURE) || defined(HAS_TANGENTS)
out vec4 v_tangent;   // eye space xyz, bitangent sign w
#endif
#ifdef HAS_UV
out vec2 v_uv0;
out vec2 v_uv1;
#endif
#ifdef HAS_VERTEX_COLOR
out vec4 v_color0;
#endif

#include "skinning.glsl"
#define SHADOW_VERTEX_STAGE
#include "shadows.glsl"

void main() {
  vec3 position = a_position;
  vec3 normal = a_normal;
  vec4 tangent = a_tangent;
  mat4 model_view = u_model_view;
  mat3 normal_matrix = u_normal_matrix;
  deform_vertex(position, normal, tangent, model_view, normal_matrix);  // skinning.glsl
  vec4 p = model_view * vec4(position, 1.0);
  v_position = p.xyz;
  v_normal = normal_matrix * normal;
#ifdef SHADOWS
  shadow_coordinates(v_position, v_normal);
#endif
#if defined(HAS_NORMAL_TEXTURE) || defined(HAS_TANGENTS)
  v_tangent = vec4(mat3(model_view) * tangent.xyz, tangent.w * u_handedness);
#endif
#ifdef HAS_UV
  v_uv0 = a_uv0;
  v_uv1 = a_uv1;
#endif
#ifdef HAS_VERTEX_COLOR
  v_color0 = a_color0;
#endif
  gl_Position = u_projection * p;
}
