// Command-line inputs of `render` (and later `view`): image size, background, which positional
// argument is the scene and which the path, and loading the scene (a file or the embedded default).
#pragma once

#include "scene/scene.h"

#include <glm/vec3.hpp>

#include <optional>
#include <string>
#include <vector>

namespace flythrough {

struct ImageSize {
  int width = 0, height = 0;
};
// "1280x720"; each side 1..16384.
std::optional<ImageSize> parse_size(const std::string& text);

struct Background {
  glm::vec3 color{0.5f};  // display (sRGB) values in 0..1
  bool transparent = false;
};
// "transparent", "grey"/"gray", "black", "white", "#RRGGBB", or "R,G,B" with each in 0..1.
std::optional<Background> parse_background(const std::string& text);

struct RenderInputs {
  std::string scene_file;  // empty: the embedded default scene
  std::string path_file;   // empty: the embedded default path, or an orbit around a given scene
  std::string error;       // set when the arguments make no sense
};
// [SCENE.gltf|.glb] [PATH.json]: a lone .json argument is a path for the default scene.
RenderInputs classify_inputs(const std::vector<std::string>& inputs);

// Loads a scene file, or the embedded default when `file` is empty; prints warnings (unless
// quiet) and the error line. nullopt: exit with kExitBadInput.
std::optional<Scene> load_render_scene(const std::string& file, int scene_index, bool quiet);

}  // namespace flythrough
