// The inputs of `render` and `view`, resolved once for both: image size, background, which
// positional argument is the scene and which the path, loading the scene (a file or the embedded
// default) and choosing the path (a file, the embedded default, or an orbit around a scene given
// alone), with the frame grid it gives. Both commands resolve in two steps so that argument
// mistakes are reported before any file is read:
//
//   auto arguments = check_arguments({.inputs = {"scene.glb"}, .size = "640x360", .background = "grey"});
//   if (!arguments) { std::cerr << "flythrough: " << arguments.error().message() << "\n"; return kExitBadInput; }
//   auto inputs = load_inputs(arguments->files, {.scene_index = -1});
//   if (!inputs) { ... }      // inputs->path is the orbit, inputs->frame_count its frames at 30 fps
#pragma once

#include "app/animation_option.h"
#include "app/sequence.h"
#include "base/error.h"
#include "motion/camera_path.h"
#include "render/environment_map.h"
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
  EnvironmentBackground environment = EnvironmentBackground::Color;  // "environment", "blurred"
  bool automatic = false;  // "auto": blurred when an environment lights the scene, else the grey color
};
// "auto" (the default), "environment", "blurred" (the environment, lighting_options.h), "transparent", "grey"/"gray", "black", "white",
// "#RRGGBB", or "R,G,B" with each in 0..1.
std::optional<Background> parse_background(const std::string& text);

struct InputFiles {
  std::string scene_file;   // empty: the embedded default scene
  std::string path_file;    // empty: the embedded default path, or an orbit around a given scene
  std::string gltf_camera;  // render --camera gltf:N|NAME: the scene's own camera is the path
};
// [SCENE.gltf|.glb] [PATH.json] by position (a lone .json argument is a first guess at a path for
// the default scene); load_inputs then checks each from its content (input_kind.h).
Result<InputFiles> classify_inputs(const std::vector<std::string>& inputs);

// The command-line arguments both commands share, as typed.
struct InputArguments {
  std::vector<std::string> inputs;  // the positional [SCENE] [PATH]
  std::string size;                 // --size
  std::string background;           // --background
  bool window = false;              // a window cannot show --background transparent
  std::string arc_length;           // --arc-length; empty: the path file's method
};
struct CheckedArguments {
  ImageSize size;
  Background background;
  InputFiles files;
  std::optional<ArcLengthSettings> arc_length;  // --arc-length, parsed
};
// Checks --size, then --background, then --arc-length, then the positional inputs; reads no file.
Result<CheckedArguments> check_arguments(const InputArguments& arguments);

struct LoadOptions {
  int scene_index = -1;                         // --scene; -1: the file's default scene
  std::optional<double> fps;                    // --fps; default: the path's
  bool quiet = false;                           // no scene warnings
  std::optional<ArcLengthSettings> arc_length;  // --arc-length; replaces the path's (orbit included)
  bool allow_outside_links = false;             // --allow-outside-links: follow links out of the scene folder
  double aspect = 16.0 / 9;                     // image width / height: what the orbit of a scene alone is framed for
  std::vector<std::string> animations;          // --animation, as typed (animation_option.h); empty: all
  std::string variant;                          // --variant: a KHR_materials_variants name; "" = the default materials
};
struct LoadedInputs {
  Scene scene;
  CameraPath path;
  std::string path_name;     // the path file, kDefaultPathName or "orbit of SCENE"
  double fps = kDefaultFps;  // of the frame grid
  int frame_count = 0;       // frames in the grid
  // What sequence.json records of the inputs: names without folders and hashes of the bytes.
  InputIdentity scene_identity, path_identity;
  AnimationSelection animation;  // what plays (--animation); the orbit frames the scene over it
  InputFiles files;              // which input is the scene and which the path, as their content says
};

// The most frames one path may have at one fps: frame numbers stay far from INT_MAX (2^31 - 1) and
// file names at nine digits. A larger grid is bad input (exit 2), named by duration, fps and count.
inline constexpr long long kMaxFrames = 1'000'000'000;

// The frame grid of `path` at `fps`, or an error naming `name`, the duration, fps and frame count
// when it has more than kMaxFrames frames (or fps times duration is not finite).
Result<int> checked_frame_count(const CameraPath& path, double fps, const std::string& name);
// Checks the content of each input (a scene, then a path, in either order: PATH SCENE is taken as
// SCENE PATH; a lone input is whichever it is) and loads the scene, then the path; warnings go to
// stderr as they are found. LoadedInputs::files says which file turned out to be which.
Result<LoadedInputs> load_inputs(const InputFiles& files, const LoadOptions& options);

// Loads a scene file, or the embedded default when `file` is empty; prints warnings (unless quiet)
// to stderr. The error is the scene's message line; a file that is not a glTF scene is refused
// first, from its content ("README.md: file: expected a glTF scene (.gltf or .glb), found ...").
Result<Scene> load_render_scene(const std::string& file, int scene_index, bool quiet, bool allow_outside_links = false,
                                const std::string& variant = "");

}  // namespace flythrough
