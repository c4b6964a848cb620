#include "scene/lighting_notes.h"

#include <algorithm>

namespace flythrough {

std::size_t fully_metallic_materials(const Scene& scene) {
  return std::count_if(scene.materials.begin(), scene.materials.end(), [](const Material& m) {
    // Unlit materials ignore the lights; the loader's stand-in is glTF's default, metallic 1, and counts.
    return !m.unlit && m.metallic_factor >= 1.0f && !m.metallic_roughness_texture.present();
  });
}

std::optional<std::string> metal_without_environment_note(const Scene& scene) {
  const std::size_t metals = fully_metallic_materials(scene);
  if (metals == 0) return std::nullopt;
  return std::to_string(metals) + " of " + std::to_string(scene.materials.size()) +
         " materials are fully metallic; without environment lighting (none yet) they reflect only the " +
         "lights and can look almost black";
}

}  // namespace flythrough
