#version 330 core
// The dataset passes (render --passes depth,normal,mask,id; src/render/pass_outputs.h): one
// single-sample draw of the scene with pbr.vert and this shader, beside the color frame and with the
// same camera, so edges hold the value of one surface, never a blend of two. Writes the world-space
// shading normal (after normal mapping) and the depth along the camera's forward axis, and the
// draw's object id. MASK materials discard below their cutoff as in the color frame; BLEND
// surfaces count where their alpha is above zero (the nearest such surface wins).
// Defines as pbr.frag's (pbr_variant_defines): HAS_UV, HAS_BASE_COLOR_TEXTURE, HAS_NORMAL_TEXTURE,
// HAS_VERTEX_COLOR, ALPHA_MASK, ALPHA_BLEND; the lighting ones are unused here.

uniform vec4 u_base_color_factor;
uniform float u_normal_scale;
uniform float u_alpha_cutoff;
uniform bool u_double_sided;
uniform mat3 u_uv_transform[MATERIAL_SLOT_COUNT];
uniform int u_uv_set[MATERIAL_SLOT_COUNT];
uniform sampler2D u_base_color_texture;
uniform sampler2D u_normal_texture;
uniform mat3 u_passes_eye_to_world;  // rotation: eye-space normals to world space
uniform float u_passes_object_id;     // the draw's glTF node index + 1 (0 is the background)

in vec3 v_position;
in vec3 v_normal;
#ifdef HAS_NORMAL_TEXTURE
in vec4 v_tangent;
#endif
#ifdef HAS_UV
in vec2 v_uv0;
in vec2 v_uv1;
#endif
#ifdef HAS_VERTEX_COLOR
in vec4 v_color0;
#endif

layout(location = 0) out vec4 pass_normal_depth;  // xyz: world unit normal, w: depth (scene units)
layout(location = 1) out vec4 pass_object;         // x: object id

#include "surface_normal.glsl"

void main() {
  float alpha = u_base_color_factor.a;
#ifdef HAS_VERTEX_COLOR
  alpha *= v_color0.a;
#endif
#ifdef HAS_BASE_COLOR_TEXTURE
  alpha *= texture(u_base_color_texture, slot_uv(0)).a;
#endif
#ifdef ALPHA_MASK
  if (alpha < u_alpha_cutoff) discard;
#endif
#ifdef ALPHA_BLEND
  if (alpha <= 0.0) discard;
#endif
  vec3 n = normalize(u_passes_eye_to_world * shading_normal());
  pass_normal_depth = vec4(n, -v_position.z);
  pass_object = vec4(u_passes_object_id, 0.0, 0.0, 1.0);
}
