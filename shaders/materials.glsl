// KHR_materials_* lobes of the PBR fragment shader, included by pbr.frag, compiled only into variants
// whose material uses an extension (MATERIAL_EXTENSIONS and one define per extension: CLEARCOAT,
// SHEEN, SPECULAR_IOR, TRANSMISSION, VOLUME, IRIDESCENCE, ANISOTROPY; pbr_program.cpp's kFeatureNames). docs/materials.md
// lists each extension and its approximation. Uses pbr.frag's helpers (distribution_ggx,
// visibility_smith, environment_brdf, slot_uv's UV inputs) and u_exposure.
//
// The interface for light sources, each call in eye space with unit vectors:
//   MaterialLayers mx = materials_inputs(base, metallic, roughness, n, v);  // once per fragment
//   color += materials_punctual(mx, n, v, l, radiance);   // per light: radiance at the surface
//                                                        // (light color * attenuation, no cosine)
//   color += materials_ambient(mx, n, v, ambient) * occlusion;  // environment light, see AmbientLight
// materials_hemisphere fills AmbientLight from the hemisphere fill; image-based lighting fills it
// from its maps instead.

#ifdef MATERIAL_EXTENSIONS

// Texture slots of the extensions, in pbr::MaterialExtensionSlot order (pbr_shader_interface.h);
// slot k samples unit MX_TEXTURE_UNIT0 + k, bit k of u_mx_texture_mask says it holds a texture.
const int MX_CLEARCOAT = 0;            // R
const int MX_CLEARCOAT_ROUGHNESS = 1;  // G
const int MX_CLEARCOAT_NORMAL = 2;
const int MX_SPECULAR = 3;             // A
const int MX_SPECULAR_COLOR = 4;       // RGB, sRGB
const int MX_SHEEN_COLOR = 5;          // RGB, sRGB
const int MX_SHEEN_ROUGHNESS = 6;      // A
const int MX_TRANSMISSION = 7;         // R
const int MX_THICKNESS = 8;            // G
const int MX_IRIDESCENCE = 9;          // R
const int MX_IRIDESCENCE_THICKNESS = 10;  // G
const int MX_ANISOTROPY = 11;          // RG direction, B strength

uniform sampler2D u_mx_texture[MX_SLOT_COUNT];
uniform mat3 u_mx_uv_transform[MX_SLOT_COUNT];
uniform int u_mx_uv_set[MX_SLOT_COUNT];
uniform int u_mx_texture_mask;
uniform vec4 u_mx_clearcoat;      // factor, roughness, normal scale, -
uniform vec4 u_mx_specular;       // rgb: specular color, a: specular factor
uniform float u_mx_ior;
uniform vec4 u_mx_sheen;          // rgb: sheen color, a: sheen roughness
uniform float u_mx_transmission;  // transmission factor
uniform vec4 u_mx_attenuation;    // rgb: attenuation color, a: attenuation distance (0: none)
uniform float u_mx_thickness;     // thickness factor, local units
uniform vec4 u_mx_iridescence;    // factor, film ior, thickness minimum, maximum (nm)
uniform vec3 u_mx_anisotropy;     // cos rotation, sin rotation, strength
#ifdef TRANSMISSION
uniform sampler2D u_mx_background;  // the opaque frame (display values, mipmapped), unit MX_BACKGROUND_UNIT
uniform mat4 u_model_view;          // pbr.vert's; here for the model scale of the thickness
layout(std140) uniform Camera {
  mat4 u_projection;
};
#endif

struct MaterialLayers {
  vec3 base_color;
  float metallic;
  float roughness;      // perceptual, clamped
  float a2;             // roughness^4
  vec3 c_diff;          // base color * (1 - metallic)
  vec3 f0_dielectric;   // KHR_materials_specular / ior
  float specular_weight;
  float clearcoat;
  float clearcoat_roughness;
  float clearcoat_a2;
  vec3 clearcoat_normal;
  vec3 sheen_color;
  float sheen_roughness;
  float transmission;
  float thickness;      // eye-space units
  vec4 attenuation;     // rgb color, a distance (0: no attenuation)
  float iridescence;
  vec3 iridescence_dielectric;  // thin-film Fresnel at n.v over the dielectric F0
  vec3 iridescence_metal;       // ... and over the base color
  float anisotropy;             // strength
  vec3 anisotropy_t, anisotropy_b;  // the direction of the stretch and across it (eye space)
};

bool mx_has(int slot) { return (u_mx_texture_mask & (1 << slot)) != 0; }

#ifdef HAS_UV
vec2 mx_uv(int slot) {
  vec2 uv = u_mx_uv_set[slot] == 1 ? v_uv1 : v_uv0;
  return (u_mx_uv_transform[slot] * vec3(uv, 1.0)).xy;
}
// A macro, not a function: GLSL 3.30 indexes sampler arrays only with constant expressions.
#define mx_sample(slot) texture(u_mx_texture[slot], mx_uv(slot))
#else
#define mx_sample(slot) vec4(1.0)
#endif

vec3 mx_fresnel(vec3 f0, vec3 f90, float v_dot_h) {
  float x = 1.0 - v_dot_h;
  float x2 = x * x;
  return f0 + (f90 - f0) * (x2 * x2 * x);
}

float mx_max3(vec3 c) { return max(c.r, max(c.g, c.b)); }

// The clearcoat's own normal: its map in the geometric tangent frame, else the geometric normal
// (the spec: not the base layer's normal map).
vec3 mx_clearcoat_normal(vec3 n_shading) {
  vec3 ng = normalize(v_normal);
  if (u_double_sided && !gl_FrontFacing) ng = -ng;
#ifdef HAS_TANGENTS
  if (mx_has(MX_CLEARCOAT_NORMAL)) {
    vec3 t = v_tangent.xyz - ng * dot(ng, v_tangent.xyz);
    if (dot(t, t) > 1e-30) {
      t = normalize(t);
      vec3 b = cross(ng, t) * (v_tangent.w < 0.0 ? -1.0 : 1.0);
      vec3 tn = mx_sample(MX_CLEARCOAT_NORMAL).xyz * 2.0 - 1.0;
      tn.xy *= u_mx_clearcoat.z;
      vec3 nn = mat3(t, b, ng) * tn;
      if (dot(nn, nn) > 1e-30) return normalize(nn);
    }
  }
#endif
  return ng;
}

#ifdef IRIDESCENCE
// Thin-film interference (Belcour & Barla 2017, "A Practical Extension to Microfacet Theory for the
// Modeling of Varying Iridescence"), the formulation the KHR_materials_iridescence spec and the
// Khronos Sample Viewer use: Airy summation of two orders, the XYZ sensitivity in Fourier space.
vec3 mx_sensitivity(float opd, vec3 shift) {
  float phase = 2.0 * PI * opd * 1.0e-9;
  const vec3 val = vec3(5.4856e-13, 4.4201e-13, 5.2481e-13);
  const vec3 pos = vec3(1.6810e+06, 1.7953e+06, 2.2084e+06);
  const vec3 var = vec3(4.3278e+09, 9.3046e+09, 6.6121e+09);
  vec3 xyz = val * sqrt(2.0 * PI * var) * cos(pos * phase + shift) * exp(-phase * phase * var);
  xyz.x += 9.7470e-14 * sqrt(2.0 * PI * 4.5282e+09) * cos(2.2399e+06 * phase + shift.x) *
           exp(-4.5282e+09 * phase * phase);
  xyz /= 1.0685e-7;
  const mat3 xyz_to_rec709 = mat3(3.2404542, -0.9692660, 0.0556434, -1.5371385, 1.8760108, -0.2040259,
                                  -0.4985314, 0.0415560, 1.0572252);
  return xyz_to_rec709 * xyz;
}

vec3 mx_iridescence(float eta2, float cos1, float thickness, vec3 base_f0) {
  // The film fades to the outside medium (air) as its thickness goes to 0.
  float film_ior = mix(1.0, eta2, smoothstep(0.0, 0.03, thickness));
  float sin2_sq = (1.0 / film_ior) * (1.0 / film_ior) * (1.0 - cos1 * cos1);
  float cos2_sq = 1.0 - sin2_sq;
  if (cos2_sq < 0.0) return vec3(1.0);  // total internal reflection
  float cos2 = sqrt(cos2_sq);
  float r0 = (film_ior - 1.0) / (film_ior + 1.0);
  float r12 = mx_fresnel(vec3(r0 * r0), vec3(1.0), cos1).x;
  float t121 = 1.0 - r12;
  float phi12 = film_ior < 1.0 ? PI : 0.0;
  float phi21 = PI - phi12;
  vec3 sqrt_f0 = sqrt(clamp(base_f0, 0.0, 0.9999));
  vec3 base_ior = (1.0 + sqrt_f0) / (1.0 - sqrt_f0);
  vec3 r1 = (base_ior - film_ior) / (base_ior + film_ior);
  vec3 r23 = mx_fresnel(r1 * r1, vec3(1.0), cos2);
  vec3 phi23 = mix(vec3(0.0), vec3(PI), lessThan(base_ior, vec3(film_ior)));
  float opd = 2.0 * film_ior * thickness * cos2;
  vec3 phi = vec3(phi21) + phi23;
  vec3 r123 = clamp(r12 * r23, 1e-5, 0.9999);
  vec3 sqrt_r123 = sqrt(r123);
  vec3 rs = t121 * t121 * r23 / (1.0 - r123);
  vec3 result = r12 + rs;
  vec3 cm = rs - t121;
  for (int m = 1; m <= 2; ++m) {
    cm *= sqrt_r123;
    result += cm * 2.0 * mx_sensitivity(float(m) * opd, float(m) * phi);
  }
  return max(result, vec3(0.0));
}
#endif

MaterialLayers materials_inputs(vec4 base, float metallic, float roughness, vec3 n, vec3 v) {
  MaterialLayers m;
  m.base_color = base.rgb;
  m.metallic = metallic;
  m.roughness = roughness;
  m.a2 = roughness * roughness * roughness * roughness;
  m.c_diff = base.rgb * (1.0 - metallic);
  m.f0_dielectric = vec3(0.04);
  m.specular_weight = 1.0;
#ifdef SPECULAR_IOR
  float r = (u_mx_ior - 1.0) / (u_mx_ior + 1.0);
  vec3 specular_color = u_mx_specular.rgb;
  if (mx_has(MX_SPECULAR_COLOR)) specular_color *= mx_sample(MX_SPECULAR_COLOR).rgb;
  m.f0_dielectric = min(vec3(r * r) * specular_color, vec3(1.0));
  m.specular_weight = u_mx_specular.a * (mx_has(MX_SPECULAR) ? mx_sample(MX_SPECULAR).a : 1.0);
#endif
  m.clearcoat = 0.0;
  m.clearcoat_roughness = 0.045;
  m.clearcoat_a2 = 0.0;
  m.clearcoat_normal = n;
#ifdef CLEARCOAT
  m.clearcoat = u_mx_clearcoat.x * (mx_has(MX_CLEARCOAT) ? mx_sample(MX_CLEARCOAT).r : 1.0);
  float ccr = u_mx_clearcoat.y * (mx_has(MX_CLEARCOAT_ROUGHNESS) ? mx_sample(MX_CLEARCOAT_ROUGHNESS).g : 1.0);
  m.clearcoat_roughness = clamp(ccr, 0.045, 1.0);  // the base layer's floor, for the same aliasing reason
  m.clearcoat_a2 = m.clearcoat_roughness * m.clearcoat_roughness * m.clearcoat_roughness * m.clearcoat_roughness;
  m.clearcoat_normal = mx_clearcoat_normal(n);
#endif
  m.sheen_color = vec3(0.0);
  m.sheen_roughness = 0.0;
#ifdef SHEEN
  m.sheen_color = u_mx_sheen.rgb * (mx_has(MX_SHEEN_COLOR) ? mx_sample(MX_SHEEN_COLOR).rgb : vec3(1.0));
  m.sheen_roughness = clamp(u_mx_sheen.a * (mx_has(MX_SHEEN_ROUGHNESS) ? mx_sample(MX_SHEEN_ROUGHNESS).a : 1.0),
                            0.07, 1.0);  // below 0.07 sin^(1/r) underflows in float
#endif
  m.transmission = 0.0;
  m.thickness = 0.0;
  m.attenuation = vec4(1.0, 1.0, 1.0, 0.0);
#ifdef TRANSMISSION
  m.transmission = u_mx_transmission * (mx_has(MX_TRANSMISSION) ? mx_sample(MX_TRANSMISSION).r : 1.0);
#ifdef VOLUME
  float scale = length(u_model_view[0].xyz);  // uniform scale assumed, as the spec's thickness is
  m.thickness = u_mx_thickness * (mx_has(MX_THICKNESS) ? mx_sample(MX_THICKNESS).g : 1.0) * scale;
  m.attenuation = u_mx_attenuation;
#endif
#endif
  m.iridescence = 0.0;
  m.iridescence_dielectric = vec3(0.0);
  m.iridescence_metal = vec3(0.0);
#ifdef IRIDESCENCE
  m.iridescence = u_mx_iridescence.x * (mx_has(MX_IRIDESCENCE) ? mx_sample(MX_IRIDESCENCE).r : 1.0);
  float film = mx_has(MX_IRIDESCENCE_THICKNESS)
                   ? mix(u_mx_iridescence.z, u_mx_iridescence.w, mx_sample(MX_IRIDESCENCE_THICKNESS).g)
                   : u_mx_iridescence.w;
  float n_dot_v = clamp(dot(n, v), 1e-4, 1.0);
  m.iridescence_dielectric = mx_iridescence(u_mx_iridescence.y, n_dot_v, film, m.f0_dielectric);
  m.iridescence_metal = mx_iridescence(u_mx_iridescence.y, n_dot_v, film, base.rgb);
#endif
  m.anisotropy = 0.0;
  m.anisotropy_t = vec3(1.0, 0.0, 0.0);
  m.anisotropy_b = vec3(0.0, 1.0, 0.0);
#if defined(ANISOTROPY) && defined(HAS_TANGENTS)
  // The spec: direction in the tangent frame (texture RG, default +T) turned by the rotation.
  vec3 ng = normalize(v_normal);
  if (u_double_sided && !gl_FrontFacing) ng = -ng;
  vec3 t = v_tangent.xyz - n * dot(n, v_tangent.xyz);
  if (dot(t, t) > 1e-30) {
    t = normalize(t);
    vec3 b = cross(n, t) * (v_tangent.w < 0.0 ? -1.0 : 1.0);
    vec2 direction = vec2(1.0, 0.0);
    float strength = u_mx_anisotropy.z;
    if (mx_has(MX_ANISOTROPY)) {
      vec3 a = mx_sample(MX_ANISOTROPY).rgb;
      direction = a.xy * 2.0 - 1.0;
      strength *= a.z;
    }
    direction = mat2(u_mx_anisotropy.x, u_mx_anisotropy.y, -u_mx_anisotropy.y, u_mx_anisotropy.x) * direction;
    if (dot(direction, direction) > 1e-12) {
      m.anisotropy_t = mat3(t, b, n) * normalize(vec3(direction, 0.0));
      m.anisotropy_b = cross(ng, m.anisotropy_t);
      m.anisotropy = clamp(strength, 0.0, 1.0);
    }
  }
#endif
  return m;
}


// Charlie sheen distribution (Estevez & Kulla 2017), alpha = sheen roughness^2.
float mx_charlie(float n_dot_h, float sheen_roughness) {
  float inv_alpha = 1.0 / max(sheen_roughness * sheen_roughness, 1e-4);
  float sin2 = max(1.0 - n_dot_h * n_dot_h, 0.0);
  return (2.0 + inv_alpha) * pow(sin2, 0.5 * inv_alpha) / (2.0 * PI);
}

// The Charlie lobe's visibility with Estevez & Kulla's fit of its lambda (as the Khronos Sample
// Viewer's V_Sheen).
float mx_sheen_lambda_fit(float x, float alpha) {
  float t = (1.0 - alpha) * (1.0 - alpha);
  float a = mix(21.5473, 25.3245, t), b = mix(3.82987, 3.32435, t), c = mix(0.19823, 0.16801, t);
  float d = mix(-1.97760, -1.27393, t), e = mix(-4.32054, -4.85967, t);
  return a / (1.0 + b * pow(x, c)) + d * x + e;
}
float mx_sheen_lambda(float cos_theta, float alpha) {
  return cos_theta < 0.5 ? exp(mx_sheen_lambda_fit(cos_theta, alpha))
                         : exp(2.0 * mx_sheen_lambda_fit(0.5, alpha) - mx_sheen_lambda_fit(1.0 - cos_theta, alpha));
}
float mx_sheen_visibility(float n_dot_l, float n_dot_v, float sheen_roughness) {
  float alpha = sheen_roughness * sheen_roughness;
  float lambdas = 1.0 + mx_sheen_lambda(n_dot_v, alpha) + mx_sheen_lambda(n_dot_l, alpha);
  return clamp(1.0 / (lambdas * 4.0 * n_dot_v * n_dot_l), 0.0, 1.0);
}

// Directional albedo E(n.v, roughness) of that lobe, its numerical integral tabulated by
// scripts/sheen-albedo-table.py (rows n.v = 0.02, 1/8 .. 1, columns roughness 0.07 .. 1 in 8 steps),
// read bilinearly: the base layer under the sheen is scaled by 1 - max(sheen color) * E.
const float MX_SHEEN_E[72] = float[72](
    1.3581, 0.9029, 0.7289, 0.6863, 0.7009, 0.7368, 0.7656, 0.7602,
    0.2576, 0.4707, 0.4807, 0.5069, 0.5525, 0.6032, 0.6400, 0.6433,
    0.0186, 0.2081, 0.2918, 0.3526, 0.4146, 0.4743, 0.5180, 0.5300,
    0.0007, 0.0892, 0.1786, 0.2483, 0.3130, 0.3723, 0.4171, 0.4347,
    0.0000, 0.0348, 0.1060, 0.1727, 0.2354, 0.2921, 0.3355, 0.3564,
    0.0000, 0.0116, 0.0598, 0.1178, 0.1760, 0.2295, 0.2717, 0.2950,
    0.0000, 0.0030, 0.0306, 0.0769, 0.1290, 0.1790, 0.2200, 0.2455,
    0.0000, 0.0004, 0.0126, 0.0450, 0.0892, 0.1352, 0.1750, 0.2024,
    0.0000, 0.0000, 0.0026, 0.0201, 0.0545, 0.0960, 0.1348, 0.1638);
float mx_sheen_albedo(float n_dot_v, float sheen_roughness) {
  float fy = clamp(n_dot_v * 8.0, 0.0, 8.0);  // row 0 is n.v 0.02: close enough to 0 for a table this coarse
  float fx = clamp((sheen_roughness - 0.07) / (0.93 / 7.0), 0.0, 7.0);
  int y0 = min(int(fy), 7), x0 = min(int(fx), 6);
  float ty = fy - float(y0), tx = fx - float(x0);
  float top = mix(MX_SHEEN_E[y0 * 8 + x0], MX_SHEEN_E[y0 * 8 + x0 + 1], tx);
  float bottom = mix(MX_SHEEN_E[(y0 + 1) * 8 + x0], MX_SHEEN_E[(y0 + 1) * 8 + x0 + 1], tx);
  return min(mix(top, bottom, ty), 1.0);
}

#ifdef ANISOTROPY
// Anisotropic GGX (Burley 2012; the spec's and the Sample Viewer's form): alpha along the direction
// stretched toward 1 by strength^2, across it the base alpha. Returns D * V.
float mx_anisotropic_ggx(MaterialLayers m, vec3 n, vec3 v, vec3 l, vec3 h) {
  float alpha = m.roughness * m.roughness;
  float at = mix(alpha, 1.0, m.anisotropy * m.anisotropy);
  float ab = clamp(alpha, 0.001, 1.0);
  vec3 t = m.anisotropy_t, b = m.anisotropy_b;
  float n_dot_l = clamp(dot(n, l), 0.0, 1.0), n_dot_v = clamp(dot(n, v), 1e-4, 1.0);
  float n_dot_h = clamp(dot(n, h), 0.0, 1.0);
  float a2 = at * ab;
  vec3 f = vec3(ab * dot(t, h), at * dot(b, h), a2 * n_dot_h);
  float w2 = a2 / max(dot(f, f), 1e-30);
  float d = a2 * w2 * w2 / PI;
  float gv = n_dot_l * length(vec3(at * dot(t, v), ab * dot(b, v), n_dot_v));
  float gl = n_dot_v * length(vec3(at * dot(t, l), ab * dot(b, l), n_dot_l));
  return d * clamp(0.5 / max(gv + gl, 1e-30), 0.0, 1.0);
}

// The normal environment reflections see: bent toward the anisotropy's plane (Sample Viewer).
vec3 mx_anisotropic_reflection(MaterialLayers m, vec3 n, vec3 v) {
  vec3 direction = m.anisotropy >= 0.0 ? m.anisotropy_b : -m.anisotropy_t;
  vec3 tangent = cross(direction, v);
  vec3 bent = cross(tangent, direction);
  float bend = 1.0 - m.anisotropy * (1.0 - m.roughness);
  bend = bend * bend * bend * bend;
  return reflect(-v, normalize(mix(bent, n, bend)));
}
#endif

float mx_ior_roughness(float roughness, float ior) { return roughness * clamp(ior * 2.0 - 2.0, 0.0, 1.0); }

// The base layer (diffuse + specular, dielectric and metal mixed) and the transmission of one light.
vec3 mx_base_lobe(MaterialLayers m, vec3 n, vec3 v, vec3 l, float n_dot_v) {
  float n_dot_l = dot(n, l);
  vec3 h = normalize(l + v);
  float v_dot_h = max(dot(v, h), 0.0);
  vec3 dielectric_f = mx_fresnel(m.f0_dielectric * m.specular_weight, vec3(m.specular_weight), v_dot_h);
  vec3 metal_f = mx_fresnel(m.base_color, vec3(1.0), v_dot_h);
#ifdef IRIDESCENCE
  dielectric_f = mix(dielectric_f, m.iridescence_dielectric * m.specular_weight, m.iridescence);
  metal_f = mix(metal_f, m.iridescence_metal, m.iridescence);
#endif
  vec3 diffuse = vec3(0.0);
  vec3 specular = vec3(0.0);
  if (n_dot_l > 0.0) {
    diffuse = m.base_color * (n_dot_l / PI);
    float ds = distribution_ggx(max(dot(n, h), 0.0), m.a2) * visibility_smith(n_dot_l, n_dot_v, m.a2);
#ifdef ANISOTROPY
    if (m.anisotropy > 0.0) ds = mx_anisotropic_ggx(m, n, v, l, h);
#endif
    specular = vec3(ds * n_dot_l);
  }
#ifdef TRANSMISSION
  // Light from behind the surface, refracted toward the eye: the GGX lobe mirrored to the front
  // (the Khronos Sample Viewer's thin-surface approximation), tinted by the base color.
  vec3 l_mirror = normalize(l - 2.0 * n * dot(l, n));
  vec3 ht = normalize(l_mirror + v);
  float ta = mx_ior_roughness(m.roughness, u_mx_ior);
  float ta2 = max(ta * ta * ta * ta, 1e-6);
  float transmitted = distribution_ggx(max(dot(n, ht), 0.0), ta2) *
                      visibility_smith(max(dot(n, l_mirror), 0.0), n_dot_v, ta2) * max(-n_dot_l, 0.0);
  diffuse = mix(diffuse, m.base_color * transmitted, m.transmission);
#endif
  vec3 dielectric = mix(diffuse, specular, dielectric_f);
  vec3 metal = metal_f * specular;
  return mix(dielectric, metal, m.metallic);
}

vec3 materials_punctual(MaterialLayers m, vec3 n, vec3 v, vec3 l, vec3 radiance) {
  float n_dot_v = clamp(dot(n, v), 1e-4, 1.0);
  vec3 color = mx_base_lobe(m, n, v, l, n_dot_v);
  float n_dot_l = max(dot(n, l), 0.0);
#ifdef SHEEN
  if (n_dot_l > 0.0) {
    float sheen_max = mx_max3(m.sheen_color);
    float scaling = min(1.0 - sheen_max * mx_sheen_albedo(n_dot_v, m.sheen_roughness),
                        1.0 - sheen_max * mx_sheen_albedo(n_dot_l, m.sheen_roughness));
    vec3 h = normalize(l + v);
    vec3 sheen = m.sheen_color * (mx_charlie(max(dot(n, h), 0.0), m.sheen_roughness) *
                                  mx_sheen_visibility(n_dot_l, n_dot_v, m.sheen_roughness) * n_dot_l);
    color = color * scaling + sheen;
  }
#endif
#ifdef CLEARCOAT
  vec3 nc = m.clearcoat_normal;
  float nc_dot_v = clamp(dot(nc, v), 1e-4, 1.0);
  float nc_dot_l = dot(nc, l);
  vec3 coat = vec3(0.0);
  if (nc_dot_l > 0.0) {
    vec3 h = normalize(l + v);
    vec3 f = mx_fresnel(vec3(0.04), vec3(1.0), max(dot(v, h), 0.0));
    coat = f * (distribution_ggx(max(dot(nc, h), 0.0), m.clearcoat_a2) *
                visibility_smith(nc_dot_l, nc_dot_v, m.clearcoat_a2) * nc_dot_l);
  }
  vec3 coat_f = mx_fresnel(vec3(0.04), vec3(1.0), nc_dot_v);
  color = color * (1.0 - m.clearcoat * coat_f) + m.clearcoat * coat;
#endif
  return color * radiance;
}

// Environment light as the layers see it. diffuse: irradiance / pi about n (what a white Lambert
// surface reflects); specular: radiance prefiltered at the base roughness along reflect(-v, n);
// clearcoat: the same at the clearcoat roughness along reflect(-v, clearcoat_normal); sheen: the
// radiance the sheen lobe gathers (the diffuse term is a fair stand-in for a cloth lobe this broad);
// transmitted: radiance arriving through the surface along the refracted ray
// (materials_transmitted samples the opaque frame for it).
struct AmbientLight {
  vec3 diffuse;
  vec3 specular;
  vec3 clearcoat;
  vec3 sheen;
  vec3 transmitted;
};

#ifdef TRANSMISSION
vec3 srgb_decode(vec3 c) {
  return mix(pow((c + 0.055) / 1.055, vec3(2.4)), c / 12.92, lessThanEqual(c, vec3(0.04045)));
}

// The opaque scene behind the surface: the refracted ray leaves the volume after `thickness`, its
// exit point is projected into the captured frame, read at a level blurred by the roughness, and
// attenuated by Beer's law over the distance travelled. The frame holds display values: decoded
// from sRGB and divided by the exposure, which is the linear radiance wherever the tone mapper is
// near the identity (PBR Neutral below 0.76), compressed highlights stay compressed.
vec3 materials_transmitted(MaterialLayers m, vec3 n, vec3 v) {
  vec3 ray = refract(-v, n, 1.0 / max(u_mx_ior, 1.0)) * m.thickness;
  vec4 clip = u_projection * vec4(v_position + ray, 1.0);
  vec2 uv = clip.w > 0.0 ? clip.xy / clip.w * 0.5 + 0.5 : gl_FragCoord.xy / vec2(textureSize(u_mx_background, 0));
  float lod = log2(float(textureSize(u_mx_background, 0).x)) * mx_ior_roughness(m.roughness, u_mx_ior);
  vec3 behind = srgb_decode(textureLod(u_mx_background, uv, lod).rgb) / max(u_exposure, 1e-6);
  if (m.attenuation.a > 0.0) behind *= pow(m.attenuation.rgb, vec3(length(ray) / m.attenuation.a));
  return behind;
}
#endif

vec3 materials_ambient(MaterialLayers m, vec3 n, vec3 v, AmbientLight a) {
  float n_dot_v = clamp(dot(n, v), 1e-4, 1.0);
  vec2 env = environment_brdf(m.roughness, n_dot_v);
  vec3 dielectric_spec = (m.f0_dielectric * m.specular_weight * env.x + m.specular_weight * env.y);
  vec3 metal_spec = m.base_color * env.x + env.y;
#ifdef IRIDESCENCE
  // The thin film replaces the Fresnel term (env.x + env.y: the lobe's albedo at F = 1).
  dielectric_spec = mix(dielectric_spec, m.iridescence_dielectric * m.specular_weight * (env.x + env.y),
                        m.iridescence);
  metal_spec = mix(metal_spec, m.iridescence_metal * (env.x + env.y), m.iridescence);
#endif
  vec3 diffuse = m.base_color * a.diffuse;
#ifdef TRANSMISSION
  diffuse = mix(diffuse, m.base_color * a.transmitted, m.transmission);
#endif
  vec3 dielectric = diffuse * (1.0 - dielectric_spec) + a.specular * dielectric_spec;
  vec3 color = mix(dielectric, a.specular * metal_spec, m.metallic);
#ifdef SHEEN
  float e = mx_sheen_albedo(n_dot_v, m.sheen_roughness);
  color = color * (1.0 - mx_max3(m.sheen_color) * e) + m.sheen_color * a.sheen * e;
#endif
#ifdef CLEARCOAT
  float nc_dot_v = clamp(dot(m.clearcoat_normal, v), 1e-4, 1.0);
  vec2 cenv = environment_brdf(m.clearcoat_roughness, nc_dot_v);
  vec3 coat_f = mx_fresnel(vec3(0.04), vec3(1.0), nc_dot_v);
  color = color * (1.0 - m.clearcoat * coat_f) + m.clearcoat * a.clearcoat * (0.04 * cenv.x + cenv.y);
#endif
  return color;
}

// pbr.frag's hemisphere fill as AmbientLight: sky above, ground below, the reflections seeing the
// horizon sharp when smooth and spread when rough.
vec3 mx_hemisphere(vec3 dir, float width, vec3 up) {
  return mix(u_ground.rgb, u_sky.rgb, clamp(0.5 + 0.5 * dot(dir, up) / width, 0.0, 1.0));
}

// The base lobe's reflection direction: the mirror one, or the anisotropic lobe's.
vec3 mx_reflection(MaterialLayers m, vec3 n, vec3 v) {
  vec3 r = reflect(-v, n);
#ifdef ANISOTROPY
  if (m.anisotropy > 0.0) r = mx_anisotropic_reflection(m, n, v);
#endif
  return r;
}

// An AmbientLight from its diffuse, base and clearcoat light; sheen sees the diffuse light and
// transmission the refracted opaque scene, whatever lights the rest.
AmbientLight mx_ambient(MaterialLayers m, vec3 n, vec3 v, vec3 diffuse, vec3 specular, vec3 clearcoat) {
  AmbientLight a;
  a.diffuse = diffuse;
  a.specular = specular;
  a.clearcoat = clearcoat;
  a.sheen = diffuse;
  a.transmitted = vec3(0.0);
#ifdef TRANSMISSION
  a.transmitted = materials_transmitted(m, n, v);
#endif
  return a;
}

AmbientLight materials_hemisphere(MaterialLayers m, vec3 n, vec3 v) {
  vec3 up = u_up.xyz;
  return mx_ambient(m, n, v, mix(u_ground.rgb, u_sky.rgb, 0.5 + 0.5 * dot(n, up)),
                    mx_hemisphere(mx_reflection(m, n, v), mix(0.05, 1.0, m.roughness), up),
                    mx_hemisphere(reflect(-v, m.clearcoat_normal), mix(0.05, 1.0, m.clearcoat_roughness), up));
}

#ifdef ENVIRONMENT_LIGHT
// The environment (environment.glsl) as the layers' ambient light, the way materials_hemisphere
// gives today's fill: irradiance / pi about n, prefiltered radiance along each lobe's reflection at
// its roughness, the refracted opaque scene.
AmbientLight materials_environment(MaterialLayers m, vec3 n, vec3 v) {
  mat3 to_env = mat3(u_env_from_eye);
  return mx_ambient(m, n, v, environment_irradiance(to_env * n) * (1.0 / PI),
                    environment_radiance(to_env * mx_reflection(m, n, v), m.roughness * u_env_params.y),
                    environment_radiance(to_env * reflect(-v, m.clearcoat_normal),
                                         m.clearcoat_roughness * u_env_params.y));
}
#endif  // ENVIRONMENT_LIGHT

#endif  // MATERIAL_EXTENSIONS
