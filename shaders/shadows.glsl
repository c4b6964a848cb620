// Shadow maps of directional and spot lights, included by pbr.frag (its light loop multiplies a
// light's attenuation by shadow_visibility). src/render/shadow_maps.h renders the maps, one layer of
// u_shadow_maps per light index below SHADOW_MAX_LIGHTS (pbr_shader_interface.h), and fills the
// Shadows block; the bias choices are in docs/shadows.md. Everything is inside #ifdef SHADOWS, so a
// program without shadows compiles exactly as it did before they existed.
#ifdef SHADOWS

struct ShadowMap {
  mat4 eye_to_map;      // eye space to the map's clip space with the [-1, 1] -> [0, 1] bias folded in
  vec4 params;          // x: world size of a texel (perspective: at distance 1), y: 1 perspective,
                        // z: normal offset in texels, w: filter radius in texture coordinates
  vec4 light_position;  // xyz: eye-space position of a perspective (spot) light
};

// Shared by every program, filled once per frame (binding point pbr::kShadowBlockBinding).
layout(std140) uniform Shadows {
  ShadowMap u_shadow[SHADOW_MAX_LIGHTS];
};
uniform sampler2DArrayShadow u_shadow_maps;  // depth compare GL_LEQUAL, GL_LINEAR: 2x2 PCF per tap

// How much of light `index` reaches the eye-space `position` with geometric normal `normal` (need
// not be unit), `l` the unit direction to the light: 1 lit, 0 in shadow, soft in between.
float shadow_visibility(int index, vec3 position, vec3 normal, vec3 l) {
  ShadowMap s = u_shadow[index];
  float len = length(normal);
  vec3 ng = len > 1e-20 ? normal / len : l;
  ng = dot(ng, l) < 0.0 ? -ng : ng;  // offset toward the lit side, whichever face is seen
  float cos_l = clamp(dot(ng, l), 0.0, 1.0);
  float sin_l = sqrt(1.0 - cos_l * cos_l);
  float texel = s.params.y > 0.5 ? s.params.x * length(s.light_position.xyz - position) : s.params.x;
  vec4 c = s.eye_to_map * vec4(position + ng * (s.params.z * texel * sin_l), 1.0);
  if (c.w <= 0.0) return 1.0;  // behind a spot light
  vec3 p = c.xyz / c.w;
  float ref = min(p.z, 1.0);  // past the far plane nothing casts: compare as at the far plane
  float r = s.params.w;
  float layer = float(index);
  float lit = texture(u_shadow_maps, vec4(p.xy + vec2(-r, -r), layer, ref));
  lit += texture(u_shadow_maps, vec4(p.xy + vec2(r, -r), layer, ref));
  lit += texture(u_shadow_maps, vec4(p.xy + vec2(-r, r), layer, ref));
  lit += texture(u_shadow_maps, vec4(p.xy + vec2(r, r), layer, ref));
  return 0.25 * lit;
}

#endif  // SHADOWS
