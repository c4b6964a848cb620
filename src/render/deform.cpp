#include "render/deform.h"

#include "render/pbr_shader_interface.h"
#include "scene/deform.h"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>

namespace flythrough {

namespace {

constexpr int kWidth = pbr::kDeformTextureWidth;

// Rows of kWidth texels holding `texels`, in 64 bits: callers compare it with GL_MAX_TEXTURE_SIZE before
// narrowing it to GL's int.
std::uint64_t rows_for(std::uint64_t texels) { return (texels + kWidth - 1) / kWidth; }

// a * b, or UINT64_MAX when it overflows (which no texture limit admits).
std::uint64_t times(std::uint64_t a, std::uint64_t b) {
  std::uint64_t out = 0;
  return __builtin_mul_overflow(a, b, &out) ? std::numeric_limits<std::uint64_t>::max() : out;
}

// An RGBA32F texture of `texels` (padded to whole rows), read with texelFetch only.
GlTexture float_texture(GlContext& context, std::vector<glm::vec4>& texels) {
  const GladGLContext& gl = context.gl();
  const int rows = static_cast<int>(std::max<std::uint64_t>(1, rows_for(texels.size())));  // checked by callers
  texels.resize(static_cast<std::size_t>(rows) * kWidth, glm::vec4(0.0f));
  GlTexture tex(context);
  gl.BindTexture(GL_TEXTURE_2D, tex.id());
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
  gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, kWidth, rows, 0, GL_RGBA, GL_FLOAT, texels.data());
  gl.BindTexture(GL_TEXTURE_2D, 0);
  return tex;
}

// The deltas of `p`'s targets in one texture; targets 0 (and a warning) when it would not fit.
GpuMorph upload_morph(GlContext& context, const Primitive& p, int max_rows, std::vector<std::string>& warnings) {
  GpuMorph m;
  bool has[3] = {false, false, false};
  for (const MorphTarget& t : p.targets) {
    has[0] = has[0] || !t.positions.empty();
    has[1] = has[1] || !t.normals.empty();
    has[2] = has[2] || !t.tangents.empty();
  }
  int slots = 0;
  for (int a = 0; a < 3; ++a) m.slots[a] = has[a] ? slots++ : -1;
  m.slots.w = slots;
  const std::size_t n = p.positions.size();
  const std::uint64_t total = times(times(p.targets.size(), static_cast<std::uint64_t>(slots)), n);
  if (slots == 0) return m;
  if (rows_for(total) > static_cast<std::uint64_t>(max_rows)) {
    warnings.push_back(p.name + ": " + std::to_string(p.targets.size()) + " morph targets of " + std::to_string(n) +
                       " vertices exceed GL_MAX_TEXTURE_SIZE; drawn without them");
    return m;
  }
  std::vector<glm::vec4> texels(static_cast<std::size_t>(total), glm::vec4(0.0f));
  for (std::size_t t = 0; t < p.targets.size(); ++t) {
    const std::vector<glm::vec3>* attrs[3] = {&p.targets[t].positions, &p.targets[t].normals, &p.targets[t].tangents};
    for (int a = 0; a < 3; ++a) {
      if (m.slots[a] < 0 || attrs[a]->empty()) continue;
      const std::size_t base = (t * static_cast<std::size_t>(slots) + static_cast<std::size_t>(m.slots[a])) * n;
      for (std::size_t v = 0; v < n; ++v) texels[base + v] = glm::vec4((*attrs[a])[v], 0.0f);
    }
  }
  m.deltas = float_texture(context, texels);
  m.targets = static_cast<int>(p.targets.size());
  m.vertex_count = static_cast<int>(n);
  return m;
}

// JOINTS_n / WEIGHTS_n as float attributes in a second buffer of the primitive's vertex array.
GlBuffer upload_skin_attributes(GlContext& context, const Primitive& p, GLuint vao) {
  const GladGLContext& gl = context.gl();
  const std::size_t n = p.positions.size();
  std::vector<glm::vec4> data;
  data.reserve(n * (p.joints1.empty() ? 2 : 4));
  for (const glm::u16vec4& j : p.joints0) data.emplace_back(j);
  data.insert(data.end(), p.weights0.begin(), p.weights0.end());
  for (const glm::u16vec4& j : p.joints1) data.emplace_back(j);
  data.insert(data.end(), p.weights1.begin(), p.weights1.end());
  GlBuffer buffer(context);
  gl.BindVertexArray(vao);
  gl.BindBuffer(GL_ARRAY_BUFFER, buffer.id());
  gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.size() * sizeof(glm::vec4)), data.data(), GL_STATIC_DRAW);
  const GLuint locations[] = {pbr::kJoints0Attribute, pbr::kWeights0Attribute, pbr::kJoints1Attribute,
                              pbr::kWeights1Attribute};
  for (std::size_t k = 0; k < data.size() / n; ++k) {
    gl.EnableVertexAttribArray(locations[k]);
    gl.VertexAttribPointer(locations[k], 4, GL_FLOAT, GL_FALSE, 0,
                           reinterpret_cast<const void*>(k * n * sizeof(glm::vec4)));
  }
  gl.BindVertexArray(0);
  gl.BindBuffer(GL_ARRAY_BUFFER, 0);
  return buffer;
}

// The scene without vertex data: what deformed_bounds reads.
Scene bounds_only(const Scene& scene) {
  Scene s;
  s.skins = scene.skins;
  s.node_world = scene.node_world;
  s.primitives.resize(scene.primitives.size());
  for (std::size_t i = 0; i < scene.primitives.size(); ++i) {
    s.primitives[i].bounds = scene.primitives[i].bounds;
    for (const MorphTarget& t : scene.primitives[i].targets) s.primitives[i].targets.push_back({{}, {}, {}, t.bounds});
  }
  return s;
}

// The instance matrices of `d` in a vertex buffer (read with a divisor of 1).
GlBuffer upload_instances(GlContext& context, const DrawInstance& d) {
  const GladGLContext& gl = context.gl();
  GlBuffer buffer(context);
  gl.BindBuffer(GL_ARRAY_BUFFER, buffer.id());
  gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(times(d.instances.size(), sizeof(glm::mat4))),
                d.instances.data(), GL_STATIC_DRAW);
  gl.BindBuffer(GL_ARRAY_BUFFER, 0);
  return buffer;
}

// Gives each skin some draw uses its block of joint matrices (4 texels each, usable_joints of them)
// at the front of the data texture: shared by all its draws, since a joint matrix does not depend
// on the skinned node. Returns the texels used.
std::uint64_t place_skins(const Scene& scene, std::vector<std::int64_t>& skin_base) {
  skin_base.assign(scene.skins.size(), -1);
  std::uint64_t texels = 0;
  for (const DrawInstance& d : scene.draws) {
    if (d.skin < 0 || skin_base[static_cast<std::size_t>(d.skin)] >= 0) continue;
    skin_base[static_cast<std::size_t>(d.skin)] = static_cast<std::int64_t>(texels);
    texels += 4 * static_cast<std::uint64_t>(usable_joints(scene.skins[static_cast<std::size_t>(d.skin)]));
  }
  return texels;
}

// The deform data texture must fit GL_MAX_TEXTURE_SIZE rows (and its texel indices a shader int).
Status check_data_texels(std::uint64_t texels, std::size_t skins, int max_rows) {
  const std::uint64_t rows = rows_for(texels);
  if (rows <= static_cast<std::uint64_t>(max_rows) && texels <= std::uint64_t(std::numeric_limits<int>::max())) {
    return {};
  }
  return fail("", "",
              "the joint matrices of " + std::to_string(skins) + " skins and the morph weights need " +
                  std::to_string(texels) + " texels (" + std::to_string(rows) + " rows of " + std::to_string(kWidth) +
                  "), more than GL_MAX_TEXTURE_SIZE (" + std::to_string(max_rows) + " rows) allows");
}

}  // namespace

Result<GpuDeform> GpuDeform::upload(GlContext& context, const Scene& scene, GpuScene& gpu,
                                    std::vector<std::string>& warnings) {
  const GladGLContext& gl = context.gl();
  GpuDeform out;
  out.shapes = bounds_only(scene);
  const int max_rows = gl_get_integer(gl, GL_MAX_TEXTURE_SIZE);
  out.morphs.resize(scene.primitives.size());
  for (std::size_t i = 0; i < scene.primitives.size(); ++i) {
    const Primitive& p = scene.primitives[i];
    if (!p.targets.empty()) out.morphs[i] = upload_morph(context, p, max_rows, warnings);
    if (!p.joints0.empty()) out.skin_buffers.push_back(upload_skin_attributes(context, p, gpu.primitives[i].vao.id()));
  }
  std::uint64_t texels = place_skins(scene, out.skin_base);
  for (DrawItem& item : gpu.draws) {
    const DrawInstance& d = scene.draws[static_cast<std::size_t>(item.scene_draw)];
    DeformedDraw dd;
    dd.draw = d;
    if (d.skin >= 0) {
      item.deform_features |= kSkinned;
      dd.joint_base = static_cast<int>(out.skin_base[static_cast<std::size_t>(d.skin)]);  // below texels: checked
    }
    if (out.morphs[static_cast<std::size_t>(d.primitive)].targets > 0 && !d.weights.empty()) {
      item.deform_features |= kMorphed;
      dd.weight_base = static_cast<int>(std::min<std::uint64_t>(texels, std::numeric_limits<int>::max()));
      texels += (d.weights.size() + 3) / 4;
    }
    if (!d.instances.empty()) {
      item.deform_features |= kInstanced;
      dd.instance_buffer = static_cast<int>(out.instance_buffers.size());
      out.instance_buffers.push_back(upload_instances(context, d));
      item.triangles *= d.instances.size();
    }
    if (item.deform_features == 0) continue;
    item.deform = static_cast<int>(out.draws.size());
    out.draws.push_back(std::move(dd));
  }
  if (Status fits = check_data_texels(texels, scene.skins.size(), max_rows); !fits) return fail(fits.error());
  out.data_texels = static_cast<int>(texels);
  if (out.data_texels > 0) {
    out.texels.assign(static_cast<std::size_t>(out.data_texels), glm::vec4(0.0f));
    out.data = float_texture(context, out.texels);
  }
  return out;
}

void GpuDeform::apply_pose(const GladGLContext& gl, const ScenePose* pose, std::vector<DrawItem>& opaque,
                           std::vector<DrawItem>& blend, DoubleAabb& world_bounds) {
  if (draws.empty()) return;
  const bool posed = pose != nullptr && pose->node_world.size() == shapes.node_world.size();
  const std::vector<glm::mat4>& node_world = posed ? pose->node_world : shapes.node_world;
  static const std::vector<float> kNone;
  std::vector<const std::vector<float>*> weights(draws.size(), &kNone);
  for (std::size_t s = 0; s < skin_base.size(); ++s) {
    if (skin_base[s] < 0) continue;
    const std::vector<glm::mat4> joints = joint_matrices(shapes.skins[s], node_world);
    for (std::size_t j = 0; j < joints.size(); ++j) {
      // Rows, so the shader can leave out the 4th, (0, 0, 0, 1) for the affine transforms of glTF.
      for (int r = 0; r < 4; ++r) {
        texels[static_cast<std::size_t>(skin_base[s]) + 4 * j + static_cast<std::size_t>(r)] =
            glm::vec4(joints[j][0][r], joints[j][1][r], joints[j][2][r], joints[j][3][r]);
      }
    }
  }
  for (std::size_t k = 0; k < draws.size(); ++k) {
    const DeformedDraw& dd = draws[k];
    const std::size_t node = static_cast<std::size_t>(std::max(dd.draw.node, 0));
    if (pose != nullptr && node < pose->node_weights.size()) weights[k] = &pose->node_weights[node];
    if (dd.weight_base >= 0) {
      const std::vector<float>& w = draw_weights(dd.draw, *weights[k]);
      for (std::size_t t = 0; t < w.size(); ++t) texels[static_cast<std::size_t>(dd.weight_base) + t / 4][t % 4] = w[t];
    }
  }
  if (data) {
    gl.BindTexture(GL_TEXTURE_2D, data.id());
    gl.TexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, kWidth, static_cast<int>(rows_for(texels.size())), GL_RGBA, GL_FLOAT,
                     texels.data());
    gl.BindTexture(GL_TEXTURE_2D, 0);
  }
  world_bounds = DoubleAabb{};
  for (std::vector<DrawItem>* items : {&opaque, &blend}) {
    for (DrawItem& item : *items) {
      if (item.deform >= 0) {
        const std::size_t k = static_cast<std::size_t>(item.deform);
        const Aabb box = deformed_bounds(shapes, draws[k].draw, node_world, *weights[k]);
        item.bounds = DoubleAabb{};
        if (!box.empty()) {
          item.bounds.add(glm::dvec3(box.min));
          item.bounds.add(glm::dvec3(box.max));
        }
        item.center = (item.bounds.min + item.bounds.max) * 0.5;
      }
      if (item.bounds.empty()) continue;
      world_bounds.add(item.bounds.min);
      world_bounds.add(item.bounds.max);
    }
  }
}

void GpuDeform::draw(const GladGLContext& gl, const PbrProgram& program, const DrawItem& item,
                     const GpuPrimitive& prim) const {
  const DeformedDraw& dd = draws[static_cast<std::size_t>(item.deform)];
  if (dd.joint_base >= 0 || dd.weight_base >= 0) {
    gl.ActiveTexture(GL_TEXTURE0 + pbr::kDeformDataTextureUnit);
    gl.BindTexture(GL_TEXTURE_2D, data.id());
  }
  if (dd.joint_base >= 0) {
    gl.Uniform1i(program.joint_base, dd.joint_base);
    gl.VertexAttrib4f(pbr::kWeights1Attribute, 0.0f, 0.0f, 0.0f, 0.0f);  // read only without JOINTS_1
  }
  const GpuMorph& morph = morphs[static_cast<std::size_t>(item.primitive)];
  if (dd.weight_base >= 0) {
    gl.ActiveTexture(GL_TEXTURE0 + pbr::kDeformMorphTextureUnit);
    gl.BindTexture(GL_TEXTURE_2D, morph.deltas.id());
    gl.Uniform1i(program.morph_count, morph.targets);
    gl.Uniform1i(program.morph_weight_base, dd.weight_base);
    gl.Uniform1i(program.morph_vertex_count, morph.vertex_count);
    gl.Uniform4i(program.morph_slots, morph.slots.x, morph.slots.y, morph.slots.z, morph.slots.w);
  }
  gl.ActiveTexture(GL_TEXTURE0);
  if (dd.instance_buffer < 0) {
    gl.DrawElements(GL_TRIANGLES, prim.index_count, prim.index_type, nullptr);
    return;
  }
  gl.BindBuffer(GL_ARRAY_BUFFER, instance_buffers[static_cast<std::size_t>(dd.instance_buffer)].id());
  for (GLuint c = 0; c < 4; ++c) {
    gl.EnableVertexAttribArray(pbr::kInstanceAttribute + c);
    gl.VertexAttribPointer(pbr::kInstanceAttribute + c, 4, GL_FLOAT, GL_FALSE, sizeof(glm::mat4),
                           reinterpret_cast<const void*>(c * sizeof(glm::vec4)));
    gl.VertexAttribDivisor(pbr::kInstanceAttribute + c, 1);
  }
  gl.BindBuffer(GL_ARRAY_BUFFER, 0);
  gl.DrawElementsInstanced(GL_TRIANGLES, prim.index_count, prim.index_type, nullptr,
                           static_cast<GLsizei>(dd.draw.instances.size()));
}

}  // namespace flythrough
