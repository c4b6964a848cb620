#version 330 core
// Metallic-roughness PBR (glTF 2.0 spec, appendix B): Lambert diffuse plus GGX / height-correlated
// Smith / Schlick specular for KHR_lights_punctual lights, a hemisphere ambient fill (diffuse and a
// sky/ground reflection through an analytic environment-BRDF fit) standing in for image-based
// lighting, and emission, in linear light; then exposure, tone mapping and sRGB encoding (formulas
// as src/render/tone_map.cpp, the tests' reference), so the framebuffer holds display values and
// MSAA resolves and BLEND happen in display space.
// The renderer inserts #define lines after #version (pbr_program.cpp, build_pbr_program):
//   MATERIAL_SLOT_COUNT (src/render/pbr_shader_interface.h, its one definition),
//   LIGHT_COUNT n, LIGHT_TYPES t0, t1, ... (each 0 point, 1 spot, 2 directional; compile-time, so the
//   light loop unrolls without branches on the type), HAS_UV, HAS_BASE_COLOR_TEXTURE,
//   HAS_METALLIC_ROUGHNESS_TEXTURE, HAS_NORMAL_TEXTURE, HAS_OCCLUSION_TEXTURE, HAS_EMISSIVE_TEXTURE, HAS_VERTEX_COLOR, ALPHA_MASK, ALPHA_BLEND, UNLIT,
//   SHADOWS (shadows.glsl), HAS_TANGENTS, MATERIAL_EXTENSIONS and its extensions' defines (materials.glsl).

const float PI = 3.14159265358979;

struct Light {
  vec4 position_range;  // eye-space position (point, spot), range (0: infinite)
  vec4 direction_type;  // eye-space unit direction the light travels (spot, directional), type
                        // (also in LIGHT_TYPES): 0 point, 1 spot, 2 directional
  vec4 color;           // linear rgb * intensity (candela for point/spot, lux for directional)
  vec4 spot;            // x: angle scale 1 / (cos inner - cos outer), y: offset -cos outer * scale
};

// Shared by every program, filled once per frame (binding point pbr::kLightsBlockBinding).
layout(std140) uniform Lights {
  vec4 u_up;            // xyz: world up in eye space
  vec4 u_sky;           // rgb: fill radiance from the upper hemisphere
  vec4 u_ground;        // rgb: fill radiance from the lower hemisphere
  ivec4 u_light_count;  // x: LIGHT_COUNT
  Light u_lights[LIGHT_COUNT > 0 ? LIGHT_COUNT : 1];
};

// Per frame (set when a program is first used in a frame).
uniform float u_exposure;   // linear scale on radiance before tone mapping

// Per material.
uniform vec4 u_base_color_factor;
uniform float u_metallic_factor;
uniform float u_roughness_factor;
uniform float u_normal_scale;
uniform float u_occlusion_strength;
uniform vec3 u_emissive;  // emissiveFactor * KHR_materials_emissive_strength
uniform float u_alpha_cutoff;
uniform bool u_double_sided;
// Per texture slot: 0 base color, 1 metallic-roughness, 2 normal, 3 occlusion, 4 emissive.
uniform mat3 u_uv_transform[MATERIAL_SLOT_COUNT];  // KHR_texture_transform (identity without one)
uniform int u_uv_set[MATERIAL_SLOT_COUNT];         // TEXCOORD_n to sample
uniform sampler2D u_base_color_texture;
uniform sampler2D u_metallic_roughness_texture;
uniform sampler2D u_normal_texture;
uniform sampler2D u_occlusion_texture;
uniform sampler2D u_emissive_texture;

in vec3 v_position;
in vec3 v_normal;
#if defined(HAS_NORMAL_TEXTURE) || defined(HAS_TANGENTS)
in vec4 v_tangent;
#endif
#ifdef HAS_UV
in vec2 v_uv0;
in vec2 v_uv1;
#endif
#ifdef HAS_VERTEX_COLOR
in vec4 v_color0;
#endif

out vec4 frag_color;  // premultiplied display (sRGB-encoded) color, alpha = coverage

#include "surface_normal.glsl"

vec3 fresnel_schlick(vec3 f0, float v_dot_h) {
  float m = 1.0 - v_dot_h;
  float m2 = m * m;
  return f0 + (1.0 - f0) * (m2 * m2 * m);  // (1 - v.h)^5 without pow: cheaper on llvmpipe
}

// GGX / Trowbridge-Reitz normal distribution, alpha^2 = roughness^4.
float distribution_ggx(float n_dot_h, float a2) {
  float d = n_dot_h * n_dot_h * (a2 - 1.0) + 1.0;
  return a2 / (PI * d * d);
}

// Height-correlated Smith visibility V = G / (4 N.L N.V).
float visibility_smith(float n_dot_l, float n_dot_v, float a2) {
  float gv = n_dot_l * sqrt(n_dot_v * n_dot_v * (1.0 - a2) + a2);
  float gl = n_dot_v * sqrt(n_dot_l * n_dot_l * (1.0 - a2) + a2);
  float s = gv + gl;
  return s > 0.0 ? 0.5 / s : 0.0;
}

// Split-sum environment BRDF (scale, bias on F0), Karis' analytic fit for mobile.
vec2 environment_brdf(float roughness, float n_dot_v) {
  const vec4 c0 = vec4(-1.0, -0.0275, -0.572, 0.022);
  const vec4 c1 = vec4(1.0, 0.0425, 1.04, -0.04);
  vec4 r = roughness * c0 + c1;
  float a004 = min(r.x * r.x, exp2(-9.28 * n_dot_v)) * r.x + r.y;
  return vec2(-1.04, 1.04) * a004 + r.zw;
}

#include "tone_map.glsl"
#include "linear_output.glsl"
#include "shadows.glsl"
#include "environment.glsl"

#include "materials.glsl"

void main() {
  vec4 base = u_base_color_factor;
#ifdef HAS_VERTEX_COLOR
  base *= v_color0;
#endif
#ifdef HAS_BASE_COLOR_TEXTURE
  base *= texture(u_base_color_texture, slot_uv(0));
#endif
#ifdef ALPHA_MASK
  if (base.a < u_alpha_cutoff) discard;
#endif
#ifndef ALPHA_BLEND
  base.a = 1.0;
#endif

#ifdef UNLIT
  vec3 color = base.rgb;
#else
  vec3 n = shading_normal();
  vec3 v = normalize(-v_position);
  float metallic = u_metallic_factor;
  float roughness = u_roughness_factor;
#ifdef HAS_METALLIC_ROUGHNESS_TEXTURE
  vec4 mr = texture(u_metallic_roughness_texture, slot_uv(1));
  roughness *= mr.g;
  metallic *= mr.b;
#endif
  // 0.045: below it the highlight of a point light gets narrower than a pixel and aliases.
  roughness = clamp(roughness, 0.045, 1.0);
  metallic = clamp(metallic, 0.0, 1.0);
  float a2 = roughness * roughness * roughness * roughness;
  vec3 c_diff = base.rgb * (1.0 - metallic);
  vec3 f0 = mix(vec3(0.04), base.rgb, metallic);
  // Interpolated normals can face slightly away from the eye at silhouettes.
  float n_dot_v = clamp(dot(n, v), 1e-4, 1.0);
#ifdef MATERIAL_EXTENSIONS
  MaterialLayers mx = materials_inputs(base, metallic, roughness, n, v);
#endif

  vec3 color = vec3(0.0);
#if LIGHT_COUNT > 0
  const int light_types[LIGHT_COUNT] = int[LIGHT_COUNT](LIGHT_TYPES);
  for (int i = 0; i < LIGHT_COUNT; ++i) {
    Light light = u_lights[i];
    int type = light_types[i];
    vec3 l;
    float attenuation = 1.0;
    if (type == 2) {
      l = -light.direction_type.xyz;
    } else {
      vec3 d = light.position_range.xyz - v_position;
      float dist2 = max(dot(d, d), 1e-12);
      float dist = sqrt(dist2);
      l = d / dist;
      attenuation = 1.0 / dist2;
      float range = light.position_range.w;
      if (range > 0.0) {
        // KHR_lights_punctual's recommended window: clamp(1 - (d / range)^4, 0, 1) / d^2.
        float r = dist / range;
        attenuation *= clamp(1.0 - r * r * r * r, 0.0, 1.0);
      }
      if (type == 1) {
        float cd = dot(light.direction_type.xyz, -l);
        float s = clamp(cd * light.spot.x + light.spot.y, 0.0, 1.0);
        attenuation *= s * s;
      }
    }
#ifdef SHADOWS
    if (SHADOW_CASTS(type) && i < SHADOW_SLOTS && attenuation > 0.0 && dot(n, l) > 0.0)
      attenuation *= shadow_visibility(min(i, SHADOW_SLOTS - 1));
#endif
#ifdef MATERIAL_EXTENSIONS
    if (attenuation > 0.0) color += materials_punctual(mx, n, v, l, light.color.rgb * attenuation);
    continue;
#endif
    float n_dot_l = dot(n, l);
    if (n_dot_l <= 0.0 || attenuation <= 0.0) continue;
    vec3 h = normalize(l + v);
    float n_dot_h = max(dot(n, h), 0.0);
    float v_dot_h = max(dot(v, h), 0.0);
    vec3 f = fresnel_schlick(f0, v_dot_h);
    vec3 diffuse = (1.0 - f) * c_diff * (1.0 / PI);
    vec3 specular = f * (distribution_ggx(n_dot_h, a2) * visibility_smith(n_dot_l, n_dot_v, a2));
    color += (diffuse + specular) * light.color.rgb * (attenuation * n_dot_l);
  }
#endif

  float occlusion = 1.0;
#ifdef HAS_OCCLUSION_TEXTURE
  occlusion = 1.0 + u_occlusion_strength * (texture(u_occlusion_texture, slot_uv(3)).r - 1.0);
#endif
#ifdef ENVIRONMENT_LIGHT
#ifdef MATERIAL_EXTENSIONS
  color += materials_ambient(mx, n, v, materials_environment(mx, n, v)) * occlusion;
#else
  color += environment_light(n, v, n_dot_v, roughness, c_diff, f0, occlusion);
#endif
#else
  // Hemisphere fill: diffuse irradiance / pi of sky above and ground below is exactly this mix;
  // the reflection sees the horizon, sharp when smooth and spread toward the diffuse mix when rough.
  vec3 up = u_up.xyz;
  vec3 fill_diffuse = mix(u_ground.rgb, u_sky.rgb, 0.5 + 0.5 * dot(n, up));
  vec3 r = reflect(-v, n);
  float horizon_width = mix(0.05, 1.0, roughness);
  vec3 fill_reflected = mix(u_ground.rgb, u_sky.rgb, clamp(0.5 + 0.5 * dot(r, up) / horizon_width, 0.0, 1.0));
  vec2 env = environment_brdf(roughness, n_dot_v);
#ifdef MATERIAL_EXTENSIONS
  color += materials_ambient(mx, n, v, materials_hemisphere(mx, n, v)) * occlusion;
#else
  color += (c_diff * fill_diffuse + fill_reflected * (f0 * env.x + env.y)) * occlusion;
#endif
#endif

  vec3 emissive = u_emissive;
#ifdef HAS_EMISSIVE_TEXTURE
  emissive *= texture(u_emissive_texture, slot_uv(4)).rgb;
#endif
  color += emissive;
#endif  // UNLIT

  frag_color = vec4(output_color(color) * base.a, base.a);
}
