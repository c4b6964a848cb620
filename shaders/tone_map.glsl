// Tone mapping and sRGB encoding of the PBR fragment shader, included by pbr.frag (the C++ twins in
// src/render/tone_map.cpp are the tests' reference). Uses u_exposure and u_tone_mapper of pbr.frag.

// Khronos PBR Neutral.
vec3 pbr_neutral(vec3 color) {
  const float start_compression = 0.8 - 0.04;
  const float desaturation = 0.15;
  float x = min(color.r, min(color.g, color.b));
  float offset = x < 0.08 ? x - 6.25 * x * x : 0.04;
  color -= offset;
  float peak = max(color.r, max(color.g, color.b));
  if (peak < start_compression) return color;
  const float d = 1.0 - start_compression;
  float new_peak = 1.0 - d * d / (peak + d - start_compression);
  color *= new_peak / peak;
  float g = 1.0 - 1.0 / (desaturation * (peak - new_peak) + 1.0);
  return mix(color, vec3(new_peak), g);
}

// ACES filmic, Stephen Hill's fit of the RRT + ODT (input scaled by 1 / 0.6 as in his BakingLab).
vec3 aces_fitted(vec3 color) {
  const mat3 aces_input = mat3(0.59719, 0.07600, 0.02840, 0.35458, 0.90834, 0.13383, 0.04823,
                               0.01566, 0.83777);
  const mat3 aces_output = mat3(1.60475, -0.10208, -0.00327, -0.53108, 1.10813, -0.07276,
                                -0.07367, -0.00605, 1.07602);
  vec3 v = aces_input * (color / 0.6);
  vec3 a = v * (v + 0.0245786) - 0.000090537;
  vec3 b = v * (0.983729 * v + 0.4329510) + 0.238081;
  return aces_output * (a / b);
}

vec3 srgb_encode(vec3 c) {
  c = clamp(c, 0.0, 1.0);
  vec3 lo = 12.92 * c;
  vec3 hi = 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055;
  return mix(hi, lo, lessThanEqual(c, vec3(0.0031308)));
}

vec3 display(vec3 linear) {
  vec3 c = max(linear, vec3(0.0)) * u_exposure;
  if (u_tone_mapper == 0) c = pbr_neutral(c);
  else if (u_tone_mapper == 1) c = aces_fitted(c);
  return srgb_encode(c);
}
