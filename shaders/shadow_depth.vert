#version 330 core
// Depth-only pass of the shadow maps (src/render/shadow_maps.cpp): positions into the light's clip
// space; MASK materials also pass what their alpha test needs. The renderer inserts the #define
// lines of pbr_shader_interface.h after #version, and ALPHA_MASK for the MASK variant.

layout(location = ATTRIB_POSITION) in vec3 a_position;
#ifdef ALPHA_MASK
layout(location = ATTRIB_TEXCOORD0) in vec2 a_uv0;
layout(location = ATTRIB_TEXCOORD1) in vec2 a_uv1;
layout(location = ATTRIB_COLOR0) in vec4 a_color0;
out vec2 v_uv;
out float v_alpha;
uniform mat3 u_uv_transform;  // the base color slot's KHR_texture_transform
uniform int u_uv_set;         // the base color slot's TEXCOORD_n
uniform bool u_vertex_color;  // the primitive has COLOR_0
#endif

uniform mat4 u_model_view_projection;  // world * light view * light projection, multiplied in double

void main() {
#ifdef ALPHA_MASK
  v_uv = (u_uv_transform * vec3(u_uv_set == 1 ? a_uv1 : a_uv0, 1.0)).xy;
  v_alpha = u_vertex_color ? a_color0.a : 1.0;
#endif
  gl_Position = u_model_view_projection * vec4(a_position, 1.0);
}
