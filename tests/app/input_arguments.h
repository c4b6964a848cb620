// Test helpers that spell out every field of the input option structs (render_inputs.h), so the
// tests say what they pass without positional braces that -Wmissing-field-initializers flags.
//
//   check_arguments(arguments({"a.glb"}, "8x8", "grey", false));
//   load_inputs(files("scene.glb", ""), quietly(7.0));
#pragma once

#include "app/render_inputs.h"

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace flythrough {

inline InputArguments arguments(std::vector<std::string> inputs, std::string size, std::string background, bool window,
                                std::string arc_length = "") {
  InputArguments given;
  given.inputs = std::move(inputs);
  given.size = std::move(size);
  given.background = std::move(background);
  given.window = window;
  given.arc_length = std::move(arc_length);
  return given;
}

// The scene and path files (no glTF camera).
inline InputFiles files(std::string scene_file, std::string path_file) {
  InputFiles given;
  given.scene_file = std::move(scene_file);
  given.path_file = std::move(path_file);
  return given;
}

// LoadOptions without scene warnings; fps and the arc-length override as given.
inline LoadOptions quietly(std::optional<double> fps = std::nullopt,
                           std::optional<ArcLengthSettings> arc_length = std::nullopt) {
  LoadOptions options;
  options.fps = fps;
  options.quiet = true;
  options.arc_length = std::move(arc_length);
  return options;
}

}  // namespace flythrough
