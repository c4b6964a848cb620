// Skins, morph targets and EXT_mesh_gpu_instancing: the Converter stages that read what the GPU
// deforms (JOINTS_n / WEIGHTS_n, targets, default weights, joints and inverse bind matrices,
// instance TRS). Rules for imperfect files, each a one-line warning:
//   weights of a vertex that do not sum to 1 within 0.02 (8 quantized unsigned-byte weights can miss
//   by 8 * 0.5/255 = 0.016) are renormalized to sum 1; all-zero weights bind the vertex to its
//   first joint with weight 1; every vertex's weights are rescaled to sum exactly 1;
//   a joint index whose weight is 0 is set to 0 (it draws nothing; never reads past the joints);
//   mesh or node weights of the wrong length are cut or padded with zeros;
//   a joint node outside the drawn scene keeps the identity as its world matrix.
// Errors: joint indices at or past the skin's joint count with a non-zero weight, joints or
// skeletons that are not nodes, too few inverse bind matrices, target accessors whose count is not
// the vertex count, primitives of one mesh with different target counts, negative or non-finite
// weights, instance accessors of different counts.
#include "scene/detail/converter.h"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cmath>

namespace flythrough::detail {

namespace {

constexpr float kWeightSumTolerance = 0.02f;

}  // namespace

// Reads `accessor` for `use` as `components` floats per element; `count` 0 = any count.
Result<std::vector<float>> Converter::read_floats(int accessor, AccessorUse use, const std::string& user,
                                                  std::size_t count, int components) {
  const Result<AccessorInfo> checked = check_accessor(ctx_, model_, accessor, use, user);
  if (!checked) return fail(checked.error());
  const AccessorInfo& info = *checked;
  if (count != 0 && info.count != count) {
    return ctx_.fail(user, "has " + std::to_string(info.count) + " elements, expected " + std::to_string(count));
  }
  if (Status charged =
          ctx_.charge(info.count * static_cast<std::size_t>(components) * sizeof(float), user, "decoded accessor");
      !charged) {
    return fail(std::move(charged.error()));
  }
  std::vector<float> out(info.count * static_cast<std::size_t>(components), 0.0f);
  decode_floats(model_, info, out.data(), components);
  return out;
}

// Renormalizes the 8 weights of each vertex (rules at the top of the file).
Status Converter::normalize_weights(const std::string& where, Primitive& prim) {
  const std::size_t n = prim.weights0.size();
  const bool two = !prim.weights1.empty();
  std::size_t off = 0, zero = 0;
  for (std::size_t v = 0; v < n; ++v) {
    glm::vec4& w0 = prim.weights0[v];
    glm::vec4 none(0.0f);
    glm::vec4& w1 = two ? prim.weights1[v] : none;
    float sum = 0;
    for (int set = 0; set < 2; ++set) {
      for (int c = 0; c < 4; ++c) {
        const float w = set == 0 ? w0[c] : w1[c];
        if (!std::isfinite(w) || w < 0) {
          return ctx_.fail(where + ".attributes.WEIGHTS_" + std::to_string(set),
                           "element " + std::to_string(v) + " has the weight " + short_number(w) +
                               " (weights must be finite and not negative)");
        }
        sum += w;
      }
    }
    if (sum == 0) {
      ++zero;
      w0 = glm::vec4(1, 0, 0, 0);
      sum = 1;
    } else if (std::abs(sum - 1.0f) > kWeightSumTolerance) {
      ++off;
    }
    w0 /= sum;
    w1 /= sum;
    for (int c = 0; c < 4; ++c) {
      if (w0[c] == 0) prim.joints0[v][c] = 0;
      if (two && w1[c] == 0) prim.joints1[v][c] = 0;
    }
  }
  if (off > 0) {
    ctx_.warn(where, std::to_string(off) + " of " + std::to_string(n) +
                         " vertices have skin weights that do not sum to 1 (+-0.02); renormalized");
  }
  if (zero > 0) {
    ctx_.warn(where, std::to_string(zero) + " of " + std::to_string(n) +
                         " vertices have all skin weights 0; bound to their first joint");
  }
  return {};
}

Status Converter::skin_attributes(const tinygltf::Primitive& tp, const std::string& where, std::size_t vertex_count,
                                  const DracoGeometry* draco, Primitive& prim) {
  for (int set = 0; set < 2; ++set) {
    const std::string joints = "JOINTS_" + std::to_string(set), weights = "WEIGHTS_" + std::to_string(set);
    const bool has_j = tp.attributes.count(joints) || (draco && draco->attributes.count(joints));
    const bool has_w = tp.attributes.count(weights) || (draco && draco->attributes.count(weights));
    if (!has_j && !has_w) continue;
    if (has_j != has_w) {
      return ctx_.fail(where + ".attributes",
                       "has " + (has_j ? joints : weights) + " without " + (has_j ? weights : joints));
    }
    if (set == 1 && prim.joints0.empty()) return ctx_.fail(where + ".attributes", "has JOINTS_1 without JOINTS_0");
    std::vector<glm::vec4> j;
    std::vector<glm::vec4>& w = set == 0 ? prim.weights0 : prim.weights1;
    if (Status s = read_attribute(tp, joints.c_str(), AccessorUse::Joints, vertex_count, where, j, draco); !s) return s;
    if (Status s = read_attribute(tp, weights.c_str(), AccessorUse::Weights, vertex_count, where, w, draco); !s) {
      return s;
    }
    std::vector<glm::u16vec4>& out = set == 0 ? prim.joints0 : prim.joints1;
    out.resize(j.size());
    for (std::size_t v = 0; v < j.size(); ++v) out[v] = glm::u16vec4(glm::clamp(j[v], 0.0f, 65535.0f));
  }
  if (prim.joints0.empty()) return {};
  return normalize_weights(where, prim);
}

Status Converter::morph_targets(const tinygltf::Primitive& tp, const std::string& where, std::size_t vertex_count,
                                Primitive& prim) {
  prim.targets.resize(tp.targets.size());
  for (std::size_t t = 0; t < tp.targets.size(); ++t) {
    MorphTarget& target = prim.targets[t];
    for (const auto& [name, accessor] : tp.targets[t]) {
      std::vector<glm::vec3>* dst = name == "POSITION"  ? &target.positions
                                    : name == "NORMAL"  ? &target.normals
                                    : name == "TANGENT" ? &target.tangents
                                                        : nullptr;
      if (dst == nullptr) continue;  // TEXCOORD_n / COLOR_n targets: not drawn
      const std::string user = where + ".targets[" + std::to_string(t) + "]." + name;
      const Result<std::vector<float>> read = read_floats(accessor, AccessorUse::MorphDelta, user, 0, 3);
      if (!read) return fail(read.error());
      const std::vector<float>& values = *read;
      if (values.size() / 3 != vertex_count) {
        return ctx_.fail(user, "has " + std::to_string(values.size() / 3) + " elements but POSITION has " +
                                   std::to_string(vertex_count));
      }
      dst->resize(vertex_count);
      for (std::size_t v = 0; v < vertex_count; ++v) {
        (*dst)[v] = glm::vec3(values[3 * v], values[3 * v + 1], values[3 * v + 2]);
        if (!std::isfinite((*dst)[v].x + (*dst)[v].y + (*dst)[v].z)) {
          return ctx_.fail(user, "element " + std::to_string(v) + " is not finite");
        }
        if (dst == &target.positions) target.bounds.add(target.positions[v]);
      }
    }
  }
  return {};
}

// The default weights of mesh `m` (one per target; checked against every primitive's targets).
Status Converter::mesh_weights(std::size_t m, Mesh& mesh) {
  const tinygltf::Mesh& tm = model_.meshes[m];
  const std::string where = indexed("meshes", m);
  std::size_t targets = 0;
  for (std::size_t p = 0; p < tm.primitives.size(); ++p) {
    const std::size_t here = tm.primitives[p].targets.size();
    if (p > 0 && here != targets) {
      return ctx_.fail(where + ".primitives[" + std::to_string(p) + "]",
                       "has " + std::to_string(here) + " morph targets but primitives[0] has " +
                           std::to_string(targets) + " (glTF requires the same number)");
    }
    targets = here;
  }
  mesh.weights = fitted_weights(tm.weights, targets, where + ".weights", {});
  return {};
}

std::vector<float> Converter::fitted_weights(const std::vector<double>& given, std::size_t targets,
                                             const std::string& where, const std::vector<float>& fallback) {
  if (given.empty()) return fallback.empty() ? std::vector<float>(targets, 0.0f) : fallback;
  std::vector<float> out(targets, 0.0f);
  for (std::size_t k = 0; k < std::min(targets, given.size()); ++k) {
    out[k] = std::isfinite(given[k]) ? static_cast<float>(given[k]) : 0.0f;
  }
  if (given.size() != targets) {
    ctx_.warn(where, "has " + std::to_string(given.size()) + " values for " + std::to_string(targets) +
                         " morph targets; cut or padded with zeros");
  }
  return out;
}

// EXT_mesh_gpu_instancing on node `i`: one T * R * S matrix per instance.
Result<std::vector<glm::mat4>> Converter::node_instances(std::size_t i) {
  const tinygltf::Node& node = model_.nodes[i];
  const auto ext = node.extensions.find("EXT_mesh_gpu_instancing");
  if (ext == node.extensions.end()) return std::vector<glm::mat4>();
  const std::string where = indexed("nodes", i) + ".extensions.EXT_mesh_gpu_instancing";
  const tinygltf::Value* attributes = member(ext->second, "attributes");
  if (attributes == nullptr || !attributes->IsObject()) return ctx_.fail(where, "has no attributes object");
  struct Part {
    const char* name;
    AccessorUse use;
    int components;
    std::vector<float> values;
  } parts[] = {{"TRANSLATION", AccessorUse::InstanceTranslation, 3, {}},
               {"ROTATION", AccessorUse::InstanceRotation, 4, {}},
               {"SCALE", AccessorUse::InstanceScale, 3, {}}};
  std::size_t count = 0;
  for (Part& part : parts) {
    const tinygltf::Value* a = member(*attributes, part.name);
    if (a == nullptr) continue;
    const std::optional<int> index = integer(a);
    const std::string user = where + ".attributes." + part.name;
    if (!index) return ctx_.fail(user, "must be an accessor index");
    Result<std::vector<float>> values = read_floats(*index, part.use, user, count, part.components);
    if (!values) return fail(std::move(values.error()));
    part.values = std::move(*values);
    count = part.values.size() / static_cast<std::size_t>(part.components);
  }
  if (count == 0) return ctx_.fail(where + ".attributes", "has none of TRANSLATION, ROTATION, SCALE");
  if (Status charged =
          ctx_.charge(count * sizeof(glm::mat4), where, "the matrices of " + std::to_string(count) + " instances");
      !charged) {
    return fail(std::move(charged.error()));
  }
  std::vector<glm::mat4> out(count);
  for (std::size_t k = 0; k < count; ++k) {
    glm::vec3 t(0), s(1);
    glm::quat q(1, 0, 0, 0);
    if (!parts[0].values.empty())
      t = glm::vec3(parts[0].values[3 * k], parts[0].values[3 * k + 1], parts[0].values[3 * k + 2]);
    if (!parts[1].values.empty()) {
      const float* r = &parts[1].values[4 * k];
      q = glm::quat(r[3], r[0], r[1], r[2]);
      const float len = glm::length(q);
      q = len > 0 && std::isfinite(len) ? q / len : glm::quat(1, 0, 0, 0);
    }
    if (!parts[2].values.empty())
      s = glm::vec3(parts[2].values[3 * k], parts[2].values[3 * k + 1], parts[2].values[3 * k + 2]);
    out[k] = glm::translate(glm::mat4(1.0f), t) * glm::mat4_cast(q) * glm::scale(glm::mat4(1.0f), s);
    if (!finite(glm::dmat4(out[k]))) return ctx_.fail(where, "instance " + std::to_string(k) + " is not finite");
  }
  return out;
}

// One glTF skin: joints checked against the nodes, inverse bind matrices (identity when absent).
Result<Skin> Converter::skin(std::size_t s, const std::vector<std::uint8_t>& reached) {
  const tinygltf::Skin& ts = model_.skins[s];
  const std::string where = indexed("skins", s);
  const std::size_t n = model_.nodes.size();
  Skin out;
  out.name = ts.name.empty() ? where : ts.name;
  if (ts.joints.empty()) return ctx_.fail(where + ".joints", "is empty (a skin needs at least one joint)");
  // The joint list and one inverse bind matrix per joint, before either is allocated.
  if (Status charged =
          ctx_.charge(ts.joints.size() * (sizeof(int) + sizeof(glm::mat4)), where,
                      "the joints and inverse bind matrices of " + std::to_string(ts.joints.size()) + " joints");
      !charged) {
    return fail(std::move(charged.error()));
  }
  std::size_t outside = 0;
  for (std::size_t k = 0; k < ts.joints.size(); ++k) {
    const int j = ts.joints[k];
    if (j < 0 || static_cast<std::size_t>(j) >= n) {
      return ctx_.fail(where + ".joints[" + std::to_string(k) + "]",
                       "node " + std::to_string(j) + " does not exist (" + std::to_string(n) + " nodes)");
    }
    if (!reached[static_cast<std::size_t>(j)]) ++outside;
    out.joints.push_back(j);
  }
  if (outside > 0) {
    ctx_.warn(where, std::to_string(outside) + " of " + std::to_string(ts.joints.size()) +
                         " joints are not in the drawn scene; they keep the identity as their world matrix");
  }
  if (ts.skeleton >= 0 && static_cast<std::size_t>(ts.skeleton) >= n) {
    return ctx_.fail(where + ".skeleton",
                     "node " + std::to_string(ts.skeleton) + " does not exist (" + std::to_string(n) + " nodes)");
  }
  out.skeleton = ts.skeleton;
  out.inverse_bind.assign(out.joints.size(), glm::mat4(1.0f));
  if (ts.inverseBindMatrices < 0) return out;
  const std::string user = where + ".inverseBindMatrices";
  const Result<std::vector<float>> read = read_floats(ts.inverseBindMatrices, AccessorUse::InverseBind, user, 0, 16);
  if (!read) return fail(read.error());
  const std::vector<float>& m = *read;
  if (m.size() / 16 < out.joints.size()) {
    return ctx_.fail(user, "has " + std::to_string(m.size() / 16) + " matrices for " +
                               std::to_string(out.joints.size()) + " joints");
  }
  for (std::size_t k = 0; k < out.joints.size(); ++k) {
    for (int c = 0; c < 16; ++c) out.inverse_bind[k][c / 4][c % 4] = m[16 * k + static_cast<std::size_t>(c)];
    if (!finite(glm::dmat4(out.inverse_bind[k]))) {
      return ctx_.fail(user, "matrix " + std::to_string(k) + " is not finite");
    }
  }
  return out;
}

// Every joint index a skinned draw uses with a non-zero weight is below its skin's joint count.
Status Converter::check_draw_joints(DrawInstance& d) {
  const Primitive& p = scene_.primitives[static_cast<std::size_t>(d.primitive)];
  const std::size_t count = scene_.skins[static_cast<std::size_t>(d.skin)].joints.size();
  const std::string where = indexed("nodes", static_cast<std::size_t>(d.node));
  if (p.joints0.empty()) {
    ctx_.warn(where, "has a skin but " + p.name + " has no JOINTS_0/WEIGHTS_0; drawn unskinned at the origin");
    d.skin = -1;
    return {};
  }
  for (int set = 0; set < 2; ++set) {
    const std::vector<glm::u16vec4>& joints = set == 0 ? p.joints0 : p.joints1;
    for (std::size_t v = 0; v < joints.size(); ++v) {
      for (int c = 0; c < 4; ++c) {
        if (joints[v][c] < count) continue;
        return ctx_.fail(where, p.name + " JOINTS_" + std::to_string(set) + " element " + std::to_string(v) +
                                    " uses joint " + std::to_string(joints[v][c]) + " but skins[" +
                                    std::to_string(d.skin) + "] has " + std::to_string(count) + " joints");
      }
    }
  }
  return {};
}

Status Converter::skins() {
  std::vector<std::uint8_t> reached(model_.nodes.size(), 0);
  for (std::size_t i = 0; i < reached.size(); ++i) reached[i] = visited_[i];
  for (std::size_t s = 0; s < model_.skins.size(); ++s) {
    Result<Skin> out = skin(s, reached);
    if (!out) return fail(std::move(out.error()));
    scene_.skins.push_back(std::move(*out));
  }
  for (DrawInstance& d : scene_.draws) {
    if (d.skin < 0) continue;
    if (Status checked = check_draw_joints(d); !checked) return checked;
  }
  return {};
}

// The skin and morph weights of a draw of node `i` (called by visit for each primitive).
Status Converter::deform_draw(std::size_t i, const Mesh& mesh, DrawInstance& d) {
  const tinygltf::Node& node = model_.nodes[i];
  const std::string where = indexed("nodes", i);
  if (node.skin >= 0) {
    if (static_cast<std::size_t>(node.skin) >= model_.skins.size()) {
      return ctx_.fail(where + ".skin", "skin " + std::to_string(node.skin) + " does not exist (" +
                                            std::to_string(model_.skins.size()) + " skins)");
    }
    d.skin = node.skin;
    d.world = glm::mat4(1.0f);  // the spec: a skinned mesh node's own transform is ignored
    d.flips_winding = false;
  }
  if (mesh.weights.empty()) return {};
  // Each draw's weights are kept three times: here, in the renderer's copy of the draw, and per node in a pose.
  if (Status charged = ctx_.charge(3 * mesh.weights.size() * sizeof(float), where,
                                   "the weights of " + std::to_string(mesh.weights.size()) + " morph targets");
      !charged) {
    return charged;
  }
  d.weights = fitted_weights(node.weights, mesh.weights.size(), where + ".weights", mesh.weights);
  return {};
}

}  // namespace flythrough::detail
