// Image-based lighting (split sum), included by pbr.frag and environment_background.frag; active
// with ENVIRONMENT_LIGHT (the renderer's kEnvironmentLight feature bit). The C++ side is
// src/render/environment_light.cpp (uploads) and environment_map.cpp (the same mapping and
// irradiance map, the tests' reference). Needs PI.
#ifdef ENVIRONMENT_LIGHT

// Filled once per frame (binding point pbr::kEnvironmentBlockBinding).
layout(std140) uniform Environment {
  mat4 u_env_from_eye;  // rotation: eye space to the environment's (glTF world turned by -rotation)
  vec4 u_env_params;    // x: intensity, y: the chain's last level (roughness 1), z: the blurred level
};
uniform sampler2D u_environment_specular;  // equirect, level k = GGX roughness k / y
uniform sampler2D u_environment_brdf;      // split-sum (scale, bias): x = n.v, y = roughness
uniform sampler2D u_environment_irradiance;  // equirect E(n), the exact cosine convolution

// three.js's equirectangular mapping: u = 0.5 + atan2(z, x) / 2pi, v = acos(y) / pi from the top.
// Texture row 0 is the image's top row, so v needs no flip.
vec2 environment_uv(vec3 d) {
  return vec2(0.5 + atan(d.z, d.x) * (0.5 / PI), acos(clamp(d.y, -1.0, 1.0)) * (1.0 / PI));
}

vec3 environment_radiance(vec3 d, float lod) {
  return textureLod(u_environment_specular, environment_uv(d), lod).rgb * u_env_params.x;
}

// Bilinear in the map (repeat in u), whose rows run from pole to pole: row j is at v = j / (rows - 1),
// as evaluate_irradiance reads it.
vec3 environment_irradiance(vec3 n) {
  vec2 uv = environment_uv(n);
  float rows = float(textureSize(u_environment_irradiance, 0).y);
  uv.y = (uv.y * (rows - 1.0) + 0.5) / rows;
  return textureLod(u_environment_irradiance, uv, 0.0).rgb * u_env_params.x;
}

// Diffuse irradiance / pi plus prefiltered radiance times the BRDF table's F0 scale and bias; the
// occlusion texture darkens both, the specular part by Lagarde's estimate from n.v and roughness
// ("Moving Frostbite to PBR", 2014), so occluded creases stop reflecting the sky.
vec3 environment_light(vec3 n, vec3 v, float n_dot_v, float roughness, vec3 c_diff, vec3 f0, float occlusion) {
  mat3 to_env = mat3(u_env_from_eye);
  vec3 r = to_env * reflect(-v, n);
  vec2 brdf = texture(u_environment_brdf, vec2(n_dot_v, roughness)).rg;
  vec3 diffuse = c_diff * environment_irradiance(to_env * n) * (1.0 / PI);
  vec3 specular = environment_radiance(r, roughness * u_env_params.y) * (f0 * brdf.x + brdf.y);
  float specular_occlusion =
      clamp(pow(n_dot_v + occlusion, exp2(-16.0 * roughness - 1.0)) - 1.0 + occlusion, 0.0, 1.0);
  return diffuse * occlusion + specular * specular_occlusion;
}

#endif  // ENVIRONMENT_LIGHT
