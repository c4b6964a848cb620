// Shadow maps of directional, spot and point lights, included by pbr.vert (with SHADOW_VERTEX_STAGE
// defined: shadow_coordinates() writes each light's map coordinates) and by pbr.frag (its light
// loop multiplies a light's attenuation by shadow_visibility). src/render/shadow_maps.h renders the
// maps, layers of u_shadow_maps for each light index below SHADOW_MAX_LIGHTS (pbr_shader_interface.h):
// one, or 6 cube faces for a point light (SHADOW_POINT: the programs of frames with one), and fills
// the Shadows block; the bias choices are in docs/shadows.md. The map coordinates are
// computed per vertex (exact: they are affine in the position, or projective for spot lights,
// divided per fragment) because per fragment they cost llvmpipe more than the lookups. SHADOW_SOFT:
// 4 lookups at +-radius texels instead of 1 (ShadowOptions::filter_taps). Everything
// is inside #ifdef SHADOWS, so a program without shadows compiles exactly as before they existed.
#ifdef SHADOWS

// Which light types pbr.frag's light loop looks up: point lights (type 0) only with SHADOW_POINT.
#ifdef SHADOW_POINT
#define SHADOW_CASTS(type) true
#else
#define SHADOW_CASTS(type) (type != 0)
#endif

#if LIGHT_COUNT < SHADOW_MAX_LIGHTS
#define SHADOW_SLOTS LIGHT_COUNT
#else
#define SHADOW_SLOTS SHADOW_MAX_LIGHTS
#endif

struct ShadowMap {
  mat4 eye_to_map;       // eye space to the map's clip space with the [-1, 1] -> [0, 1] bias folded in
  vec4 params;           // x: world size of a texel (perspective: at distance 1), y: 1 perspective,
                         // 2 point, z: normal offset in texels, w: filter radius in texture coordinates
  vec4 light_position;   // xyz: eye-space position of a perspective (spot, point) light, w: first layer
  vec4 light_direction;  // xyz: eye-space unit direction a directional light travels; point: x, y the
                         // faces' depth terms (z = x + y / w), z: 1 / the faces' widening
};

// Shared by every program, filled once per frame (binding point pbr::kShadowBlockBinding).
layout(std140) uniform Shadows {
  ShadowMap u_shadow[SHADOW_MAX_LIGHTS];
};

#ifdef SHADOW_VERTEX_STAGE
out vec4 v_shadow[SHADOW_SLOTS];  // map clip coordinates per light (w: 1 orthographic)

// Half a texel toward the light, whatever the angle: the depth bias of surfaces the light meets
// head-on (a floor under a straight-down sun), where the slope and normal offsets are 0 and
// llvmpipe's polygon offset units do nothing on a float depth map (constant_bias 2 to 2000 left a
// floor under a zenith light 70% shadowed; EnvironmentRenderTest.ASunAtTheZenithLightsTheFloor).
const float kShadowLightwardTexels = 0.5;

// Eye-space `position` with normal `normal` (need not be unit): moved along the normal, turned
// toward the light, by normal-offset texels times sin(angle to the light), and toward the light by
// kShadowLightwardTexels, into each light's map.
void shadow_coordinates(vec3 position, vec3 normal) {
  float len = length(normal);
  for (int k = 0; k < SHADOW_SLOTS; ++k) {
    ShadowMap s = u_shadow[k];
    bool perspective = s.params.y > 0.5;
    vec3 to_light = s.light_position.xyz - position;
    vec3 l = perspective ? normalize(to_light) : -s.light_direction.xyz;
    vec3 n = len > 1e-20 ? normal / len : l;
    float cos_l = dot(n, l);
    n = cos_l < 0.0 ? -n : n;
    float sin_l = sqrt(max(1.0 - cos_l * cos_l, 0.0));
    float texel = perspective ? s.params.x * length(to_light) : s.params.x;
    v_shadow[k] = s.eye_to_map * vec4(position + (n * (s.params.z * sin_l) + l * kShadowLightwardTexels) * texel, 1.0);
  }
}

#else
in vec4 v_shadow[SHADOW_SLOTS];
uniform sampler2DArrayShadow u_shadow_maps;  // depth compare GL_LEQUAL, GL_LINEAR: 2x2 PCF per tap

#ifdef SHADOW_POINT
// A point light's face (src/render/shadow_fit.h point_shadow_face: the major axis of d, the offset
// from the light in world axes) and, in it, the texture coordinates p.xy and depth ref of d.
void point_shadow_lookup(ShadowMap s, vec3 d, inout vec3 p, inout float ref, inout float layer) {
  vec3 a = abs(d);
  vec3 q;  // (x, y, w) of the face's clip coordinates
  if (a.x >= a.y && a.x >= a.z) {
    q = vec3(d.y, d.z, a.x);
    layer += d.x < 0.0 ? 1.0 : 0.0;
  } else if (a.y >= a.z) {
    q = vec3(d.z, d.x, a.y);
    layer += d.y < 0.0 ? 3.0 : 2.0;
  } else {
    q = vec3(d.x, d.y, a.z);
    layer += d.z < 0.0 ? 5.0 : 4.0;
  }
  float w = max(q.z, 1e-30);
  p.xy = 0.5 + 0.5 * s.light_direction.z * q.xy / w;
  ref = min(0.5 + 0.5 * (s.light_direction.x + s.light_direction.y / w), 1.0);
}
#endif

// How much of light `index` reaches this fragment: 1 lit, 0 in shadow, soft in between.
float shadow_visibility(int index) {
  ShadowMap s = u_shadow[index];
  vec4 c = v_shadow[index];
  vec3 p = c.xyz / max(c.w, 1e-30);
  // Past the far plane nothing casts: compare as at the far plane; behind a spot light (w <= 0):
  // ref 0 passes every comparison. A select, not a branch: branches around lookups cost llvmpipe.
  float ref = c.w > 0.0 ? min(p.z, 1.0) : 0.0;
#ifndef SHADOW_POINT
  float layer = float(index);
#else
  float layer = s.light_position.w;
  if (s.params.y > 1.5) point_shadow_lookup(s, c.xyz, p, ref, layer);
#endif
#ifndef SHADOW_SOFT
  return texture(u_shadow_maps, vec4(p.xy, layer, ref));  // one 2x2 bilinear PCF lookup
#else
  float r = s.params.w;
  float lit = texture(u_shadow_maps, vec4(p.xy + vec2(-r, -r), layer, ref));
  lit += texture(u_shadow_maps, vec4(p.xy + vec2(r, -r), layer, ref));
  lit += texture(u_shadow_maps, vec4(p.xy + vec2(-r, r), layer, ref));
  lit += texture(u_shadow_maps, vec4(p.xy + vec2(r, r), layer, ref));
  return 0.25 * lit;
#endif
}
#endif  // SHADOW_VERTEX_STAGE

#endif  // SHADOWS
