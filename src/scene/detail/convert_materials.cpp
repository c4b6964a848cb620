#include "scene/detail/converter.h"

#include <algorithm>
#include <cmath>

namespace flythrough::detail {
namespace {

// Texture transforms past this (a scale of 1e308) leave float texture coordinates meaningless.
constexpr double kMaxTextureTransform = 1e6;

}  // namespace

template <typename Info>
Status Converter::slot(const Info& info, const std::string& where, TextureSlot& out) {
  if (info.index < 0) return {};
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
        const glm::dvec2 value(v->Get(0).GetNumberAsDouble(), v->Get(1).GetNumberAsDouble());
        if (std::abs(value.x) <= kMaxTextureTransform && std::abs(value.y) <= kMaxTextureTransform) {
          dst = glm::vec2(value);
        } else {
          ctx_.warn(xwhere, std::string(key) + " beyond +-1e6 would make texture coordinates garbage; ignored");
        }
      } else {
        ctx_.warn(xwhere, std::string(key) + " must be two numbers; ignored");
      }
    };
    vec2("offset", tt.offset);
    vec2("scale", tt.scale);
    if (const tinygltf::Value* r = member(x, "rotation")) {
      if (auto d = number(r); d && std::abs(*d) <= kMaxTextureTransform) tt.rotation = static_cast<float>(*d);
      else ctx_.warn(xwhere, "rotation must be a number; ignored");
    }
    if (const tinygltf::Value* tc = member(x, "texCoord")) {
      if (auto n = integer(tc)) out.texcoord = *n;
      else ctx_.warn(xwhere, "texCoord must be an integer; ignored");
    }
    out.transform = tt;
  }
  if (out.texcoord != 0 && out.texcoord != 1) {
    ctx_.warn(where,
              "uses TEXCOORD_" + std::to_string(out.texcoord) + "; only sets 0 and 1 are supported, texture ignored");
    out = TextureSlot{};
  }
  return {};
}

Status Converter::factors(const std::vector<double>& v, std::size_t n, const std::string& where, float* dst) {
  if (v.empty()) return {};  // default
  if (v.size() != n) {
    return ctx_.fail(where, "has " + std::to_string(v.size()) + " values, expected " + std::to_string(n));
  }
  // The spec's range is [0, 1]; a value outside it (1e300 overflows float) is clamped, with a warning.
  bool clamped = false;
  for (std::size_t i = 0; i < n; ++i) {
    const double c = std::clamp(v[i], 0.0, 1.0);
    clamped = clamped || c != v[i];
    dst[i] = static_cast<float>(c);
  }
  if (clamped) ctx_.warn(where, "values outside [0, 1] clamped to that range");
  return {};
}

// The five texture slots of the core material, in the order their errors are looked for.
Status Converter::core_slots(const tinygltf::Material& m, const std::string& where, Material& out) {
  const std::string pbr = where + ".pbrMetallicRoughness";
  if (Status s = slot(m.pbrMetallicRoughness.baseColorTexture, pbr + ".baseColorTexture", out.base_color_texture); !s)
    return s;
  if (Status s = slot(m.pbrMetallicRoughness.metallicRoughnessTexture, pbr + ".metallicRoughnessTexture",
                      out.metallic_roughness_texture);
      !s) {
    return s;
  }
  if (Status s = slot(m.normalTexture, where + ".normalTexture", out.normal_texture); !s) return s;
  if (Status s = slot(m.occlusionTexture, where + ".occlusionTexture", out.occlusion_texture); !s) return s;
  return slot(m.emissiveTexture, where + ".emissiveTexture", out.emissive_texture);
}

Status Converter::materials() {
  scene_.materials.reserve(model_.materials.size() + 1);
  for (std::size_t i = 0; i < model_.materials.size(); ++i) {
    const tinygltf::Material& m = model_.materials[i];
    const std::string where = indexed("materials", i);
    const std::string pbr = where + ".pbrMetallicRoughness";
    Material out;
    out.name = m.name.empty() ? where : m.name;
    if (Status s =
            factors(m.pbrMetallicRoughness.baseColorFactor, 4, pbr + ".baseColorFactor", &out.base_color_factor.x);
        !s) {
      return s;
    }
    if (Status s = factors(m.emissiveFactor, 3, where + ".emissiveFactor", &out.emissive_factor.x); !s) return s;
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
    if (Status s = core_slots(m, where, out); !s) return s;
    const auto es = m.extensions.find("KHR_materials_emissive_strength");
    if (es != m.extensions.end()) {
      const std::optional<double> s = number(member(es->second, "emissiveStrength"));
      if (s && *s >= 0) out.emissive_strength = static_cast<float>(*s);
      else if (member(es->second, "emissiveStrength") != nullptr)
        ctx_.warn(where, "KHR_materials_emissive_strength.emissiveStrength must be a number >= 0; ignored");
    }
    out.unlit = m.extensions.count("KHR_materials_unlit") != 0;
    if (Status s = material_extensions(m, where, out); !s) return s;
    scene_.materials.push_back(std::move(out));
  }
  return {};
}

int Converter::default_material() {
  if (default_material_ < 0) {
    default_material_ = static_cast<int>(scene_.materials.size());
    Material m;
    m.name = "default";
    m.is_default = true;
    scene_.materials.push_back(std::move(m));
  }
  return default_material_;
}
}  // namespace flythrough::detail
