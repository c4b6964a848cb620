#include "scene/detail/convert.h"

#include "scene/detail/converter.h"

#include "scene/deform.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <set>

namespace flythrough::detail {
namespace {

const std::set<std::string>& supported_extensions() {
  static const std::set<std::string> names = {
      "KHR_draco_mesh_compression",
      "KHR_mesh_quantization",
      "KHR_texture_transform",
      "KHR_materials_emissive_strength",
      "KHR_lights_punctual",
      "KHR_materials_unlit",
      "EXT_mesh_gpu_instancing",
      // Drawn as material_extensions.h describes.
      "KHR_materials_clearcoat",
      "KHR_materials_specular",
      "KHR_materials_ior",
      "KHR_materials_sheen",
      "KHR_materials_transmission",
      "KHR_materials_volume",
      "KHR_materials_variants",
      "EXT_texture_webp",
      "KHR_materials_iridescence",
      "KHR_materials_anisotropy",
  };
  return names;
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
    case 9984:
      if (min_filter) return Filter::NearestMipmapNearest;
      break;
    case 9985:
      if (min_filter) return Filter::LinearMipmapNearest;
      break;
    case 9986:
      if (min_filter) return Filter::NearestMipmapLinear;
      break;
    case 9987:
      if (min_filter) return Filter::LinearMipmapLinear;
      break;
    default: break;
  }
  return std::nullopt;
}

}  // namespace

const tinygltf::Value* member(const tinygltf::Value& v, const char* key) {
  if (!v.IsObject() || !v.Has(key)) return nullptr;
  return &v.Get(key);
}

std::optional<double> number(const tinygltf::Value* v) {
  if (v == nullptr || !v->IsNumber()) return std::nullopt;
  return v->GetNumberAsDouble();
}

std::optional<int> integer(const tinygltf::Value* v) {
  const std::optional<double> d = number(v);
  if (!d || std::floor(*d) != *d || *d < std::numeric_limits<int>::min() || *d > std::numeric_limits<int>::max()) {
    return std::nullopt;
  }
  return static_cast<int>(*d);
}

std::string short_number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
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

// "2.0" -> 2, 0; nullopt unless the text is MAJOR.MINOR (the glTF spec's pattern ^[0-9]+\.[0-9]+$).
static std::optional<std::pair<long, long>> version_numbers(const std::string& text) {
  const std::size_t dot = text.find('.');
  auto digits = [](const std::string& s) {
    return !s.empty() && s.size() < 9 && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
  };
  if (dot == std::string::npos || !digits(text.substr(0, dot)) || !digits(text.substr(dot + 1))) return std::nullopt;
  return std::pair<long, long>(std::stol(text.substr(0, dot)), std::stol(text.substr(dot + 1)));
}

// glTF 2.0 only: a 1.0 file has another layout that tinygltf would half-read; a minVersion above 2.0
// says the file needs features of a later 2.x that we do not know.
Status Converter::asset() {
  const auto version = version_numbers(model_.asset.version);
  if (!version) return ctx_.fail("asset.version", "must be MAJOR.MINOR, got " + quoted(model_.asset.version));
  if (version->first != 2) {
    return ctx_.fail("asset.version", "glTF " + model_.asset.version + " is not supported (only 2.x)");
  }
  if (model_.asset.minVersion.empty()) return {};
  const auto min = version_numbers(model_.asset.minVersion);
  if (!min) return ctx_.fail("asset.minVersion", "must be MAJOR.MINOR, got " + quoted(model_.asset.minVersion));
  if (*min > std::pair<long, long>(2, 0)) {
    return ctx_.fail("asset.minVersion", "the file needs glTF " + model_.asset.minVersion + "; only 2.0 is supported");
  }
  if (*min > *version) {
    return ctx_.fail("asset.minVersion", model_.asset.minVersion + " is above asset.version " + model_.asset.version);
  }
  return {};
}

Status Converter::extensions() {
  scene_.stats.extensions_used = model_.extensionsUsed;
  scene_.stats.extensions_required = model_.extensionsRequired;
  for (const std::string& e : model_.extensionsRequired) {
    if (!supported_extensions().count(e)) {
      return ctx_.fail("extensionsRequired", "extension '" + e + "' is required but not supported");
    }
  }
  std::string ignored;
  for (const std::string& e : model_.extensionsUsed) {
    // KHR_texture_basisu gets its own warning from textures(), where its fallback images are known.
    if (!supported_extensions().count(e) && e != "KHR_texture_basisu") ignored += (ignored.empty() ? "" : ", ") + e;
  }
  if (!ignored.empty()) ctx_.warn("extensionsUsed", "not supported, ignored: " + ignored);
  return {};
}

Status Converter::images() {
  scene_.images.reserve(model_.images.size());
  for (std::size_t i = 0; i < model_.images.size(); ++i) {
    tinygltf::Image& im = model_.images[i];
    std::string name = im.name;
    if (name.empty() && !im.uri.empty() && im.uri.rfind("data:", 0) != 0) name = im.uri;
    if (name.empty()) name = indexed("images", i);
    const std::size_t expected = im.width > 0 && im.height > 0 ? std::size_t(im.width) * std::size_t(im.height) * 4 : 0;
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
  return {};
}

int Converter::shared_fallback_image() {
  if (fallback_index_ < 0) {
    fallback_index_ = static_cast<int>(scene_.images.size());
    scene_.images.push_back(fallback_image("fallback"));
  }
  return fallback_index_;
}

Status Converter::sampler(int index, const std::string& user, Sampler& out) {
  if (index < 0) return {};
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
  return {};
}

Status Converter::textures() {
  scene_.textures.reserve(model_.textures.size());
  for (std::size_t i = 0; i < model_.textures.size(); ++i) {
    const tinygltf::Texture& t = model_.textures[i];
    const std::string where = indexed("textures", i);
    Texture out;
    out.name = t.name.empty() ? where : t.name;
    const int source = texture_source(t, where);
    if (source < 0) {
      std::string exts;
      for (const auto& [k, v] : t.extensions) exts += (exts.empty() ? "" : ", ") + k;
      ctx_.warn(where, "has no image in a supported format" + (exts.empty() ? std::string() : " (only " + exts + ")") +
                           "; using the fallback checker");
      out.image = shared_fallback_image();
    } else if (static_cast<std::size_t>(source) >= model_.images.size()) {
      return ctx_.fail(where, "source " + std::to_string(source) + " does not exist (" +
                                  std::to_string(model_.images.size()) + " images)");
    } else {
      out.image = source;
    }
    if (Status s = sampler(t.sampler, where, out.sampler); !s) return s;
    scene_.textures.push_back(std::move(out));
  }
  return {};
}

Status Converter::finish() {
  SceneStats& s = scene_.stats;
  for (const DrawInstance& d : scene_.draws) {
    const Primitive& p = scene_.primitives[static_cast<std::size_t>(d.primitive)];
    s.triangles += p.triangle_count() * std::max<std::size_t>(1, d.instances.size());
    if (d.skin >= 0 || !d.instances.empty() || !d.weights.empty()) {
      if (Status bounded = deformed_scene_bounds(d); !bounded) return bounded;
      continue;
    }
    // World box of the local box's corners: exact for translation, scale and right-angle
    // rotations, a tight-enough superset otherwise.
    for (int c = 0; c < 8 && !p.bounds.empty(); ++c) {
      const glm::vec3 corner((c & 1) ? p.bounds.max.x : p.bounds.min.x, (c & 2) ? p.bounds.max.y : p.bounds.min.y,
                             (c & 4) ? p.bounds.max.z : p.bounds.min.z);
      // Checked in double (float would already be inf); the bounds keep their float arithmetic.
      const glm::dvec4 exact = glm::dmat4(d.world) * glm::dvec4(glm::dvec3(corner), 1.0);
      for (int k = 0; k < 3; ++k) {
        if (!(std::abs(exact[k]) <= kMaxWorldCoordinate)) {
          return ctx_.fail(indexed("nodes", static_cast<std::size_t>(std::max(d.node, 0))),
                           "places a vertex at " + short_number(exact[k]) + ", beyond the +-1e18 we can draw");
        }
      }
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
  return {};
}

// A skinned, morphed or instanced draw's rest-pose bounds (scene/deform.h), checked like the rest.
Status Converter::deformed_scene_bounds(const DrawInstance& d) {
  const Aabb box = deformed_bounds(scene_, d, scene_.node_world, {});
  if (box.empty()) return {};
  for (int k = 0; k < 3; ++k) {
    if (!(std::abs(box.min[k]) <= kMaxWorldCoordinate) || !(std::abs(box.max[k]) <= kMaxWorldCoordinate)) {
      return ctx_.fail(indexed("nodes", static_cast<std::size_t>(std::max(d.node, 0))),
                       "places a deformed vertex beyond the +-1e18 we can draw");
    }
  }
  scene_.bounds.add(box);
  return {};
}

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

Status convert_model(LoadContext& ctx, tinygltf::Model& model, const std::vector<bool>& image_warned, Scene& scene) {
  return Converter(ctx, model, image_warned, scene).run();
}

}  // namespace flythrough::detail
