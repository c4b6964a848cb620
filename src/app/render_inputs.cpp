#include "app/render_inputs.h"

#include "app/arc_length_option.h"
#include "app/default_assets.h"
#include "app/gltf_camera_path.h"
#include "app/input_kind.h"
#include "app/orbit_framing.h"
#include "app/orbit_path.h"
#include "app/path_loading.h"
#include "base/input_file.h"
#include "pathfile/path_file.h"

#include "scene/load_scene.h"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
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
  if (text == "auto") {
    b.automatic = true;
    return b;
  }
  if (text == "environment") return Background{b.color, false, EnvironmentBackground::Environment};
  if (text == "blurred") return Background{b.color, false, EnvironmentBackground::Blurred};
  if (text == "black") return Background{glm::vec3(0), false};
  if (text == "white") return Background{glm::vec3(1), false};
  // from_chars alone would take "#-1-1-1" (a sign is no hex digit): every digit is checked.
  if (text.size() == 7 && text[0] == '#' && std::all_of(text.begin() + 1, text.end(), [](char c) {
        return std::isxdigit(static_cast<unsigned char>(c)) != 0;
      })) {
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
    // Which is which is checked from the content when they are loaded (resolve_kinds).
    r.scene_file = inputs[0];
    r.path_file = inputs[1];
  } else if (inputs.size() > 2) {
    return fail("", "", "expected at most two inputs, [SCENE.gltf|.glb] [PATH.json]");
  }
  return r;
}

Result<CheckedArguments> check_arguments(const InputArguments& arguments) {
  const auto size = parse_size(arguments.size);
  if (!size) return fail("", "--size", "expected WIDTHxHEIGHT with 1..16384 each, got " + quoted(arguments.size));
  const auto background = parse_background(arguments.background);
  if (!arguments.window && !background)
    return fail(
        "", "--background",
        "expected auto, environment, blurred, transparent, a name (grey, black, white), #RRGGBB or R,G,B in 0..1, got " +
            quoted(arguments.background));
  if (arguments.window && (!background || background->transparent))
    return fail(
        "", "--background",
        std::string("expected auto, environment, blurred, a name (grey, black, white), #RRGGBB or R,G,B in 0..1") +
            (background ? " (a window shows no transparency; render has --background transparent)" : "") + ", got " +
            quoted(arguments.background));
  auto arc_length = parse_arc_length_option(arguments.arc_length);
  if (!arc_length) return fail(arc_length.error());
  auto files = classify_inputs(arguments.inputs);
  if (!files) return fail(files.error());
  return CheckedArguments{*size, *background, std::move(*files), *arc_length};
}

Result<int> checked_frame_count(const CameraPath& path, double fps, const std::string& name) {
  const double wanted = std::floor(path.duration() * fps + 1e-9) + 1;
  if (!(wanted <= double(kMaxFrames))) {
    char what[200];
    std::snprintf(what, sizeof what, "duration %g s at %g fps is %.4g frames; at most %lld frames are supported",
                  path.duration(), fps, wanted, kMaxFrames);
    return fail(name, "frames", what);
  }
  return frame_count(path.duration(), fps, path.closed());
}

namespace {

// A file's identity for sequence.json; the file was read successfully just before.
Result<InputIdentity> file_identity(const std::string& file) {
  // Through open_input_file: a FIFO swapped in after the load is refused, not waited on.
  auto opened = open_input_file(file);
  if (!opened) return fail(file, "", "cannot read it again to hash it");
  std::vector<std::uint8_t> bytes;
  std::uint8_t chunk[1 << 16];
  for (ssize_t n = 0; (n = ::read(opened->fd(), chunk, sizeof chunk)) != 0;) {
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return fail(file, "", "cannot read it again to hash it");
    bytes.insert(bytes.end(), chunk, chunk + n);
  }
  return InputIdentity{std::filesystem::path(file).filename().string(), content_hash(bytes)};
}

InputIdentity text_identity(std::string name, std::string_view text) {
  return {std::move(name), content_hash({reinterpret_cast<const std::uint8_t*>(text.data()), text.size()})};
}

// Hashes what the inputs were made from: the files' bytes, the embedded assets, or the orbit's JSON.
Status identify_inputs(const InputFiles& files, const std::string& orbit_json, LoadedInputs& out) {
  if (files.scene_file.empty()) {
    out.scene_identity = {"(embedded default scene)", content_hash(default_scene_glb())};
  } else {
    auto id = file_identity(files.scene_file);
    if (!id) return fail(id.error());
    out.scene_identity = *id;
  }
  if (!files.path_file.empty()) {
    auto id = file_identity(files.path_file);
    if (!id) return fail(id.error());
    out.path_identity = *id;
  } else if (files.scene_file.empty()) {
    out.path_identity = text_identity("(embedded default path)", default_path_json());
  } else if (!files.gltf_camera.empty()) {
    out.path_identity = text_identity("(" + files.gltf_camera + " of " + out.scene_identity.name + ")", orbit_json);
  } else {
    out.path_identity = text_identity("(orbit of " + out.scene_identity.name + ")", orbit_json);
  }
  return {};
}

}  // namespace

Result<InputFiles> resolve_kinds(const InputFiles& files) {
  if (!files.scene_file.empty() && !files.path_file.empty()) {
    const InputProbe first = probe_input(files.scene_file), second = probe_input(files.path_file);
    // PATH SCENE: both kinds are known from the content, so the order given does not matter.
    const bool scene_second = second.kind == InputKind::Glb || second.kind == InputKind::GltfJson;
    if (first.kind == InputKind::Path && scene_second) {
      InputFiles swapped = files;
      std::swap(swapped.scene_file, swapped.path_file);
      return swapped;
    }
    if (Status s = expect_input(files.scene_file, first, kExpectScene); !s) return fail(s.error());
    if (Status p = expect_input(files.path_file, second, kExpectPath); !p) return fail(p.error());
    return files;
  }
  // One input: the content decides whether it is the scene or the path, whatever its name.
  const std::string& file = files.scene_file.empty() ? files.path_file : files.scene_file;
  if (file.empty()) return files;
  const InputProbe probe = probe_input(file);
  if (Status s = expect_input(file, probe, kExpectSceneOrPath); !s) return fail(s.error());
  InputFiles resolved;
  resolved.gltf_camera = files.gltf_camera;
  (probe.kind == InputKind::Path ? resolved.path_file : resolved.scene_file) = file;
  return resolved;
}

Result<LoadedInputs> load_inputs(const InputFiles& given, const LoadOptions& options) {
  auto resolved = resolve_kinds(given);
  if (!resolved) return fail(resolved.error());
  const InputFiles& files = *resolved;
  auto scene = load_render_scene(files.scene_file, options.scene_index, options.quiet, options.allow_outside_links,
                                 options.variant);
  if (!scene) return fail(scene.error());
  const std::string scene_name = files.scene_file.empty() ? kDefaultSceneName : files.scene_file;
  Result<AnimationSelection> animation = AnimationSelection{};
  Result<CameraPath> path = fail("", "", "");
  std::string path_name;
  std::string orbit_json;  // the generated orbit (or glTF camera) as a path file: what sequence.json hashes
  if (!files.gltf_camera.empty()) {
    if (!files.path_file.empty())
      return fail(files.path_file, "", "--camera gltf:... is the path; give no path file with it");
    auto spec = gltf_camera_path(files.scene_file, files.gltf_camera, options.allow_outside_links);
    if (!spec) return fail(spec.error());
    apply_arc_length(*spec, options.arc_length);
    orbit_json = write_path_json(*spec);
    path = CameraPath::build(*spec);
    path_name = files.gltf_camera + " of " + files.scene_file;
  } else if (!files.path_file.empty()) {
    path = load_camera_path(files.path_file, options.arc_length);
    path_name = files.path_file;
  } else if (files.scene_file.empty()) {
    path = load_camera_path_text(default_path_json(), kDefaultPathName, options.arc_length);
    path_name = kDefaultPathName;
  } else {
    animation = choose_animations(*scene, scene_name, options.animations, {});
    if (!animation) return fail(animation.error());
    OrbitSettings settings;
    settings.aspect = options.aspect;
    // Framed for the scene over its animation (sampled), so moving parts stay in the frame.
    PathSpec orbit = orbit_path(orbit_target(*scene, *animation), settings);
    apply_arc_length(orbit, options.arc_length);
    orbit_json = write_path_json(orbit);
    path = CameraPath::build(orbit);
    path_name = "orbit of " + files.scene_file;
  }
  if (!path) return fail(path.error());
  if (orbit_json.empty())  // a path file or the default path: its "animation" key applies
    animation = animations_for_path(*scene, scene_name, options.animations, path->spec().animation, path_name);
  if (!animation) return fail(animation.error());
  const double fps = options.fps.value_or(path->fps());
  const Result<int> frames = checked_frame_count(*path, fps, path_name);
  if (!frames) return fail(frames.error());
  LoadedInputs loaded{
      std::move(*scene), std::move(*path), std::move(path_name), fps, *frames, {}, {}, std::move(*animation), {}};
  if (Status identified = identify_inputs(files, orbit_json, loaded); !identified) return fail(identified.error());
  loaded.files = files;
  return loaded;
}

Result<Scene> load_render_scene(const std::string& file, int scene_index, bool quiet, bool allow_outside_links,
                                const std::string& variant) {
  SceneLoadOptions options;
  options.scene_index = scene_index;
  options.variant = variant;
  if (!file.empty())
    if (Status kind = expect_input(file, probe_input(file), kExpectScene); !kind) return fail(kind.error());
  options.allow_outside_links = allow_outside_links;
  std::vector<Warning> warnings;
  Result<Scene> scene = file.empty()
                            ? load_scene_from_memory(default_scene_glb(), {}, kDefaultSceneName, options, &warnings)
                            : load_scene(file, options, &warnings);
  if (!quiet)
    for (const Warning& w : warnings) std::cerr << "flythrough: warning: " << w.message() << "\n";
  return scene;
}

}  // namespace flythrough
