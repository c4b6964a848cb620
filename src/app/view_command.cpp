// `flythrough view [SCENE] [PATH]`: the interactive viewer (src/viewer/viewer.h). Inputs are read and
// checked by the resolver `render` uses (render_inputs.h; exit 2 on bad input, before any window
// opens); then the window plays the fly-through. `--frame K --screenshot OUT.png` shows frame K paused, writes what
// the window shows and exits: the frame equals `render --frames K` at the same size and samples.
#include "app/arc_length_option.h"
#include "app/command.h"
#include "app/default_assets.h"
#include "app/exit_codes.h"
#include "app/lighting_options.h"
#include "app/option_checks.h"
#include "app/render_inputs.h"
#include "app/signals.h"

#include "motion/camera_path.h"
#include "viewer/view_script.h"
#include "viewer/viewer.h"

#include <csignal>
#include <iostream>
#include <variant>

namespace flythrough {

namespace {

struct ViewOptions {
  std::vector<std::string> inputs;
  std::string size = "1280x720";
  int samples = 4;
  std::string background = "grey";
  std::string arc_length;
  std::vector<std::string> animations;
  float exposure = 1.0f;
  std::string shadows = "on";
  std::string point_shadows = "on";
  int scene_index = -1;
  std::string variant;
  std::optional<double> fps;
  std::optional<int> frame;
  std::string screenshot;
  bool overlay = false;
  bool allow_outside_links = false;
  bool hud = false;
  std::string script;
  std::string save_as;
  bool no_vsync = false;
  LightingArguments lighting;
};

// The viewer's settings from the resolved inputs and the options.
ViewerOptions viewer_options(const ViewOptions& options, const CheckedArguments& arguments, LoadedInputs&& inputs,
                             std::optional<ViewScript>&& script, const ResolvedLighting& lighting) {
  const InputFiles& files = arguments.files;
  ViewerOptions viewer;
  viewer.scene = std::move(inputs.scene);
  viewer.scene_name = files.scene_file.empty() ? kDefaultSceneName : files.scene_file;
  if (!inputs.animation.empty()) viewer.animation_label = describe_animations(viewer.scene, inputs.animation);
  viewer.animation = std::move(inputs.animation);
  viewer.path = inputs.path.spec();
  viewer.path_name = inputs.path_name;
  viewer.path_file = files.path_file;
  viewer.variant = options.variant;
  if (!files.scene_file.empty() && !viewer.scene.variants.empty()) {
    viewer.load_variant = [file = files.scene_file, index = options.scene_index,
                           outside = options.allow_outside_links](const std::string& variant) {
      return load_render_scene(file, index, true, outside, variant);
    };
  }
  viewer.save_file = !options.save_as.empty() ? options.save_as
                     : !files.path_file.empty() ? files.path_file
                                                : "view.path.json";
  viewer.fps = options.fps;
  viewer.width = arguments.size.width;
  viewer.height = arguments.size.height;
  viewer.samples = options.samples;
  viewer.renderer.background_srgb = arguments.background.color;
  viewer.renderer.exposure = options.exposure;
  apply_lighting(lighting, viewer.renderer);
  viewer.renderer.shadows.enabled = options.shadows == "on";
  viewer.renderer.shadows.point_lights = options.point_shadows == "on";
  viewer.start_frame = options.frame;
  if (!options.screenshot.empty() && !viewer.start_frame) viewer.start_frame = 0;
  viewer.screenshot_file = options.screenshot;
  viewer.overlay = options.overlay;
  viewer.hud = options.hud;
  viewer.script = std::move(script);
  viewer.script_name = options.script;
  viewer.vsync = !options.no_vsync;
  viewer.stop = &received_signal();
  return viewer;
}

int run_view(const ViewOptions& options) {
  const auto arguments = check_arguments({options.inputs, options.size, options.background, true, options.arc_length});
  if (!arguments) {
    std::cerr << "flythrough: " << arguments.error().message() << "\n";
    return kExitBadInput;
  }
  std::optional<ViewScript> script;
  if (!options.script.empty()) {
    auto loaded = load_view_script(options.script);
    if (!loaded) {
      std::cerr << "flythrough: " << loaded.error().message() << "\n";
      return kExitBadInput;
    }
    script = std::move(*loaded);
  }
  const LoadOptions load{options.scene_index, options.fps, false, arguments->arc_length,
                         options.allow_outside_links, double(arguments->size.width) / arguments->size.height,
                         options.animations, options.variant};
  auto inputs = load_inputs(arguments->files, load);
  if (!inputs) {
    std::cerr << "flythrough: " << inputs.error().message() << "\n";
    return kExitBadInput;
  }
  const auto lighting = resolve_lighting(options.lighting, arguments->background, path_file_environment(*inputs));
  if (!lighting) {
    std::cerr << "flythrough: " << lighting.error().message() << "\n";
    return kExitBadInput;
  }
  const int frames = inputs->frame_count;
  if (options.frame && *options.frame >= frames) {
    std::cerr << "flythrough: --frame " << *options.frame << ": the path has " << frames << " frames (0.."
              << frames - 1 << ") at " << inputs->fps << " fps\n";
    return kExitBadInput;
  }

  Status viewed;
  {
    SignalCapture capture;  // around the window system's whole life, from init to terminate
    auto display = GlfwLibrary::init();
    if (!display) {
      std::cerr << "flythrough: view: no display to open a window on (" << display.error().message()
                << "); `flythrough render` renders the frames offscreen without one\n";
      return kExitRuntime;
    }
    viewed = run_viewer(**display, viewer_options(options, *arguments, std::move(*inputs), std::move(script), *lighting),
                        std::cerr);
  }
  if (!viewed) {
    std::cerr << "flythrough: view: " << viewed.error().message() << "\n";
    return kExitRuntime;
  }
  if (received_signal().load() == SIGINT) return kExitInterrupted;
  if (received_signal().load() == SIGTERM) return kExitTerminated;
  return kExitOk;
}

}  // namespace

void add_view_command(CLI::App& app, Command& command) {
  auto o = std::make_shared<ViewOptions>();
  CLI::App* sub = app.add_subcommand("view", "Play the fly-through in a window; inspect and edit the path (H in the window lists the keys)");
  sub->formatter(std::make_shared<UsageLine>("flythrough view [SCENE] [PATH] [OPTIONS]"));
  sub->add_option("inputs", o->inputs, "[SCENE.gltf|.glb] [PATH.json]; none: the embedded default scene and path; a scene alone: an orbit around it")
      ->expected(0, 2);
  sub->add_option("--size", o->size, "Framebuffer size WIDTHxHEIGHT (pixels; on HiDPI the window is smaller in screen units)")
      ->capture_default_str();
  sub->add_option("--samples", o->samples, "MSAA samples per pixel, as render --samples (1 = off)")
      ->check(integer_in(1, 16))->capture_default_str();
  sub->add_option("--background", o->background, "environment, blurred (the environment, rough), grey, black, white, #RRGGBB or R,G,B")->capture_default_str();
  add_lighting_options(sub, o->lighting);
  sub->add_option("--arc-length", o->arc_length, kArcLengthOptionHelp);
  sub->add_option("--exposure", o->exposure, "Linear exposure multiplier before tone mapping")
      ->check(positive_number())->capture_default_str();
  sub->add_option("--animation", o->animations, kAnimationOptionHelp);
  sub->add_option("--shadows", o->shadows, "Shadow maps of directional, spot and point lights and the default key light (key G toggles)")
      ->check(CLI::IsMember({"on", "off"}))->capture_default_str();
  sub->add_option("--point-shadows", o->point_shadows, "With --shadows on: point lights cast too (off: only directional and spot lights)")
      ->check(CLI::IsMember({"on", "off"}))->capture_default_str();
  sub->add_option("--scene", o->scene_index, "Which scene of the glTF file (default: its default scene)")
      ->check(integer_in(0, 1 << 30));
  sub->add_option("--variant", o->variant, "KHR_materials_variants variant to draw (default: the default materials)")
      ->check(non_empty("leave --variant out for the default materials"));
  sub->add_option("--fps", o->fps, "Frame rate of the frame grid (default: the path's fps, else 30)")->check(positive_number());
  sub->add_option("--frame", o->frame, "Start paused at frame K of the render frame grid")->check(integer_in(0, 1 << 30));
  auto* shot = sub->add_option("--screenshot", o->screenshot, "Write what the window shows (frame --frame, default 0) to this PNG and exit");
  sub->add_flag("--overlay", o->overlay, "Show the path overlay (P)");
  sub->add_flag("--allow-outside-links", o->allow_outside_links, "Follow symbolic links in the scene folder that lead out of it");
  sub->add_flag("--hud", o->hud, "Show the HUD (I)");
  auto* script = sub->add_option("--script", o->script, "Run the viewer commands in FILE (see src/viewer/view_script.h)");
  script->excludes(shot);
  sub->add_option("--save-as", o->save_as, "Where Ctrl+S writes the path (default: PATH, else view.path.json)");
  sub->add_flag("--no-vsync", o->no_vsync, "Draw as fast as possible instead of at the display's rate");
  sub->callback([&command, o] { command.run = [o] { return run_view(*o); }; });
}

}  // namespace flythrough
