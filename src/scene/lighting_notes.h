// What the renderer's lighting cannot show in a scene, said once when it is loaded: today, that
// there is no environment lighting, so fully metallic materials reflect only the scene's lights
// and look almost black (a metal has no diffuse term; it shows only what it reflects).
//
//   if (auto note = metal_without_environment_note(scene)) std::cerr << "flythrough: note: " << *note;
#pragma once

#include "scene/scene.h"

#include <cstddef>
#include <optional>
#include <string>

namespace flythrough {

// Materials with metallic factor 1 and no metallic-roughness texture (which could lower it).
std::size_t fully_metallic_materials(const Scene& scene);

// One line (no newline) when any material is fully metallic; nullopt otherwise.
std::optional<std::string> metal_without_environment_note(const Scene& scene);

}  // namespace flythrough
