// `flythrough view [SCENE] [PATH]`: the interactive viewer (src/viewer/viewer.h). Inputs are read and
// checked by the resolver `render` uses (render_inputs.h; exit 2 on bad input, before any window
// opens); then the window plays the fly-through. `--frames K --screenshot OUT.png` shows frame K
// paused, writes what the window shows and exits: the frame equals `render --frames K` at the same
// size and samples.
#include "app/camera_options.h"
#include "app/check_report.h"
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
  CameraArguments camera;                 // the options view shares with render (camera_options.h)
  std::optional<int> frame;               // --frames K
  std::optional<int> frame_old_spelling;  // --frame K
  std::string screenshot;
  bool overlay = false;
  bool hud = false;
  std::string script;
  std::string save_as;
  bool no_vsync = false;
  CheckLimits limits;  // the findings the HUD and the overlay show
};

// The frame the window starts at: --frames K, else --frame K (its first spelling), else none.
std::optional<int> start_frame(const ViewOptions& options) {
  return options.frame ? options.frame : options.frame_old_spelling;
}

// The viewer's settings from the resolved inputs and the options.
ViewerOptions viewer_options(const ViewOptions& options, const CheckedArguments& arguments, LoadedInputs&& inputs,
                             std::optional<ViewScript>&& script, const ResolvedLighting& lighting) {
  const InputFiles files = inputs.files;  // as their content says, not as given
  ViewerOptions viewer;
  viewer.scene = std::move(inputs.scene);
  viewer.scene_name = files.scene_file.empty() ? kDefaultSceneName : files.scene_file;
  if (!inputs.animation.empty()) viewer.animation_label = describe_animations(viewer.scene, inputs.animation);
  viewer.animation = std::move(inputs.animation);
  viewer.path = inputs.path.spec();
  viewer.path_name = inputs.path_name;
  viewer.path_file = files.path_file;
  const CameraArguments& camera = options.camera;
  viewer.variant = camera.variant;
  if (!files.scene_file.empty() && !viewer.scene.variants.empty()) {
    viewer.load_variant = [file = files.scene_file, index = camera.scene_index,
                           outside = camera.allow_outside_links](const std::string& variant) {
      return load_render_scene(file, index, true, outside, variant);
    };
  }
  viewer.save_file = !options.save_as.empty()   ? options.save_as
                     : !files.path_file.empty() ? files.path_file
                                                : "view.path.json";
  viewer.fps = camera.fps;
  viewer.width = arguments.size.width;
  viewer.height = arguments.size.height;
  viewer.samples = camera.samples;
  viewer.renderer = renderer_options(camera, arguments, lighting);
  viewer.start_frame = start_frame(options);
  if (!options.screenshot.empty() && !viewer.start_frame) viewer.start_frame = 0;
  viewer.screenshot_file = options.screenshot;
  viewer.overlay = options.overlay;
  viewer.hud = options.hud;
  viewer.script = std::move(script);
  viewer.script_name = options.script;
  viewer.vsync = !options.no_vsync;
  viewer.checker =
      view_path_checker(viewer.animation, camera.fps, double(viewer.width) / viewer.height, options.limits);
  viewer.stop = &received_signal();
  return viewer;
}

int run_view(const ViewOptions& options) {
  const auto arguments = check_camera_arguments(options.camera, CameraOptionsFor::View);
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
  auto inputs = load_inputs(arguments->files, load_options(options.camera, *arguments));
  if (!inputs) {
    std::cerr << "flythrough: " << inputs.error().message() << "\n";
    return kExitBadInput;
  }
  const auto lighting =
      resolve_lighting(options.camera.lighting, arguments->background, path_file_environment(*inputs));
  if (!lighting) {
    std::cerr << "flythrough: " << lighting.error().message() << "\n";
    return kExitBadInput;
  }
  const int frames = inputs->frame_count;
  const std::optional<int> start = start_frame(options);
  if (start && *start >= frames) {
    std::cerr << "flythrough: " << (options.frame ? "--frames " : "--frame ") << *start << ": the path has " << frames
              << " frames (0.." << frames - 1 << ") at " << inputs->fps << " fps\n";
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
    viewed = run_viewer(
        **display, viewer_options(options, *arguments, std::move(*inputs), std::move(script), *lighting), std::cerr);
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
  CLI::App* sub = app.add_subcommand(
      "view", "Play the fly-through in a window; inspect and edit the path (H in the window lists the keys)");
  sub->formatter(std::make_shared<UsageLine>("flythrough view [SCENE] [PATH] [OPTIONS]"));
  add_camera_options(sub, o->camera, CameraOptionsFor::View);
  in_option_group(sub, "Window", [&] {
    // --frames as on render, naming the one frame a window starts at; --frame, its first spelling,
    // still works (hidden from the help; --frames wins if both are given) and messages name the
    // spelling given.
    sub->add_option("--frames", o->frame, "Start paused at frame K of the render frame grid")
        ->check(integer_in(0, 1 << 30));
    auto* shot = sub->add_option("--screenshot", o->screenshot,
                                 "Write what the window shows (frame --frames, default 0) to this PNG and exit");
    sub->add_flag("--overlay", o->overlay, "Show the path overlay (P)");
    sub->add_flag("--hud", o->hud, "Show the HUD (I)");
    auto* script =
        sub->add_option("--script", o->script, "Run the viewer commands in FILE (see src/viewer/view_script.h)");
    script->excludes(shot);
    sub->add_option("--save-as", o->save_as, "Where Ctrl+S writes the path (default: PATH, else view.path.json)");
    sub->add_flag("--no-vsync", o->no_vsync, "Draw as fast as possible instead of at the display's rate");
  });
  in_option_group(sub, "Check (the HUD, the overlay's strokes and J show flythrough check's findings)",
                  [&] { add_check_limit_options(sub, o->limits); });
  sub->add_option("--frame", o->frame_old_spelling, "Start paused at frame K (the old spelling of --frames)")
      ->check(integer_in(0, 1 << 30))
      ->group("");
  add_examples(sub, {{"flythrough view", "the embedded default fly-through"},
                     {"flythrough view model.glb my.json", "edit my.json: Tab selects a knot, Ctrl+S saves"},
                     {"flythrough view model.glb --frames 120 --screenshot shot.png", "one frame to a PNG"}});
  sub->callback([&command, o] { command.run = [o] { return run_view(*o); }; });
}

}  // namespace flythrough
