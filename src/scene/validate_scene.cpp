#include "scene/validate_scene.h"

#include "scene/deform.h"

#include <cstdint>
#include <limits>
#include <tuple>
#include <string>
#include <utility>

namespace flythrough {

namespace {

bool valid_wrap(Wrap w) { return w == Wrap::Repeat || w == Wrap::ClampToEdge || w == Wrap::MirroredRepeat; }

bool valid_filter(Filter f) {
  switch (f) {
    case Filter::Nearest:
    case Filter::Linear:
    case Filter::NearestMipmapNearest:
    case Filter::LinearMipmapNearest:
    case Filter::NearestMipmapLinear:
    case Filter::LinearMipmapLinear: return true;
  }
  return false;
}

std::string indexed(const char* array, std::size_t i) { return std::string(array) + "[" + std::to_string(i) + "]"; }

Status validate_images(const Scene& scene) {
  for (std::size_t i = 0; i < scene.images.size(); ++i) {
    const SceneImage& image = scene.images[i];
    if (image.width <= 0 || image.height <= 0) {
      return fail("", indexed("images", i),
                  "size " + std::to_string(image.width) + "x" + std::to_string(image.height) + " is not positive");
    }
    const std::uint64_t bytes = std::uint64_t(image.width) * std::uint64_t(image.height) * 4u;
    if (image.rgba8.size() != bytes) {
      return fail("", indexed("images", i),
                  "has " + std::to_string(image.rgba8.size()) + " bytes, expected " + std::to_string(bytes) +
                      " (RGBA8 " + std::to_string(image.width) + "x" + std::to_string(image.height) + ")");
    }
  }
  return {};
}

Status validate_textures(const Scene& scene) {
  for (std::size_t i = 0; i < scene.textures.size(); ++i) {
    const Texture& t = scene.textures[i];
    const std::string where = indexed("textures", i);
    if (t.image < 0 || t.image >= static_cast<int>(scene.images.size())) {
      return fail(
          "", where,
          "image " + std::to_string(t.image) + " is out of range (" + std::to_string(scene.images.size()) + " images)");
    }
    if (!valid_wrap(t.sampler.wrap_s) || !valid_wrap(t.sampler.wrap_t)) {
      return fail("", where + ".sampler", "wrap mode is not REPEAT, CLAMP_TO_EDGE or MIRRORED_REPEAT");
    }
    if (!valid_filter(t.sampler.min_filter) || !valid_filter(t.sampler.mag_filter)) {
      return fail("", where + ".sampler", "filter is not a glTF texture filter");
    }
  }
  return {};
}

Status validate_slot(const Scene& scene, const TextureSlot& slot, const std::string& where) {
  if (slot.texture < -1 || slot.texture >= static_cast<int>(scene.textures.size())) {
    return fail("", where,
                "texture " + std::to_string(slot.texture) + " is out of range (" +
                    std::to_string(scene.textures.size()) + " textures)");
  }
  if (slot.texcoord != 0 && slot.texcoord != 1) {
    return fail("", where, "texcoord " + std::to_string(slot.texcoord) + " is not 0 or 1");
  }
  return {};
}

Status validate_materials(const Scene& scene) {
  for (std::size_t i = 0; i < scene.materials.size(); ++i) {
    const Material& m = scene.materials[i];
    const std::string where = indexed("materials", i);
    const std::pair<const TextureSlot*, const char*> slots[] = {
        {&m.base_color_texture, ".base_color_texture"},
        {&m.metallic_roughness_texture, ".metallic_roughness_texture"},
        {&m.normal_texture, ".normal_texture"},
        {&m.occlusion_texture, ".occlusion_texture"},
        {&m.emissive_texture, ".emissive_texture"}};
    for (const auto& [slot, name] : slots) {
      if (Status valid = validate_slot(scene, *slot, where + name); !valid) return valid;
    }
  }
  return {};
}

Status validate_primitive(const Scene& scene, const Primitive& p, const std::string& where) {
  const std::size_t n = p.positions.size();
  if (p.material < 0 || p.material >= static_cast<int>(scene.materials.size())) {
    return fail("", where,
                "material " + std::to_string(p.material) + " is out of range (" +
                    std::to_string(scene.materials.size()) + " materials)");
  }
  if (n > std::numeric_limits<std::uint32_t>::max()) return fail("", where, "too many vertices");
  const std::tuple<std::size_t, const char*, bool> arrays[] = {{p.normals.size(), "normals", false},
                                                               {p.tangents.size(), "tangents", true},
                                                               {p.texcoords0.size(), "texcoords0", true},
                                                               {p.texcoords1.size(), "texcoords1", true},
                                                               {p.colors0.size(), "colors0", true}};
  for (const auto& [count, name, optional] : arrays) {
    if (count == n || (optional && count == 0)) continue;
    return fail("", where,
                std::string(name) + " has " + std::to_string(count) + " entries, expected " + std::to_string(n) +
                    " (one per position)");
  }
  if (p.indices.size() % 3 != 0) {
    return fail("", where, std::to_string(p.indices.size()) + " indices is not a multiple of 3");
  }
  for (std::size_t k = 0; k < p.indices.size(); ++k) {
    if (p.indices[k] >= n) {
      return fail("", where,
                  "indices[" + std::to_string(k) + "] = " + std::to_string(p.indices[k]) + " is out of range (" +
                      std::to_string(n) + " vertices)");
    }
  }
  return {};
}

Status validate_draws(const Scene& scene) {
  for (std::size_t i = 0; i < scene.draws.size(); ++i) {
    const DrawInstance& d = scene.draws[i];
    if (d.primitive < 0 || d.primitive >= static_cast<int>(scene.primitives.size())) {
      return fail("", indexed("draws", i),
                  "primitive " + std::to_string(d.primitive) + " is out of range (" +
                      std::to_string(scene.primitives.size()) + " primitives)");
    }
  }
  return {};
}

}  // namespace

Status validate_scene(const Scene& scene) {
  if (Status valid = validate_images(scene); !valid) return valid;
  if (Status valid = validate_textures(scene); !valid) return valid;
  if (Status valid = validate_materials(scene); !valid) return valid;
  for (std::size_t i = 0; i < scene.primitives.size(); ++i) {
    if (Status valid = validate_primitive(scene, scene.primitives[i], indexed("primitives", i)); !valid) {
      return valid;
    }
  }
  if (Status valid = validate_draws(scene); !valid) return valid;
  return validate_deformation(scene);
}

}  // namespace flythrough
