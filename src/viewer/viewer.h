// The interactive viewer behind `flythrough view`: opens a resizable, HiDPI-aware GLFW window and
// plays the fly-through in real time. Each frame is drawn exactly as `render` draws it, by the same
// SceneRenderer into a RenderTarget of the same size and sample count, from the same camera
// (CameraPath::at(k / fps)) and scene pose (evaluate_pose at k / fps), then blitted to the window; the overlay and
// HUD are drawn over it only
// when shown. Keys and mouse are listed in help_lines() (key_bindings.h) and README.md.
//
//   ViewerOptions options;
//   options.scene = std::move(scene);
//   options.path = spec;                       // initial path; path_file is watched and reloaded
//   options.path_file = "tour.json";
//   options.start_frame = 200;                 // paused at frame 200
//   options.screenshot_file = "shot.png";      // ... write what the window shows and exit
//   auto display = GlfwLibrary::init();        // fails when there is no display: say so apart
//   if (!display) return no_display(display.error());
//   Status viewed = run_viewer(**display, std::move(options), std::cerr);
//
// Two steps, so the one failure a caller words differently (no display: `render` works without
// one) is the failure of its own call, and each step returns the one error shape (base/error.h).
#pragma once

#include "base/error.h"
#include "motion/path_spec.h"
#include "render/render_target.h"
#include "render/scene_renderer.h"
#include "scene/animate.h"
#include "scene/scene.h"
#include "viewer/glfw_window.h"
#include "viewer/path_diagnostics.h"
#include "viewer/view_script.h"

#include <atomic>
#include <functional>
#include <iosfwd>
#include <optional>
#include <string>

namespace flythrough {

struct ViewerOptions {
  Scene scene;
  std::string scene_name;        // for the title and messages
  AnimationSelection animation;  // what plays, posed at the timeline's time (render's frame loop rule)
  std::string animation_label;   // for the HUD: "Walk, Run"; empty: no line
  PathSpec path;                 // valid; what the viewer starts with
  std::string path_name;         // for the title and HUD
  std::string path_file;         // watched (4 polls/s) and reloaded on change and on R; empty: none
  std::string save_file;         // where Ctrl+S and `save` write (format v1)
  std::optional<double> fps;     // the frame grid's rate; default: the path's
  int width = kDefaultFrameWidth, height = kDefaultFrameHeight;  // framebuffer pixels
  int samples = kDefaultSamples;                                 // MSAA of the RenderTarget, as `render --samples`
  RendererOptions renderer;
  // KHR_materials_variants: `scene` drawn with variant `variant` ("" = the default materials), and
  // how to load it with another (M; the scene's names are Scene::variants); empty: no switching.
  std::string variant;
  std::function<Result<Scene>(const std::string& variant)> load_variant;
  std::optional<int> start_frame;  // start paused at this frame of the grid (else play from 0)
  std::string screenshot_file;     // write the first frame shown to this PNG and exit
  bool overlay = false, hud = false;
  // `flythrough check` of the path as edited, for the HUD, the overlay's finding strokes and J; re-run on
  // its own thread at most once per check_interval_s while the path changes. Empty: no checks.
  PathChecker checker;
  double check_interval_s = 0.25;
  std::optional<ViewScript> script;
  std::string script_name;
  double script_wait_timeout_s = 30;  // wait-key / wait-reload give up (exit 1) after this
  bool vsync = true;
  const std::atomic<int>* stop = nullptr;  // non-zero (a signal number): close the window
};

// Opens the window on `display` (GlfwLibrary::init's) and runs until the window closes, the script
// quits or fails, a screenshot run is done or *stop is set. Progress and problems go to `log` as
// "flythrough: ..." lines; the error (a window, GL, draw, screenshot or script failure) is one line.
Status run_viewer(GlfwLibrary& display, ViewerOptions options, std::ostream& log);

}  // namespace flythrough
