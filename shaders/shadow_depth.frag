#version 330 core
// Depth-only pass of the shadow maps: no color; MASK materials discard what their alpha test
// rejects (base color factor * texture * COLOR_0 alpha against the cutoff, as pbr.frag does).

#ifdef ALPHA_MASK
in vec2 v_uv;
in float v_alpha;
uniform vec4 u_base_color_factor;
uniform float u_alpha_cutoff;
uniform bool u_has_texture;
uniform sampler2D u_base_color_texture;
#endif

void main() {
#ifdef ALPHA_MASK
  float alpha = u_base_color_factor.a * v_alpha;
  if (u_has_texture) alpha *= texture(u_base_color_texture, v_uv).a;
  if (alpha < u_alpha_cutoff) discard;
#endif
}
