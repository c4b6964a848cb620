#version 330 core
// The environment behind the scene (--background environment|blurred): a fullscreen triangle
// (fullscreen.vert) drawn after the clear, each pixel looking up the environment in its view
// direction at level u_lod of the specular chain, tone mapped like the scene (tone_map.glsl).
#define ENVIRONMENT_LIGHT

const float PI = 3.14159265358979;

uniform float u_exposure;      // as pbr.frag's
uniform int u_tone_mapper;     // 0 PBR Neutral, 1 ACES, 2 none (clamp), 3 AgX: one pass, so a uniform
#define TONE_MAP_UNIFORM
uniform vec2 u_viewport;       // destination size, pixels
uniform vec2 u_tan_half_fov;   // tan of half the horizontal and vertical field of view
uniform float u_lod;           // 0: sharp; the blurred level otherwise

#include "tone_map.glsl"
#include "environment.glsl"

out vec4 frag_color;

void main() {
  vec2 ndc = gl_FragCoord.xy / u_viewport * 2.0 - 1.0;
  vec3 eye = normalize(vec3(ndc * u_tan_half_fov, -1.0));
  vec3 d = mat3(u_env_from_eye) * eye;
  frag_color = vec4(display(environment_radiance(d, u_lod)), 1.0);
}
