#include "app/render_inputs.h"

#include "app/default_assets.h"
#include "app/orbit_path.h"
#include "app/path_loading.h"

#include "scene/load_scene.h"

#include <charconv>
#include <iostream>

namespace flythrough {

namespace {

bool ends_with(const std::string& text, std::string_view suffix) {
  if (text.size() < suffix.size()) return false;
  for (size_t i = 0; i < suffix.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(text[text.size() - suffix.size() + i])) != suffix[i]) return false;
  return true;
}

bool parse_whole(std::string_view text, int& value) {
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  return ec == std::errc() && ptr == text.data() + text.size();
}

bool parse_unit(std::string_view text, float& value) {
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  return ec == std::errc() && ptr == text.data() + text.size() && value >= 0 && value <= 1;
}

}  // namespace

std::optional<ImageSize> parse_size(const std::string& text) {
  const size_t x = text.find('x');
  if (x == std::string::npos) return std::nullopt;
  ImageSize size;
  if (!parse_whole(std::string_view(text).substr(0, x), size.width) ||
      !parse_whole(std::string_view(text).substr(x + 1), size.height))
    return std::nullopt;
  if (size.width < 1 || size.height < 1 || size.width > 16384 || size.height > 16384) return std::nullopt;
  return size;
}

std::optional<Background> parse_background(const std::string& text) {
  Background b;
  if (text == "transparent") {
    b.transparent = true;
    b.color = glm::vec3(0);
    return b;
  }
  if (text == "grey" || text == "gray") return b;
  if (text == "black") return Background{glm::vec3(0), false};
  if (text == "white") return Background{glm::vec3(1), false};
  if (text.size() == 7 && text[0] == '#') {
    for (int i = 0; i < 3; ++i) {
      int v = 0;
      const auto [ptr, ec] = std::from_chars(text.data() + 1 + 2 * i, text.data() + 3 + 2 * i, v, 16);
      if (ec != std::errc() || ptr != text.data() + 3 + 2 * i) return std::nullopt;
      b.color[i] = float(v) / 255.0f;
    }
    return b;
  }
  const size_t c1 = text.find(','), c2 = c1 == std::string::npos ? c1 : text.find(',', c1 + 1);
  if (c2 == std::string::npos) return std::nullopt;
  const std::string_view t(text);
  if (!parse_unit(t.substr(0, c1), b.color.x) || !parse_unit(t.substr(c1 + 1, c2 - c1 - 1), b.color.y) ||
      !parse_unit(t.substr(c2 + 1), b.color.z))
    return std::nullopt;
  return b;
}

Result<InputFiles> classify_inputs(const std::vector<std::string>& inputs) {
  InputFiles r;
  if (inputs.size() == 1) {
    (ends_with(inputs[0], ".json") ? r.path_file : r.scene_file) = inputs[0];
  } else if (inputs.size() == 2) {
    r.scene_file = inputs[0];
    r.path_file = inputs[1];
    if (ends_with(r.scene_file, ".json") && !ends_with(r.path_file, ".json"))
      return fail("", "", "expected SCENE then PATH, got the .json path first: " + r.scene_file);
  } else if (inputs.size() > 2) {
    return fail("", "", "expected at most two inputs, [SCENE.gltf|.glb] [PATH.json]");
  }
  return r;
}

Result<CheckedArguments> check_arguments(const InputArguments& arguments) {
  const auto size = parse_size(arguments.size);
  if (!size)
    return fail("", "--size", "expected WIDTHxHEIGHT with 1..16384 each, got \"" + arguments.size + "\"");
  const auto background = parse_background(arguments.background);
  if (!arguments.window && !background)
    return fail("", "--background",
                "expected transparent, a name (grey, black, white), #RRGGBB or R,G,B in 0..1, got \"" +
                    arguments.background + "\"");
  if (arguments.window && (!background || background->transparent))
    return fail("", "--background",
                std::string("expected a name (grey, black, white), #RRGGBB or R,G,B in 0..1") +
                    (background ? " (a window shows no transparency; render has --background transparent)" : "") +
                    ", got \"" + arguments.background + "\"");
  auto files = classify_inputs(arguments.inputs);
  if (!files) return fail(files.error());
  return CheckedArguments{*size, *background, std::move(*files)};
}

Result<LoadedInputs> load_inputs(const InputFiles& files, const LoadOptions& options) {
  auto scene = load_render_scene(files.scene_file, options.scene_index, options.quiet);
  if (!scene) return fail(scene.error());
  Result<CameraPath> path = fail("", "", "");
  std::string path_name;
  if (!files.path_file.empty()) {
    path = load_camera_path(files.path_file);
    path_name = files.path_file;
  } else if (files.scene_file.empty()) {
    path = load_camera_path_text(default_path_json(), kDefaultPathName);
    path_name = kDefaultPathName;
  } else {
    OrbitSettings orbit;
    orbit.aspect = options.aspect;
    path = CameraPath::build(orbit_path(scene->bounds, orbit));
    path_name = "orbit of " + files.scene_file;
  }
  if (!path) return fail(path.error());
  const double fps = options.fps.value_or(path->fps());
  const int frames = frame_count(path->duration(), fps, path->closed());
  return LoadedInputs{std::move(*scene), std::move(*path), std::move(path_name), fps, frames};
}

Result<Scene> load_render_scene(const std::string& file, int scene_index, bool quiet) {
  SceneLoadOptions options;
  options.scene_index = scene_index;
  SceneLoadResult result = file.empty()
                               ? load_scene_from_memory(default_scene_glb(), {}, kDefaultSceneName, options)
                               : load_scene(file, options);
  if (!quiet)
    for (const auto& w : result.warnings)
      std::cerr << "flythrough: warning: " << (file.empty() ? kDefaultSceneName : file) << ": " << w.message() << "\n";
  if (!result.scene) return fail(result.scene.error());
  return std::move(*result.scene);
}

}  // namespace flythrough
