// Image-based lighting (split sum), included by pbr.frag and environment_background.frag; active
// with ENVIRONMENT_LIGHT (the renderer's kEnvironmentLight feature bit). The C++ side is
// src/render/environment_light.cpp (uploads) and environment_map.cpp (the same mapping and SH
// basis, the tests' reference). Needs PI.
#ifdef ENVIRONMENT_LIGHT

// Filled once per frame (binding point pbr::kEnvironmentBlockBinding).
layout(std140) uniform Environment {
  mat4 u_env_from_eye;  // rotation: eye space to the environment's (glTF world turned by -rotation)
  vec4 u_env_sh[9];     // rgb: irradiance SH coefficients, E(n) = sum c_i Y_i(n)
  vec4 u_env_params;    // x: intensity, y: the chain's last level (roughness 1), z: the blurred level
};
uniform sampler2D u_environment_specular;  // equirect, level k = GGX roughness k / y
uniform sampler2D u_environment_brdf;      // split-sum (scale, bias): x = n.v, y = roughness

// three.js's equirectangular mapping: u = 0.5 + atan2(z, x) / 2pi, v = acos(y) / pi from the top.
// Texture row 0 is the image's top row, so v needs no flip.
vec2 environment_uv(vec3 d) {
  return vec2(0.5 + atan(d.z, d.x) * (0.5 / PI), acos(clamp(d.y, -1.0, 1.0)) * (1.0 / PI));
}

vec3 environment_radiance(vec3 d, float lod) {
  return textureLod(u_environment_specular, environment_uv(d), lod).rgb * u_env_params.x;
}

vec3 environment_irradiance(vec3 n) {
  vec3 e = u_env_sh[0].rgb * 0.282095
         + u_env_sh[1].rgb * (0.488603 * n.y) + u_env_sh[2].rgb * (0.488603 * n.z)
         + u_env_sh[3].rgb * (0.488603 * n.x)
         + u_env_sh[4].rgb * (1.092548 * n.x * n.y) + u_env_sh[5].rgb * (1.092548 * n.y * n.z)
         + u_env_sh[6].rgb * (0.315392 * (3.0 * n.z * n.z - 1.0)) + u_env_sh[7].rgb * (1.092548 * n.x * n.z)
         + u_env_sh[8].rgb * (0.546274 * (n.x * n.x - n.y * n.y));
  return max(e, vec3(0.0)) * u_env_params.x;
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
