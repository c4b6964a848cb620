// Texture coordinates of a material slot and the shading normal after normal mapping, shared by the
// PBR fragment shader (pbr.frag) and the dataset passes (passes.frag). Uses the inputs and material
// uniforms both declare: v_normal, v_tangent, v_uv0, v_uv1, u_uv_set, u_uv_transform,
// u_double_sided, u_normal_texture, u_normal_scale.

#ifdef HAS_UV
vec2 slot_uv(int slot) {
  vec2 uv = u_uv_set[slot] == 1 ? v_uv1 : v_uv0;
  return (u_uv_transform[slot] * vec3(uv, 1.0)).xy;
}
#endif

// The shading normal (and the geometric one) for the face the camera sees.
vec3 shading_normal() {
  vec3 ng = v_normal;
  float len = length(ng);
  ng = len > 1e-20 ? ng / len : vec3(0.0, 0.0, 1.0);
  // Back faces of double-sided materials are lit as their own front.
  float side = (u_double_sided && !gl_FrontFacing) ? -1.0 : 1.0;
#ifdef HAS_NORMAL_TEXTURE
  vec3 t = v_tangent.xyz - ng * dot(ng, v_tangent.xyz);
  float tlen = length(t);
  if (tlen > 1e-20) {
    t /= tlen;
    vec3 b = cross(ng, t) * (v_tangent.w < 0.0 ? -1.0 : 1.0);
    vec3 tn = texture(u_normal_texture, slot_uv(2)).xyz * 2.0 - 1.0;
    tn.xy *= u_normal_scale;
    vec3 n = mat3(t, b, ng) * tn;
    float nlen = length(n);
    if (nlen > 1e-20) return side * (n / nlen);
  }
#endif
  return side * ng;
}
