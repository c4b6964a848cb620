// The KHR_materials_* extensions of a material (clearcoat, specular, ior, sheen, transmission, volume,
// iridescence, anisotropy) into Material's optional members. Rules, the same for every extension:
// a missing key takes the spec's default; a key of the wrong type is ignored with a warning; a number
// outside the spec's range is clamped into it with a warning; a texture reference to a texture that
// does not exist is an error, as it is for the core material's textures.
#include "scene/detail/converter.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace flythrough::detail {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Largest factor we keep where the spec leaves the range open (colors above 1, distances): past it
// float math in the shader overflows.
constexpr double kMaxOpenFactor = 1e6;

}  // namespace

// The number at `key` of `ext`, clamped into [lo, hi]; `value` is left alone when absent or not a number.
void Converter::ext_number(const tinygltf::Value& ext, const char* key, double lo, double hi, const std::string& where,
                           float& value) {
  const tinygltf::Value* v = member(ext, key);
  if (v == nullptr) return;
  const std::optional<double> d = number(v);
  if (!d || !std::isfinite(*d)) {
    ctx_.warn(where, std::string(key) + " must be a number; ignored");
    return;
  }
  const double c = std::clamp(*d, lo, hi);
  if (c != *d) {
    ctx_.warn(where, std::string(key) + " " + short_number(*d) + " is outside [" + short_number(lo) + ", " +
                         short_number(hi) + "]; clamped");
  }
  value = static_cast<float>(c);
}

// Three numbers at `key`, each clamped into [0, hi].
void Converter::ext_color(const tinygltf::Value& ext, const char* key, double hi, const std::string& where,
                          glm::vec3& value) {
  const tinygltf::Value* v = member(ext, key);
  if (v == nullptr) return;
  if (!v->IsArray() || v->ArrayLen() != 3 || !number(&v->Get(0)) || !number(&v->Get(1)) || !number(&v->Get(2))) {
    ctx_.warn(where, std::string(key) + " must be three numbers; ignored");
    return;
  }
  bool clamped = false;
  glm::vec3 out;
  for (int i = 0; i < 3; ++i) {
    const double d = *number(&v->Get(i));
    const double c = std::isnan(d) ? 0.0 : std::clamp(d, 0.0, hi);
    clamped = clamped || c != d;
    out[i] = static_cast<float>(c);
  }
  if (clamped) ctx_.warn(where, std::string(key) + " values outside [0, " + short_number(hi) + "] clamped");
  value = out;
}

// A textureInfo object at `key` (index, texCoord, KHR_texture_transform), read like the core slots.
Status Converter::ext_texture(const tinygltf::Value& ext, const char* key, const std::string& where, TextureSlot& out,
                              float* scale) {
  const tinygltf::Value* v = member(ext, key);
  if (v == nullptr) return {};
  const std::string twhere = where + "." + key;
  const std::optional<int> index = integer(member(*v, "index"));
  if (!v->IsObject() || !index || *index < 0) {
    ctx_.warn(twhere, "must be an object with an index >= 0; ignored");
    return {};
  }
  tinygltf::TextureInfo info;
  info.index = *index;
  if (const tinygltf::Value* tc = member(*v, "texCoord")) {
    if (const std::optional<int> n = integer(tc)) info.texCoord = *n;
    else ctx_.warn(twhere, "texCoord must be an integer; ignored");
  }
  if (const tinygltf::Value* x = member(*v, "extensions"); x != nullptr && x->IsObject()) {
    for (const std::string& name : x->Keys()) info.extensions[name] = x->Get(name);
  }
  if (scale != nullptr) ext_number(*v, "scale", -kMaxOpenFactor, kMaxOpenFactor, twhere, *scale);
  return slot(info, twhere, out);
}

Status Converter::clearcoat(const tinygltf::Value& x, const std::string& w, Material& out) {
  Clearcoat c;
  ext_number(x, "clearcoatFactor", 0, 1, w, c.factor);
  ext_number(x, "clearcoatRoughnessFactor", 0, 1, w, c.roughness);
  if (Status s = ext_texture(x, "clearcoatTexture", w, c.texture); !s) return s;
  if (Status s = ext_texture(x, "clearcoatRoughnessTexture", w, c.roughness_texture); !s) return s;
  if (Status s = ext_texture(x, "clearcoatNormalTexture", w, c.normal_texture, &c.normal_scale); !s) return s;
  out.clearcoat = c;
  return {};
}

Status Converter::specular(const tinygltf::Value& x, const std::string& w, Material& out) {
  Specular sp;
  ext_number(x, "specularFactor", 0, 1, w, sp.factor);
  ext_color(x, "specularColorFactor", kMaxOpenFactor, w, sp.color);
  if (Status s = ext_texture(x, "specularTexture", w, sp.texture); !s) return s;
  if (Status s = ext_texture(x, "specularColorTexture", w, sp.color_texture); !s) return s;
  out.specular = sp;
  return {};
}

Status Converter::sheen(const tinygltf::Value& x, const std::string& w, Material& out) {
  Sheen sh;
  ext_color(x, "sheenColorFactor", 1, w, sh.color);
  ext_number(x, "sheenRoughnessFactor", 0, 1, w, sh.roughness);
  if (Status s = ext_texture(x, "sheenColorTexture", w, sh.color_texture); !s) return s;
  if (Status s = ext_texture(x, "sheenRoughnessTexture", w, sh.roughness_texture); !s) return s;
  out.sheen = sh;
  return {};
}

Status Converter::transmission(const tinygltf::Value& x, const std::string& w, Material& out) {
  Transmission t;
  ext_number(x, "transmissionFactor", 0, 1, w, t.factor);
  if (Status s = ext_texture(x, "transmissionTexture", w, t.texture); !s) return s;
  out.transmission = t;
  return {};
}

Status Converter::volume(const tinygltf::Value& x, const std::string& w, Material& out) {
  Volume v;
  ext_number(x, "thicknessFactor", 0, kMaxOpenFactor, w, v.thickness);
  ext_color(x, "attenuationColor", 1, w, v.attenuation_color);
  if (member(x, "attenuationDistance") != nullptr) {
    // Exclusive of 0 (the spec's "> 0"); the smallest float keeps the division finite.
    float d = v.attenuation_distance;
    ext_number(x, "attenuationDistance", 1e-6, kInf, w, d);
    v.attenuation_distance = d;
  }
  if (Status s = ext_texture(x, "thicknessTexture", w, v.thickness_texture); !s) return s;
  out.volume = v;
  return {};
}

Status Converter::iridescence(const tinygltf::Value& x, const std::string& w, Material& out) {
  Iridescence i;
  ext_number(x, "iridescenceFactor", 0, 1, w, i.factor);
  ext_number(x, "iridescenceIor", 1, kMaxOpenFactor, w, i.ior);
  ext_number(x, "iridescenceThicknessMinimum", 0, kMaxOpenFactor, w, i.thickness_min);
  ext_number(x, "iridescenceThicknessMaximum", 0, kMaxOpenFactor, w, i.thickness_max);
  if (Status s = ext_texture(x, "iridescenceTexture", w, i.texture); !s) return s;
  if (Status s = ext_texture(x, "iridescenceThicknessTexture", w, i.thickness_texture); !s) return s;
  out.iridescence = i;
  return {};
}

Status Converter::anisotropy(const tinygltf::Value& x, const std::string& w, Material& out) {
  Anisotropy a;
  ext_number(x, "anisotropyStrength", 0, 1, w, a.strength);
  ext_number(x, "anisotropyRotation", -kMaxOpenFactor, kMaxOpenFactor, w, a.rotation);
  if (Status s = ext_texture(x, "anisotropyTexture", w, a.texture); !s) return s;
  out.anisotropy = a;
  return {};
}

Status Converter::material_extensions(const tinygltf::Material& m, const std::string& where, Material& out) {
  using Reader = Status (Converter::*)(const tinygltf::Value&, const std::string&, Material&);
  struct Known {
    const char* name;
    Reader read;
  };
  static constexpr Known kKnown[] = {
      {"KHR_materials_clearcoat", &Converter::clearcoat},   {"KHR_materials_specular", &Converter::specular},
      {"KHR_materials_sheen", &Converter::sheen},           {"KHR_materials_transmission", &Converter::transmission},
      {"KHR_materials_volume", &Converter::volume},         {"KHR_materials_iridescence", &Converter::iridescence},
      {"KHR_materials_anisotropy", &Converter::anisotropy},
  };
  for (const Known& k : kKnown) {
    const auto it = m.extensions.find(k.name);
    if (it == m.extensions.end()) continue;
    const std::string w = where + ".extensions." + k.name;
    if (!it->second.IsObject()) {
      ctx_.warn(w, "must be an object; ignored");
      continue;
    }
    if (Status s = (this->*k.read)(it->second, w, out); !s) return s;
  }
  if (const auto it = m.extensions.find("KHR_materials_ior"); it != m.extensions.end()) {
    const std::string w = where + ".extensions.KHR_materials_ior";
    out.has_ior = true;
    // The spec allows 0 (F0 = 1, a mirror) as well as [1, inf); values in (0, 1) are clamped to 1.
    const std::optional<double> ior = number(member(it->second, "ior"));
    if (ior && *ior == 0.0) out.ior = 0.0f;
    else ext_number(it->second, "ior", 1, kMaxOpenFactor, w, out.ior);
  }
  return {};
}

}  // namespace flythrough::detail
