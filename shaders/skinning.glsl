// Vertex deformation, included by pbr.vert: morph targets, then skinning, then EXT_mesh_gpu_instancing
// (render/deform.h feeds it). Each part is compiled only into variants with its define (SKINNED,
// MORPHED, INSTANCED), so static meshes run none of it.
//   Joint matrices and morph weights: one RGBA32F texture per frame, DEFORM_TEXTURE_WIDTH texels a
//   row (a matrix is 4 texels, its rows; 4 weights a texel), so 200+ joints fit where a uniform
//   array would not. Morph deltas: one RGBA32F texture per primitive, texel
//   (target * slots + slot) * vertex_count + vertex, any number of targets.

#if defined(SKINNED) || defined(MORPHED)
uniform sampler2D u_deform_data;
vec4 deform_texel(sampler2D s, int i) {
  return texelFetch(s, ivec2(i % DEFORM_TEXTURE_WIDTH, i / DEFORM_TEXTURE_WIDTH), 0);
}
#endif

#ifdef MORPHED
uniform sampler2D u_morph_deltas;
uniform int u_morph_count;         // targets
uniform int u_morph_weight_base;   // first texel of this draw's weights in u_deform_data
uniform int u_morph_vertex_count;
uniform ivec4 u_morph_slots;       // slot of POSITION, NORMAL, TANGENT deltas (-1: none), slots per target

vec3 morph_delta(int target, int slot) {
  return deform_texel(u_morph_deltas, (target * u_morph_slots.w + slot) * u_morph_vertex_count + gl_VertexID).xyz;
}

void apply_morphs(inout vec3 position, inout vec3 normal, inout vec4 tangent) {
  for (int k = 0; k < u_morph_count; ++k) {
    float w = deform_texel(u_deform_data, u_morph_weight_base + k / 4)[k % 4];
    if (w == 0.0) continue;
    if (u_morph_slots.x >= 0) position += w * morph_delta(k, u_morph_slots.x);
    if (u_morph_slots.y >= 0) normal += w * morph_delta(k, u_morph_slots.y);
    if (u_morph_slots.z >= 0) tangent.xyz += w * morph_delta(k, u_morph_slots.z);
  }
}
#endif

#ifdef SKINNED
layout(location = ATTRIB_JOINTS0) in vec4 a_joints0;
layout(location = ATTRIB_WEIGHTS0) in vec4 a_weights0;
layout(location = ATTRIB_JOINTS1) in vec4 a_joints1;
layout(location = ATTRIB_WEIGHTS1) in vec4 a_weights1;
uniform int u_joint_base;  // first texel of this draw's joint matrices in u_deform_data

// Adds w times rows 0..2 of joint `joint`'s matrix (texels 0..2 of its 4; row 3 is (0, 0, 0, 1):
// glTF joint and inverse bind transforms are affine), so a joint costs 3 fetches, not 4.
void add_joint(inout vec4 r0, inout vec4 r1, inout vec4 r2, float joint, float w) {
  int i = u_joint_base + 4 * int(joint);
  r0 += w * deform_texel(u_deform_data, i);
  r1 += w * deform_texel(u_deform_data, i + 1);
  r2 += w * deform_texel(u_deform_data, i + 2);
}

mat4 skin_matrix() {
  vec4 r0 = vec4(0.0), r1 = vec4(0.0), r2 = vec4(0.0);
  add_joint(r0, r1, r2, a_joints0.x, a_weights0.x);
  add_joint(r0, r1, r2, a_joints0.y, a_weights0.y);
  if (a_weights0.z != 0.0 || a_weights0.w != 0.0) {  // most vertices of most meshes have 1-2 joints
    add_joint(r0, r1, r2, a_joints0.z, a_weights0.z);
    add_joint(r0, r1, r2, a_joints0.w, a_weights0.w);
  }
  if (a_weights1 != vec4(0.0)) {
    add_joint(r0, r1, r2, a_joints1.x, a_weights1.x);
    add_joint(r0, r1, r2, a_joints1.y, a_weights1.y);
    add_joint(r0, r1, r2, a_joints1.z, a_weights1.z);
    add_joint(r0, r1, r2, a_joints1.w, a_weights1.w);
  }
  return transpose(mat4(r0, r1, r2, vec4(0.0, 0.0, 0.0, 1.0)));
}
#endif

#ifdef INSTANCED
layout(location = ATTRIB_INSTANCE) in mat4 a_instance;  // locations ATTRIB_INSTANCE .. + 3
#endif

#if defined(SKINNED) || defined(INSTANCED)
// Inverse transpose of m's 3x3 from its cofactors (normals stay perpendicular under any scale).
mat3 deform_normal_matrix(mat4 m) {
  vec3 c0 = m[0].xyz, c1 = m[1].xyz, c2 = m[2].xyz;
  mat3 cof = mat3(cross(c1, c2), cross(c2, c0), cross(c0, c1));
  float det = dot(c0, cof[0]);
  return cof * (1.0 / (abs(det) > 1e-30 ? det : 1.0));
}
#endif

// Applies the variant's deformations: the local attributes, and the model-view and normal matrices
// (extended by the skin or instance matrix).
void deform_vertex(inout vec3 position, inout vec3 normal, inout vec4 tangent, inout mat4 model_view,
                   inout mat3 normal_matrix) {
#ifdef MORPHED
  apply_morphs(position, normal, tangent);
#endif
#ifdef SKINNED
  mat4 skin = skin_matrix();
  model_view = model_view * skin;
  normal_matrix = normal_matrix * deform_normal_matrix(skin);
#endif
#ifdef INSTANCED
  model_view = model_view * a_instance;
  normal_matrix = normal_matrix * deform_normal_matrix(a_instance);
#endif
}
