#include "scene/convert.h"

#include "scene/accessor.h"
#include "scene/draco.h"
#include "scene/geometry.h"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

namespace flythrough::detail {
namespace {

const std::set<std::string>& supported_extensions() {
  static const std::set<std::string> names = {
      "KHR_draco_mesh_compression",      "KHR_mesh_quantization", "KHR_texture_transform",
      "KHR_materials_emissive_strength", "KHR_lights_punctual",   "KHR_materials_unlit",
  };
  return names;
}

const tinygltf::Value* member(const tinygltf::Value& v, const char* key) {
  if (!v.IsObject() || !v.Has(key)) return nullptr;
  return &v.Get(key);
}

std::optional<double> number(const tinygltf::Value* v) {
  if (v == nullptr || !v->IsNumber()) return std::nullopt;
  return v->GetNumberAsDouble();
}

// A JSON integer that fits in int (tinygltf's own cast would overflow on huge values).
std::optional<int> integer(const tinygltf::Value* v) {
  const std::optional<double> d = number(v);
  if (!d || std::floor(*d) != *d || *d < std::numeric_limits<int>::min() ||
      *d > std::numeric_limits<int>::max()) {
    return std::nullopt;
  }
  return static_cast<int>(*d);
}

bool finite(const glm::dmat4& m) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      if (!std::isfinite(m[c][r])) return false;
  return true;
}

glm::vec3 unit_or(const glm::dvec3& v, const glm::vec3& fallback) {
  const double len = glm::length(v);
  return len > 0 && std::isfinite(len) ? glm::vec3(v / len) : fallback;
}

Wrap to_wrap(int v, bool& ok) {
  ok = true;
  switch (v) {
    case 10497: return Wrap::Repeat;
    case 33071: return Wrap::ClampToEdge;
    case 33648: return Wrap::MirroredRepeat;
    default: ok = false; return Wrap::Repeat;
  }
}

std::optional<Filter> to_filter(int v, bool min_filter) {
  switch (v) {
    case 9728: return Filter::Nearest;
    case 9729: return Filter::Linear;
    case 9984: if (min_filter) return Filter::NearestMipmapNearest; break;
    case 9985: if (min_filter) return Filter::LinearMipmapNearest; break;
    case 9986: if (min_filter) return Filter::NearestMipmapLinear; break;
    case 9987: if (min_filter) return Filter::LinearMipmapLinear; break;
    default: break;
  }
  return std::nullopt;
}

class Converter {
 public:
  Converter(LoadContext& ctx, tinygltf::Model& model, const std::vector<bool>& image_warned, Scene& scene)
      : ctx_(ctx), model_(model), image_warned_(image_warned), scene_(scene) {}

  bool run() {
    return extensions() && images() && textures() && materials() && hierarchy() && finish();
  }

 private:
  // ---- extensions -------------------------------------------------------------------------------
  bool extensions() {
    scene_.stats.extensions_used = model_.extensionsUsed;
    scene_.stats.extensions_required = model_.extensionsRequired;
    for (const std::string& e : model_.extensionsRequired) {
      if (!supported_extensions().count(e)) {
        return ctx_.fail("extensionsRequired", "extension '" + e + "' is required but not supported");
      }
    }
    std::string ignored;
    for (const std::string& e : model_.extensionsUsed) {
      if (!supported_extensions().count(e)) ignored += (ignored.empty() ? "" : ", ") + e;
    }
    if (!ignored.empty()) ctx_.warn("extensionsUsed", "not supported, ignored: " + ignored);
    return true;
  }

  // ---- images, samplers, textures -----------------------------------------------------------------
  bool images() {
    scene_.images.reserve(model_.images.size());
    for (std::size_t i = 0; i < model_.images.size(); ++i) {
      tinygltf::Image& im = model_.images[i];
      std::string name = im.name;
      if (name.empty() && !im.uri.empty() && im.uri.rfind("data:", 0) != 0) name = im.uri;
      if (name.empty()) name = indexed("images", i);
      const std::size_t expected =
          im.width > 0 && im.height > 0 ? std::size_t(im.width) * std::size_t(im.height) * 4 : 0;
      if (expected != 0 && im.image.size() == expected && im.component == 4 && im.bits == 8) {
        SceneImage out;
        out.name = std::move(name);
        out.width = im.width;
        out.height = im.height;
        out.rgba8 = std::move(im.image);
        scene_.images.push_back(std::move(out));
      } else {
        if (i >= image_warned_.size() || !image_warned_[i]) {
          ctx_.warn(indexed("images", i), "'" + name + "' has no decodable pixel data; using the fallback checker");
        }
        scene_.images.push_back(fallback_image(std::move(name)));
      }
    }
    return true;
  }

  int shared_fallback_image() {
    if (fallback_index_ < 0) {
      fallback_index_ = static_cast<int>(scene_.images.size());
      scene_.images.push_back(fallback_image("fallback"));
    }
    return fallback_index_;
  }

  bool sampler(int index, const std::string& user, Sampler& out) {
    if (index < 0) return true;
    if (static_cast<std::size_t>(index) >= model_.samplers.size()) {
      return ctx_.fail(user, "sampler " + std::to_string(index) + " does not exist (" +
                                 std::to_string(model_.samplers.size()) + " samplers)");
    }
    const tinygltf::Sampler& s = model_.samplers[static_cast<std::size_t>(index)];
    const std::string where = indexed("samplers", static_cast<std::size_t>(index));
    bool ok = true;
    out.wrap_s = to_wrap(s.wrapS, ok);
    if (!ok) ctx_.warn(where, "wrapS " + std::to_string(s.wrapS) + " is not a wrap mode; using REPEAT");
    out.wrap_t = to_wrap(s.wrapT, ok);
    if (!ok) ctx_.warn(where, "wrapT " + std::to_string(s.wrapT) + " is not a wrap mode; using REPEAT");
    if (s.minFilter != -1) {
      if (auto f = to_filter(s.minFilter, true)) out.min_filter = *f;
      else ctx_.warn(where, "minFilter " + std::to_string(s.minFilter) + " is not a filter; using the default");
    }
    if (s.magFilter != -1) {
      if (auto f = to_filter(s.magFilter, false)) out.mag_filter = *f;
      else ctx_.warn(where, "magFilter " + std::to_string(s.magFilter) + " is not a filter; using the default");
    }
    return true;
  }

  bool textures() {
    scene_.textures.reserve(model_.textures.size());
    for (std::size_t i = 0; i < model_.textures.size(); ++i) {
      const tinygltf::Texture& t = model_.textures[i];
      const std::string where = indexed("textures", i);
      Texture out;
      out.name = t.name.empty() ? where : t.name;
      if (t.source < 0) {
        std::string exts;
        for (const auto& [k, v] : t.extensions) exts += (exts.empty() ? "" : ", ") + k;
        ctx_.warn(where, "has no image in a supported format" + (exts.empty() ? std::string() : " (only " + exts + ")") +
                             "; using the fallback checker");
        out.image = shared_fallback_image();
      } else if (static_cast<std::size_t>(t.source) >= model_.images.size()) {
        return ctx_.fail(where, "source " + std::to_string(t.source) + " does not exist (" +
                                    std::to_string(model_.images.size()) + " images)");
      } else {
        out.image = t.source;
      }
      if (!sampler(t.sampler, where, out.sampler)) return false;
      scene_.textures.push_back(std::move(out));
    }
    return true;
  }

  // ---- materials ---------------------------------------------------------------------------------
  template <typename Info>
  bool slot(const Info& info, const std::string& where, TextureSlot& out) {
    if (info.index < 0) return true;
    if (static_cast<std::size_t>(info.index) >= model_.textures.size()) {
      return ctx_.fail(where, "texture " + std::to_string(info.index) + " does not exist (" +
                                  std::to_string(model_.textures.size()) + " textures)");
    }
    out.texture = info.index;
    out.texcoord = info.texCoord;
    const auto it = info.extensions.find("KHR_texture_transform");
    if (it != info.extensions.end()) {
      const tinygltf::Value& x = it->second;
      const std::string xwhere = where + ".extensions.KHR_texture_transform";
      TextureTransform tt;
      auto vec2 = [&](const char* key, glm::vec2& dst) {
        const tinygltf::Value* v = member(x, key);
        if (v == nullptr) return;
        if (v->IsArray() && v->ArrayLen() == 2 && v->Get(0).IsNumber() && v->Get(1).IsNumber()) {
          dst = glm::vec2(v->Get(0).GetNumberAsDouble(), v->Get(1).GetNumberAsDouble());
        } else {
          ctx_.warn(xwhere, std::string(key) + " must be two numbers; ignored");
        }
      };
      vec2("offset", tt.offset);
      vec2("scale", tt.scale);
      if (const tinygltf::Value* r = member(x, "rotation")) {
        if (auto d = number(r)) tt.rotation = static_cast<float>(*d);
        else ctx_.warn(xwhere, "rotation must be a number; ignored");
      }
      if (const tinygltf::Value* tc = member(x, "texCoord")) {
        if (auto n = integer(tc)) out.texcoord = *n;
        else ctx_.warn(xwhere, "texCoord must be an integer; ignored");
      }
      out.transform = tt;
    }
    if (out.texcoord != 0 && out.texcoord != 1) {
      ctx_.warn(where, "uses TEXCOORD_" + std::to_string(out.texcoord) + "; only sets 0 and 1 are supported, texture ignored");
      out = TextureSlot{};
    }
    return true;
  }

  bool factors(const std::vector<double>& v, std::size_t n, const std::string& where, float* dst) {
    if (v.empty()) return true;  // default
    if (v.size() != n) {
      return ctx_.fail(where, "has " + std::to_string(v.size()) + " values, expected " + std::to_string(n));
    }
    for (std::size_t i = 0; i < n; ++i) dst[i] = static_cast<float>(v[i]);
    return true;
  }

  bool materials() {
    scene_.materials.reserve(model_.materials.size() + 1);
    for (std::size_t i = 0; i < model_.materials.size(); ++i) {
      const tinygltf::Material& m = model_.materials[i];
      const std::string where = indexed("materials", i);
      const std::string pbr = where + ".pbrMetallicRoughness";
      Material out;
      out.name = m.name.empty() ? where : m.name;
      if (!factors(m.pbrMetallicRoughness.baseColorFactor, 4, pbr + ".baseColorFactor", &out.base_color_factor.x) ||
          !factors(m.emissiveFactor, 3, where + ".emissiveFactor", &out.emissive_factor.x)) {
        return false;
      }
      out.metallic_factor = static_cast<float>(m.pbrMetallicRoughness.metallicFactor);
      out.roughness_factor = static_cast<float>(m.pbrMetallicRoughness.roughnessFactor);
      out.normal_scale = static_cast<float>(m.normalTexture.scale);
      out.occlusion_strength = static_cast<float>(m.occlusionTexture.strength);
      out.alpha_cutoff = static_cast<float>(m.alphaCutoff);
      out.double_sided = m.doubleSided;
      if (m.alphaMode == "OPAQUE") out.alpha_mode = AlphaMode::Opaque;
      else if (m.alphaMode == "MASK") out.alpha_mode = AlphaMode::Mask;
      else if (m.alphaMode == "BLEND") out.alpha_mode = AlphaMode::Blend;
      else ctx_.warn(where, "alphaMode '" + m.alphaMode + "' is not OPAQUE, MASK or BLEND; using OPAQUE");
      if (!slot(m.pbrMetallicRoughness.baseColorTexture, pbr + ".baseColorTexture", out.base_color_texture) ||
          !slot(m.pbrMetallicRoughness.metallicRoughnessTexture, pbr + ".metallicRoughnessTexture",
                out.metallic_roughness_texture) ||
          !slot(m.normalTexture, where + ".normalTexture", out.normal_texture) ||
          !slot(m.occlusionTexture, where + ".occlusionTexture", out.occlusion_texture) ||
          !slot(m.emissiveTexture, where + ".emissiveTexture", out.emissive_texture)) {
        return false;
      }
      const auto es = m.extensions.find("KHR_materials_emissive_strength");
      if (es != m.extensions.end()) {
        const std::optional<double> s = number(member(es->second, "emissiveStrength"));
        if (s && *s >= 0) out.emissive_strength = static_cast<float>(*s);
        else if (member(es->second, "emissiveStrength") != nullptr)
          ctx_.warn(where, "KHR_materials_emissive_strength.emissiveStrength must be a number >= 0; ignored");
      }
      out.unlit = m.extensions.count("KHR_materials_unlit") != 0;
      scene_.materials.push_back(std::move(out));
    }
    return true;
  }

  int default_material() {
    if (default_material_ < 0) {
      default_material_ = static_cast<int>(scene_.materials.size());
      Material m;
      m.name = "default";
      m.is_default = true;
      scene_.materials.push_back(std::move(m));
    }
    return default_material_;
  }

  // ---- node hierarchy ----------------------------------------------------------------------------
  bool local_matrix(std::size_t i, glm::dmat4& out) {
    const tinygltf::Node& n = model_.nodes[i];
    const std::string where = indexed("nodes", i);
    if (!n.matrix.empty()) {
      if (n.matrix.size() != 16) {
        return ctx_.fail(where, "matrix has " + std::to_string(n.matrix.size()) + " values, expected 16");
      }
      out = glm::make_mat4(n.matrix.data());  // glTF stores column-major, as glm does
      return true;
    }
    glm::dvec3 t(0), s(1);
    glm::dquat q(1, 0, 0, 0);
    if (!n.translation.empty()) {
      if (n.translation.size() != 3) return ctx_.fail(where, "translation must have 3 values");
      t = glm::dvec3(n.translation[0], n.translation[1], n.translation[2]);
    }
    if (!n.rotation.empty()) {
      if (n.rotation.size() != 4) return ctx_.fail(where, "rotation must have 4 values (x, y, z, w)");
      q = glm::dquat(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]);
      const double len = glm::length(q);
      if (!(len > 0) || !std::isfinite(len)) {
        ctx_.warn(where, "rotation quaternion has zero length; using identity");
        q = glm::dquat(1, 0, 0, 0);
      } else {
        q = q / len;  // glTF requires unit quaternions; exporters round
      }
    }
    if (!n.scale.empty()) {
      if (n.scale.size() != 3) return ctx_.fail(where, "scale must have 3 values");
      s = glm::dvec3(n.scale[0], n.scale[1], n.scale[2]);
    }
    out = glm::translate(glm::dmat4(1.0), t) * glm::mat4_cast(q) * glm::scale(glm::dmat4(1.0), s);
    return true;
  }

  bool hierarchy() {
    const std::size_t n = model_.nodes.size();
    std::vector<int> parent(n, -1);
    for (std::size_t i = 0; i < n; ++i) {
      const std::vector<int>& children = model_.nodes[i].children;
      for (std::size_t k = 0; k < children.size(); ++k) {
        const int c = children[k];
        const std::string where = indexed("nodes", i) + ".children[" + std::to_string(k) + "]";
        if (c < 0 || static_cast<std::size_t>(c) >= n) {
          return ctx_.fail(where, "node " + std::to_string(c) + " does not exist (" + std::to_string(n) + " nodes)");
        }
        if (static_cast<std::size_t>(c) == i) {
          return ctx_.fail(where, "cycle in the node hierarchy: node " + std::to_string(c) + " is its own child");
        }
        if (parent[static_cast<std::size_t>(c)] >= 0) {
          return ctx_.fail(where, "nodes[" + std::to_string(c) + "] already has parent nodes[" +
                                      std::to_string(parent[static_cast<std::size_t>(c)]) +
                                      "]; a glTF node has at most one parent");
        }
        parent[static_cast<std::size_t>(c)] = static_cast<int>(i);
      }
    }
    // With single parents, a cycle is a parent chain that never reaches a root. Walk each chain
    // once (iteratively), marking nodes known to reach a root.
    std::vector<std::uint8_t> state(n, 0);  // 0 unknown, 1 on the current walk, 2 reaches a root
    std::vector<std::size_t> walk;
    for (std::size_t i = 0; i < n; ++i) {
      walk.clear();
      int j = static_cast<int>(i);
      while (j >= 0 && state[static_cast<std::size_t>(j)] == 0) {
        state[static_cast<std::size_t>(j)] = 1;
        walk.push_back(static_cast<std::size_t>(j));
        j = parent[static_cast<std::size_t>(j)];
      }
      if (j >= 0 && state[static_cast<std::size_t>(j)] == 1) {
        std::string chain = "nodes[" + std::to_string(j) + "]";
        int k = parent[static_cast<std::size_t>(j)];
        for (int shown = 0; k != j && shown < 8; ++shown, k = parent[static_cast<std::size_t>(k)]) {
          chain += " <- nodes[" + std::to_string(k) + "]";
        }
        chain += k == j ? " <- nodes[" + std::to_string(j) + "]" : " <- ...";
        return ctx_.fail(indexed("nodes", static_cast<std::size_t>(j)), "cycle in the node hierarchy (child <- parent): " + chain);
      }
      for (std::size_t w : walk) state[w] = 2;
    }

    // Which roots to draw.
    std::vector<int> roots;
    const int scene_count = static_cast<int>(model_.scenes.size());
    scene_.scene_count = scene_count;
    const int requested = ctx_.options.scene_index;
    if (model_.defaultScene >= scene_count || model_.defaultScene < -1) {
      return ctx_.fail("scene", "default scene " + std::to_string(model_.defaultScene) + " does not exist (" +
                                    std::to_string(scene_count) + " scenes)");
    }
    if (requested >= 0 && requested >= scene_count) {
      return ctx_.fail("scenes", "scene " + std::to_string(requested) + " was requested but the file has " +
                                     std::to_string(scene_count) + " scene" + (scene_count == 1 ? "" : "s"));
    }
    if (scene_count == 0) {
      scene_.scene_index = -1;
      for (std::size_t i = 0; i < n; ++i)
        if (parent[i] < 0) roots.push_back(static_cast<int>(i));
      if (n > 0) ctx_.warn("scenes", "the file has no scenes; drawing every root node");
    } else {
      const int s = requested >= 0 ? requested : std::max(model_.defaultScene, 0);
      scene_.scene_index = s;
      const std::vector<int>& nodes = model_.scenes[static_cast<std::size_t>(s)].nodes;
      for (std::size_t k = 0; k < nodes.size(); ++k) {
        const int r = nodes[k];
        const std::string where = indexed("scenes", static_cast<std::size_t>(s)) + ".nodes[" + std::to_string(k) + "]";
        if (r < 0 || static_cast<std::size_t>(r) >= n) {
          return ctx_.fail(where, "node " + std::to_string(r) + " does not exist (" + std::to_string(n) + " nodes)");
        }
        if (parent[static_cast<std::size_t>(r)] >= 0) {
          return ctx_.fail(where, "nodes[" + std::to_string(r) + "] is a child of nodes[" +
                                      std::to_string(parent[static_cast<std::size_t>(r)]) + "], not a root");
        }
        roots.push_back(r);
      }
    }

    // Depth-first, iteratively (hierarchies may be arbitrarily deep): world = parent world * local.
    mesh_map_.assign(model_.meshes.size(), kNotConverted);
    std::vector<glm::dmat4> world(n);
    std::vector<std::uint8_t> reached(n, 0);
    std::vector<int> stack(roots.rbegin(), roots.rend());
    for (int r : roots) {
      if (reached[static_cast<std::size_t>(r)]) {
        return ctx_.fail(indexed("scenes", static_cast<std::size_t>(std::max(scene_.scene_index, 0))),
                         "lists nodes[" + std::to_string(r) + "] more than once");
      }
      reached[static_cast<std::size_t>(r)] = 1;
      if (!local_matrix(static_cast<std::size_t>(r), world[static_cast<std::size_t>(r)])) return false;
    }
    while (!stack.empty()) {
      const std::size_t i = static_cast<std::size_t>(stack.back());
      stack.pop_back();
      ++scene_.stats.nodes;
      if (!finite(world[i])) return ctx_.fail(indexed("nodes", i), "world transform is not finite");
      if (!visit(i, world[i])) return false;
      const std::vector<int>& children = model_.nodes[i].children;
      for (auto it = children.rbegin(); it != children.rend(); ++it) {
        const std::size_t c = static_cast<std::size_t>(*it);
        reached[c] = 1;
        glm::dmat4 local;
        if (!local_matrix(c, local)) return false;
        world[c] = world[i] * local;
        stack.push_back(*it);
      }
    }
    return true;
  }

  bool visit(std::size_t i, const glm::dmat4& world) {
    const tinygltf::Node& node = model_.nodes[i];
    const std::string where = indexed("nodes", i);
    if (node.mesh >= 0) {
      if (static_cast<std::size_t>(node.mesh) >= model_.meshes.size()) {
        return ctx_.fail(where + ".mesh", "mesh " + std::to_string(node.mesh) + " does not exist (" +
                                              std::to_string(model_.meshes.size()) + " meshes)");
      }
      int mesh = -1;
      if (!convert_mesh(static_cast<std::size_t>(node.mesh), mesh)) return false;
      const bool flips = glm::determinant(world) < 0;
      for (int p : scene_.meshes[static_cast<std::size_t>(mesh)].primitives) {
        DrawInstance d;
        d.primitive = p;
        d.node = static_cast<int>(i);
        d.world = glm::mat4(world);
        d.flips_winding = flips;
        scene_.draws.push_back(d);
      }
      if (node.skin >= 0 && !warned_skin_) {
        warned_skin_ = true;
        ctx_.warn(where, "skins are not supported; skinned meshes are drawn in their bind pose");
      }
    }
    if (node.camera >= 0 && !camera(i, world)) return false;
    const auto lp = node.extensions.find("KHR_lights_punctual");
    if (lp != node.extensions.end() && !light(i, lp->second, world)) return false;
    return true;
  }

  bool camera(std::size_t i, const glm::dmat4& world) {
    const tinygltf::Node& node = model_.nodes[i];
    const std::string where = indexed("nodes", i) + ".camera";
    if (static_cast<std::size_t>(node.camera) >= model_.cameras.size()) {
      return ctx_.fail(where, "camera " + std::to_string(node.camera) + " does not exist (" +
                                  std::to_string(model_.cameras.size()) + " cameras)");
    }
    const tinygltf::Camera& c = model_.cameras[static_cast<std::size_t>(node.camera)];
    SceneCamera out;
    out.name = c.name.empty() ? indexed("cameras", static_cast<std::size_t>(node.camera)) : c.name;
    if (c.type == "perspective") {
      out.type = SceneCamera::Type::Perspective;
      out.yfov = static_cast<float>(c.perspective.yfov);
      out.aspect_ratio = static_cast<float>(c.perspective.aspectRatio);
      out.znear = static_cast<float>(c.perspective.znear);
      out.zfar = static_cast<float>(c.perspective.zfar);
    } else if (c.type == "orthographic") {
      out.type = SceneCamera::Type::Orthographic;
      out.xmag = static_cast<float>(c.orthographic.xmag);
      out.ymag = static_cast<float>(c.orthographic.ymag);
      out.znear = static_cast<float>(c.orthographic.znear);
      out.zfar = static_cast<float>(c.orthographic.zfar);
    } else {
      ctx_.warn(indexed("cameras", static_cast<std::size_t>(node.camera)), "type '" + c.type + "' is not supported; camera ignored");
      return true;
    }
    out.world = glm::mat4(world);
    out.position = glm::vec3(world[3]);
    const glm::dmat3 basis(world);
    out.forward = unit_or(basis * glm::dvec3(0, 0, -1), glm::vec3(0, 0, -1));
    const glm::dvec3 up = basis * glm::dvec3(0, 1, 0);
    out.up = unit_or(up - glm::dvec3(out.forward) * glm::dot(up, glm::dvec3(out.forward)), glm::vec3(0, 1, 0));
    scene_.cameras.push_back(std::move(out));
    return true;
  }

  bool light(std::size_t i, const tinygltf::Value& ext, const glm::dmat4& world) {
    const std::string where = indexed("nodes", i) + ".extensions.KHR_lights_punctual";
    const std::optional<int> index = integer(member(ext, "light"));
    if (!index) return ctx_.fail(where, "light must be an integer index");
    if (*index < 0 || static_cast<std::size_t>(*index) >= model_.lights.size()) {
      return ctx_.fail(where, "light " + std::to_string(*index) + " does not exist (" +
                                  std::to_string(model_.lights.size()) + " lights)");
    }
    const tinygltf::Light& l = model_.lights[static_cast<std::size_t>(*index)];
    const std::string lwhere = "extensions.KHR_lights_punctual.lights[" + std::to_string(*index) + "]";
    Light out;
    out.name = l.name.empty() ? lwhere : l.name;
    out.node = static_cast<int>(i);
    if (l.type == "point") out.type = Light::Type::Point;
    else if (l.type == "spot") out.type = Light::Type::Spot;
    else if (l.type == "directional") out.type = Light::Type::Directional;
    else {
      ctx_.warn(lwhere, "type '" + l.type + "' is not point, spot or directional; light ignored");
      return true;
    }
    if (l.color.size() == 3) out.color = glm::vec3(l.color[0], l.color[1], l.color[2]);
    else if (!l.color.empty()) ctx_.warn(lwhere, "color must have 3 values; using white");
    out.intensity = static_cast<float>(l.intensity);
    out.range = l.range > 0 ? static_cast<float>(l.range) : 0.0f;
    out.inner_cone_angle = static_cast<float>(l.spot.innerConeAngle);
    out.outer_cone_angle = static_cast<float>(l.spot.outerConeAngle);
    out.position = glm::vec3(world[3]);
    out.direction = unit_or(glm::dmat3(world) * glm::dvec3(0, 0, -1), glm::vec3(0, 0, -1));
    scene_.lights.push_back(std::move(out));
    return true;
  }

  // ---- meshes ------------------------------------------------------------------------------------
  static constexpr int kNotConverted = -2;

  bool convert_mesh(std::size_t m, int& out) {
    if (mesh_map_[m] != kNotConverted) {
      out = mesh_map_[m];
      return true;
    }
    const tinygltf::Mesh& tm = model_.meshes[m];
    Mesh mesh;
    mesh.name = tm.name.empty() ? indexed("meshes", m) : tm.name;
    bool morphs = false;
    for (std::size_t p = 0; p < tm.primitives.size(); ++p) {
      int index = -1;
      if (!convert_primitive(m, p, mesh.name, index)) return false;
      if (index >= 0) {
        scene_.primitives[static_cast<std::size_t>(index)].mesh = static_cast<int>(scene_.meshes.size());
        mesh.primitives.push_back(index);
      }
      morphs = morphs || !tm.primitives[p].targets.empty();
    }
    if (morphs && std::any_of(tm.weights.begin(), tm.weights.end(), [](double w) { return w != 0; })) {
      ctx_.warn(indexed("meshes", m), "morph targets are not supported; drawn without their default weights");
    }
    out = static_cast<int>(scene_.meshes.size());
    mesh_map_[m] = out;
    scene_.meshes.push_back(std::move(mesh));
    return true;
  }

  template <int N>
  bool read_attribute(const tinygltf::Primitive& tp, const char* name, AccessorUse use, std::size_t vertex_count,
                      const std::string& where, std::vector<glm::vec<N, float>>& out,
                      const DracoGeometry* draco) {
    if (draco != nullptr) {
      const auto it = draco->attributes.find(name);
      if (it != draco->attributes.end()) {
        const DracoAttribute& a = it->second;
        out.assign(draco->vertex_count, glm::vec<N, float>(1.0f));  // alpha 1 for vec3 colors
        const int comps = std::min(a.components, N);
        for (std::size_t v = 0; v < draco->vertex_count; ++v)
          for (int c = 0; c < comps; ++c)
            out[v][c] = a.values[v * static_cast<std::size_t>(a.components) + static_cast<std::size_t>(c)];
        return true;
      }
    }
    const auto it = tp.attributes.find(name);
    if (it == tp.attributes.end()) return true;
    const std::string user = where + ".attributes." + name;
    AccessorInfo info;
    if (!check_accessor(ctx_, model_, it->second, use, user, info)) return false;
    if (info.count != vertex_count) {
      return ctx_.fail(user, std::string(name) + " has " + std::to_string(info.count) +
                                 " elements but POSITION has " + std::to_string(vertex_count));
    }
    if (!ctx_.charge(vertex_count * sizeof(glm::vec<N, float>), user, "decoded attribute")) return false;
    out.assign(vertex_count, glm::vec<N, float>(1.0f));
    decode_floats(model_, info, &out[0][0], N);
    return true;
  }

  bool convert_primitive(std::size_t m, std::size_t p, const std::string& mesh_name, int& out_index) {
    const tinygltf::Primitive& tp = model_.meshes[m].primitives[p];
    const std::string where = indexed("meshes", m) + ".primitives[" + std::to_string(p) + "]";
    out_index = -1;
    Topology topology = Topology::Triangles;
    switch (tp.mode) {
      case TINYGLTF_MODE_TRIANGLES: topology = Topology::Triangles; break;
      case TINYGLTF_MODE_TRIANGLE_STRIP: topology = Topology::Strip; break;
      case TINYGLTF_MODE_TRIANGLE_FAN: topology = Topology::Fan; break;
      case TINYGLTF_MODE_POINTS:
      case TINYGLTF_MODE_LINE:
      case TINYGLTF_MODE_LINE_LOOP:
      case TINYGLTF_MODE_LINE_STRIP:
        ctx_.warn(where, std::string(tp.mode == TINYGLTF_MODE_POINTS ? "points" : "lines") +
                             " primitive skipped (only triangles are drawn)");
        ++scene_.stats.skipped_primitives;
        return true;
      default:
        return ctx_.fail(where, "mode " + std::to_string(tp.mode) + " is not a glTF primitive mode (0..6)");
    }
    Primitive prim;
    prim.name = mesh_name + "#" + std::to_string(p);
    if (tp.material >= 0) {
      if (static_cast<std::size_t>(tp.material) >= model_.materials.size()) {
        return ctx_.fail(where + ".material", "material " + std::to_string(tp.material) + " does not exist (" +
                                                  std::to_string(model_.materials.size()) + " materials)");
      }
      prim.material = tp.material;
    } else {
      prim.material = default_material();
    }

    std::optional<DracoGeometry> draco;
    std::vector<std::uint32_t> raw;  // index stream in the primitive's topology
    std::size_t vertex_count = 0;
    const auto dext = tp.extensions.find("KHR_draco_mesh_compression");
    if (dext != tp.extensions.end()) {
      draco.emplace();
      if (!decode_draco(ctx_, model_, tp, dext->second, where, *draco)) return false;
      if (!draco->attributes.count("POSITION")) {
        return ctx_.fail(where + ".extensions.KHR_draco_mesh_compression", "has no POSITION attribute");
      }
      vertex_count = draco->vertex_count;
      raw = std::move(draco->indices);
    } else {
      const auto pos = tp.attributes.find("POSITION");
      if (pos == tp.attributes.end()) {
        ctx_.warn(where, "has no POSITION attribute; skipped");
        ++scene_.stats.skipped_primitives;
        return true;
      }
      AccessorInfo info;
      if (!check_accessor(ctx_, model_, pos->second, AccessorUse::Position, where + ".attributes.POSITION", info)) {
        return false;
      }
      vertex_count = info.count;
    }
    if (vertex_count > std::numeric_limits<std::uint32_t>::max()) {
      return ctx_.fail(where, std::to_string(vertex_count) + " vertices exceed the 32-bit index range");
    }
    const DracoGeometry* dg = draco ? &*draco : nullptr;
    if (!read_attribute(tp, "POSITION", AccessorUse::Position, vertex_count, where, prim.positions, dg) ||
        !read_attribute(tp, "NORMAL", AccessorUse::Normal, vertex_count, where, prim.normals, dg) ||
        !read_attribute(tp, "TANGENT", AccessorUse::Tangent, vertex_count, where, prim.tangents, dg) ||
        !read_attribute(tp, "TEXCOORD_0", AccessorUse::Texcoord, vertex_count, where, prim.texcoords0, dg) ||
        !read_attribute(tp, "TEXCOORD_1", AccessorUse::Texcoord, vertex_count, where, prim.texcoords1, dg) ||
        !read_attribute(tp, "COLOR_0", AccessorUse::Color, vertex_count, where, prim.colors0, dg)) {
      return false;
    }
    for (const glm::vec3& v : prim.positions) {
      if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z)) {
        return ctx_.fail(where + ".attributes.POSITION", "contains a non-finite value");
      }
    }

    std::string index_source = "implicit indices";
    if (!draco) {
      if (tp.indices >= 0) {
        AccessorInfo info;
        if (!check_accessor(ctx_, model_, tp.indices, AccessorUse::Indices, where + ".indices", info)) return false;
        if (!ctx_.charge(info.count * 4, where + ".indices", "decoded indices")) return false;
        raw.resize(info.count);
        decode_indices(model_, info, raw.data());
        index_source = "indices (accessors[" + std::to_string(tp.indices) + "])";
      } else {
        if (!ctx_.charge(vertex_count * 4, where, "implicit indices")) return false;
        raw.resize(vertex_count);
        for (std::size_t i = 0; i < vertex_count; ++i) raw[i] = static_cast<std::uint32_t>(i);
      }
    } else {
      index_source = "Draco faces";
    }
    for (std::size_t k = 0; k < raw.size(); ++k) {
      if (raw[k] >= vertex_count) {
        return ctx_.fail(where, index_source + " element " + std::to_string(k) + " is " + std::to_string(raw[k]) +
                                    ", not below the vertex count " + std::to_string(vertex_count));
      }
    }
    if (topology == Topology::Triangles) {
      if (raw.size() % 3 != 0) {
        return ctx_.fail(where, "TRIANGLES with " + std::to_string(raw.size()) + " indices (not a multiple of 3)");
      }
      prim.indices = std::move(raw);
    } else {
      if (!ctx_.charge(raw.size() * 12, where, "triangle list")) return false;
      prim.indices = triangle_list(topology, raw);
    }
    if (prim.indices.empty()) {
      ctx_.warn(where, "has no triangles; skipped");
      ++scene_.stats.skipped_primitives;
      return true;
    }

    if (prim.normals.empty()) {
      // Un-indexing gives each corner its own vertex: charge the copies before making them.
      const std::size_t per_vertex = sizeof(glm::vec3) * 2 + (prim.tangents.empty() ? 0 : sizeof(glm::vec4)) +
                                     (prim.texcoords0.empty() ? 0 : sizeof(glm::vec2)) +
                                     (prim.texcoords1.empty() ? 0 : sizeof(glm::vec2)) +
                                     (prim.colors0.empty() ? 0 : sizeof(glm::vec4));
      if (!ctx_.charge(prim.indices.size() * per_vertex, where, "flat-shaded vertices")) return false;
      compute_flat_normals(prim);
    }
    const Material& mat = scene_.materials[static_cast<std::size_t>(prim.material)];
    if (mat.normal_texture.present() && prim.tangents.empty() && ctx_.options.generate_tangents) {
      if (!ctx_.charge(prim.positions.size() * (sizeof(glm::vec4) + 2 * sizeof(glm::vec3)), where, "tangents")) {
        return false;
      }
      if (!generate_tangents(prim, mat.normal_texture.texcoord)) {
        ctx_.warn(where, "normal map without TANGENT and without TEXCOORD_" + std::to_string(mat.normal_texture.texcoord) +
                             "; no tangents generated");
      }
    }
    for (std::uint32_t i : prim.indices) prim.bounds.add(prim.positions[i]);
    out_index = static_cast<int>(scene_.primitives.size());
    scene_.primitives.push_back(std::move(prim));
    return true;
  }

  // ---- totals ------------------------------------------------------------------------------------
  bool finish() {
    SceneStats& s = scene_.stats;
    for (const DrawInstance& d : scene_.draws) {
      const Primitive& p = scene_.primitives[static_cast<std::size_t>(d.primitive)];
      s.triangles += p.triangle_count();
      // World box of the local box's corners: exact for translation, scale and right-angle
      // rotations, a tight-enough superset otherwise.
      for (int c = 0; c < 8; ++c) {
        const glm::vec3 corner((c & 1) ? p.bounds.max.x : p.bounds.min.x, (c & 2) ? p.bounds.max.y : p.bounds.min.y,
                               (c & 4) ? p.bounds.max.z : p.bounds.min.z);
        scene_.bounds.add(glm::vec3(d.world * glm::vec4(corner, 1.0f)));
      }
    }
    for (const Primitive& p : scene_.primitives) {
      s.unique_triangles += p.triangle_count();
      s.vertices += p.vertex_count();
    }
    s.meshes = scene_.meshes.size();
    s.primitives = scene_.primitives.size();
    s.materials = scene_.materials.size();
    s.textures = scene_.textures.size();
    s.images = scene_.images.size();
    s.fallback_images = static_cast<std::size_t>(
        std::count_if(scene_.images.begin(), scene_.images.end(), [](const SceneImage& i) { return i.is_fallback; }));
    s.draws = scene_.draws.size();
    s.lights = scene_.lights.size();
    s.cameras = scene_.cameras.size();
    return true;
  }

  LoadContext& ctx_;
  tinygltf::Model& model_;
  const std::vector<bool>& image_warned_;
  Scene& scene_;
  std::vector<int> mesh_map_;
  int default_material_ = -1;
  int fallback_index_ = -1;
  bool warned_skin_ = false;
};

}  // namespace

SceneImage fallback_image(std::string name) {
  SceneImage img;
  img.name = std::move(name);
  img.width = 8;
  img.height = 8;
  img.is_fallback = true;
  img.rgba8.resize(8 * 8 * 4);
  for (int y = 0; y < 8; ++y) {
    for (int x = 0; x < 8; ++x) {
      const bool magenta = ((x / 2) + (y / 2)) % 2 == 0;
      std::uint8_t* px = &img.rgba8[static_cast<std::size_t>((y * 8 + x) * 4)];
      px[0] = magenta ? 255 : 0;
      px[1] = 0;
      px[2] = magenta ? 255 : 0;
      px[3] = 255;
    }
  }
  return img;
}

bool convert_model(LoadContext& ctx, tinygltf::Model& model, const std::vector<bool>& image_warned,
                   Scene& scene) {
  return Converter(ctx, model, image_warned, scene).run();
}

}  // namespace flythrough::detail
