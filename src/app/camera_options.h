// The camera and render options every command that draws the fly-through shares (`render`, `view`,
// and the commands to come): the inputs, --size, --samples, --background, the lighting options
// (lighting_options.h), --arc-length, --animation, --exposure, --shadows, --point-shadows, --scene,
// --variant, --fps, --camera gltf:N|NAME, --allow-outside-links and --quiet. Each option is declared
// once here, with one help text and one default; the command adds only what is its own. What
// they produce, checked: the load options of render_inputs.h and the renderer's options.
//
//   CameraArguments camera;                  // defaults: kDefaultFps, kDefaultFrameWidth, kDefaultSamples, ...
//   add_camera_options(sub, camera, CameraOptionsFor::Render);
//   auto checked = check_camera_arguments(camera, CameraOptionsFor::Render);  // reads no file; exit 2 on error
//   auto inputs = load_inputs(checked->files, load_options(camera, *checked));
//   auto lighting = resolve_lighting(camera.lighting, checked->background, path_file_environment(*inputs));
//   RendererOptions renderer = renderer_options(camera, *checked, *lighting);
#pragma once

#include "app/lighting_options.h"
#include "app/render_inputs.h"
#include "base/error.h"
#include "render/render_target.h"
#include "render/scene_renderer.h"

#include <CLI/CLI.hpp>

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace flythrough {

inline constexpr const char* kDefaultBackground = "auto";

// --size's default as typed: render_target.h's kDefaultFrameWidth x kDefaultFrameHeight.
std::string default_size_text();

struct CameraArguments {
  std::vector<std::string> inputs;  // the positional [SCENE] [PATH]
  std::string size = default_size_text();
  int samples = kDefaultSamples;
  std::string background = kDefaultBackground;
  LightingArguments lighting;
  std::string arc_length;               // --arc-length; empty: the path file's method
  std::vector<std::string> animations;  // --animation, as typed; empty: all
  float exposure = 1.0f;
  std::string shadows = "on";
  std::string point_shadows = "on";
  int scene_index = -1;       // --scene; -1: the file's default scene
  std::string variant;        // --variant; "": the default materials
  std::optional<double> fps;  // --fps; unset: the path's, else kDefaultFps
  std::string camera;         // --camera gltf:N|gltf:NAME
  bool allow_outside_links = false;
  bool quiet = false;  // no progress, summary or scene warnings
};

// Where the options go: a window shows no transparent background and has keys for some options.
enum class CameraOptionsFor { Render, View };

// The positional inputs and --quiet, then the options in two help groups: "Scene and camera",
// "Image and lighting".
void add_camera_options(CLI::App* sub, CameraArguments& arguments, CameraOptionsFor purpose);

// Puts the options that `add` adds to `sub` under `group` in the help (a command's own groups).
void in_option_group(CLI::App* sub, const std::string& group, const std::function<void()>& add);

// --size, --background, --arc-length and the positional inputs checked (render_inputs.h's
// check_arguments, in that order) and --camera attached to the inputs; reads no file.
Result<CheckedArguments> check_camera_arguments(const CameraArguments& arguments, CameraOptionsFor purpose);

LoadOptions load_options(const CameraArguments& arguments, const CheckedArguments& checked);

// Background, exposure, lighting and shadows; the command sets what is its own (linear output).
RendererOptions renderer_options(const CameraArguments& arguments, const CheckedArguments& checked,
                                 const ResolvedLighting& lighting);

}  // namespace flythrough
