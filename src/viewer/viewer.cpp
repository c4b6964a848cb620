// run_viewer (viewer.h): the window and event loop around a ViewerState (viewer_state.h) and, with
// --script, a ScriptRunner (script_runner.h). It calls no GL itself: drawing goes through src/render
// (SceneRenderer, OverlayRenderer, window_output.h).
#include "viewer/viewer.h"

#include "base/error.h"
#include "image/image.h"
#include "image/png_io.h"
#include "render/frame_view.h"
#include "render/overlay_renderer.h"
#include "render/render_target.h"
#include "render/window_output.h"
#include "viewer/glfw_window.h"
#include "viewer/hud.h"
#include "viewer/key_bindings.h"
#include "viewer/overlay_canvas.h"
#include "viewer/path_overlay.h"
#include "viewer/script_runner.h"
#include "viewer/viewer_state.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>
#include <chrono>
#include <deque>
#include <iostream>
#include <string>
#include <vector>

namespace flythrough {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

ViewerStateOptions state_options(const ViewerOptions& options) {
  return {options.scene.bounds, options.path, options.path_name, options.path_file, options.save_file, options.fps};
}

Status failure(std::string what) { return fail("", "", std::move(what)); }

// Where `name` is among `names`; -1 when it is not (the default materials: "").
int index_of(const std::vector<std::string>& names, const std::string& name) {
  const auto it = std::find(names.begin(), names.end(), name);
  return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}

class Viewer {
 public:
  Viewer(GlfwLibrary& display, ViewerOptions options, std::ostream& log)
      : options_(std::move(options)), log_(log), state_(state_options(options_), log), glfw_(&display) {
    if (options_.script)
      script_.emplace(std::move(*options_.script), options_.script_name, options_.script_wait_timeout_s);
    if (options_.checker) checks_.emplace(options_.checker, options_.check_interval_s);
  }

  Status run();

 private:
  Viewport viewport() const {
    const PixelSize size = window_->framebuffer_size();
    return {size.width, size.height, window_->content_scale()};
  }
  bool scripted() const { return script_.has_value(); }

  Status open_window();
  void install_callbacks();
  void install_mouse_callbacks();
  Status ensure_target(PixelSize size);
  Status draw_frame();
  void sync_environment_turn();
  Status sync_variant();
  Status write_pending_screenshots(PixelSize size);
  void build_overlay(OverlayCanvas& canvas, PixelSize size) const;
  double render_fps() const;
  Status write_screenshot(const std::string& file, PixelSize size);
  void update_held_keys(double dt);
  Status screenshot_warmup();
  void poll_events();
  void update_checks(bool wait);

  ViewerOptions options_;
  std::ostream& log_;
  ViewerState state_;
  std::optional<ScriptRunner> script_;
  std::optional<DiagnosticsWorker> checks_;  // after options_: destroyed (joined) before the scene it reads

  GlfwLibrary* glfw_;
  std::unique_ptr<GlfwWindow> window_;
  std::optional<SceneRenderer> renderer_;
  std::optional<RenderTarget> target_;
  std::optional<OverlayRenderer> overlay_;

  Clock::time_point last_watch_ = Clock::now();
  bool cursor_seen_ = false;
  std::deque<Clock::time_point> frame_times_;
  double draw_ms_ = 0;
  ScenePose pose_;  // kept to reuse its storage frame to frame
};

void Viewer::update_held_keys(double dt) {
  if (!state_.looking() || state_.mode() != CameraMode::Free || !(dt > 0)) return;
  GLFWwindow* w = window_->handle();
  auto down = [w](int key) { return glfwGetKey(w, key) == GLFW_PRESS ? 1.0 : 0.0; };
  const glm::dvec3 direction(down(GLFW_KEY_D) - down(GLFW_KEY_A), down(GLFW_KEY_E) - down(GLFW_KEY_Q),
                             down(GLFW_KEY_W) - down(GLFW_KEY_S));
  const bool fast = down(GLFW_KEY_LEFT_SHIFT) > 0 || down(GLFW_KEY_RIGHT_SHIFT) > 0;
  state_.fly(direction, fast, dt);
}

Status Viewer::open_window() {
  WindowOptions window_options;
  window_options.width = options_.width;
  window_options.height = options_.height;
  window_options.title = "flythrough view - " + options_.scene_name + " - " + options_.path_name;
  window_options.vsync = options_.vsync;
  auto window = GlfwWindow::create(*glfw_, window_options);
  if (!window) return fail(window.error());
  window_ = std::move(*window);
  auto renderer = SceneRenderer::create(*window_, options_.scene, options_.renderer);
  if (!renderer) return fail(renderer.error());
  renderer_ = std::move(*renderer);
  auto overlay = OverlayRenderer::create(*window_);
  if (!overlay) return fail(overlay.error());
  overlay_ = std::move(*overlay);
  const PixelSize fb = window_->framebuffer_size();
  log_ << "flythrough: view: " << window_->renderer_string() << " (OpenGL " << window_->version_string() << ") via "
       << window_->description() << ", " << fb.width << "x" << fb.height << ", " << options_.samples << "x MSAA\n";
  install_callbacks();
  return {};
}

void Viewer::install_callbacks() {
  GLFWwindow* w = window_->handle();
  glfwSetWindowUserPointer(w, this);
  glfwSetKeyCallback(w, [](GLFWwindow* window, int key, int, int action, int mods) {
    Viewer* v = static_cast<Viewer*>(glfwGetWindowUserPointer(window));
    if (action == GLFW_RELEASE || key == GLFW_KEY_UNKNOWN) return;
    if (action == GLFW_PRESS && v->script_) v->script_->key_received({key, mods});
    v->state_.press_key(key, mods, action == GLFW_REPEAT);
  });
  install_mouse_callbacks();
  glfwSetFramebufferSizeCallback(w, [](GLFWwindow* window, int, int) {
    static_cast<Viewer*>(glfwGetWindowUserPointer(window))->state_.mark_dirty();
  });
  glfwSetWindowRefreshCallback(
      w, [](GLFWwindow* window) { static_cast<Viewer*>(glfwGetWindowUserPointer(window))->state_.mark_dirty(); });
}

void Viewer::install_mouse_callbacks() {
  GLFWwindow* w = window_->handle();
  glfwSetMouseButtonCallback(w, [](GLFWwindow* window, int button, int action, int) {
    Viewer* v = static_cast<Viewer*>(glfwGetWindowUserPointer(window));
    // Where the pointer was when the button went down, in event order: glfwGetCursorPos asks the
    // X server for where it is now, which is later when events queue up.
    glm::dvec2 at = v->state_.cursor();
    if (!v->cursor_seen_) {
      double x = 0, y = 0;
      glfwGetCursorPos(window, &x, &y);
      at = glm::dvec2(x, y) * v->window_->content_scale();
    }
    v->state_.mouse_button(button, action == GLFW_PRESS, at, v->viewport());
  });
  glfwSetCursorPosCallback(w, [](GLFWwindow* window, double x, double y) {
    Viewer* v = static_cast<Viewer*>(glfwGetWindowUserPointer(window));
    v->cursor_seen_ = true;
    v->state_.cursor_moved(glm::dvec2(x, y) * v->window_->content_scale(), v->viewport());
  });
  glfwSetScrollCallback(w, [](GLFWwindow* window, double, double y) {
    static_cast<Viewer*>(glfwGetWindowUserPointer(window))->state_.scroll(y);
  });
}

Status Viewer::ensure_target(PixelSize size) {
  if (target_ && target_->width() == size.width && target_->height() == size.height) return {};
  target_.reset();
  auto target = RenderTarget::create(*window_, frame_target(size.width, size.height, options_.samples));
  if (!target) return fail(target.error());
  target_ = std::move(*target);
  return {};
}

double Viewer::render_fps() const {
  if (frame_times_.size() < 2) return 0;
  const double span = std::chrono::duration<double>(frame_times_.back() - frame_times_.front()).count();
  return span > 0 ? double(frame_times_.size() - 1) / span : 0;
}

void Viewer::build_overlay(OverlayCanvas& canvas, PixelSize size) const {
  if (state_.show_overlay()) {
    PathOverlayStyle style;
    style.axes_length = 0.006 * std::max(state_.editor().path().length(), 1e-9);
    style.line_width = 2;
    style.grid_fps = state_.playback().timeline().fps;
    const auto& diagnostics = state_.diagnostics();
    draw_path_overlay(canvas, state_.editor(), state_.path_camera(), state_.mode() == CameraMode::Free, style,
                      diagnostics ? &*diagnostics : nullptr);
  }
  double top = 10 * canvas.pixel_scale();
  if (state_.path_error()) {
    top += draw_panel(canvas, 10 * canvas.pixel_scale(), top,
                      {"path error: " + state_.path_error()->message(), "showing the last good path"}, kPanelText,
                      kErrorBackground) +
           6 * canvas.pixel_scale();
  }
  if (state_.show_hud()) {
    HudInfo info = state_.hud_info(render_fps(), draw_ms_);
    info.animations = options_.animation_label;
    draw_panel(canvas, 10 * canvas.pixel_scale(), top, hud_lines(info), kPanelText, kPanelBackground);
  }
  if (state_.show_help()) {
    const auto lines = help_lines();
    const glm::dvec2 box = panel_size(canvas, lines);
    draw_panel(canvas, std::max(0.0, 0.5 * (size.width - box.x)), std::max(0.0, 0.5 * (size.height - box.y)), lines,
               kPanelText, kHelpBackground);
  }
  if ((state_.show_hud() || state_.show_overlay() || state_.status_is_error()) && state_.status_showing(Clock::now()))
    draw_panel(canvas, 10 * canvas.pixel_scale(), -10 * canvas.pixel_scale(), {state_.status()}, kPanelText,
               state_.status_is_error() ? kErrorBackground : kPanelBackground);
}

Status Viewer::write_screenshot(const std::string& file, PixelSize size) {
  Result<Image> image = read_default_framebuffer(*window_, size.width, size.height);
  if (!image) return failure("screenshot " + file + ": " + image.error().message());
  // One image, not a sequence: the smallest file is worth the encoder's extra ~0.3 s.
  const Status written = write_png(file, *image, PngOptions{9, PngFilter::Adaptive, PngStrategy::Default});
  if (!written) return failure("screenshot: " + written.error().message());
  log_ << "flythrough: screenshot " << file << " (" << size.width << "x" << size.height << ", frame "
       << state_.playback().frame() << ", t " << state_.playback().time() << " s)\n"
       << std::flush;
  return {};
}

// Scripted and --screenshot runs stop at a failed screenshot; interactive ones show it.
Status Viewer::write_pending_screenshots(PixelSize size) {
  for (const std::string& file : state_.pending_screenshots()) {
    if (auto written = write_screenshot(file, size); !written) {
      if (scripted() || !options_.screenshot_file.empty()) return written;
      state_.message(written.error().message(), true);
    } else if (options_.screenshot_file.empty() && !scripted()) {
      state_.message("screenshot " + file);
    }
  }
  state_.pending_screenshots().clear();
  return {};
}

// The environment keys' turn on top of --environment-rotation (the renderer's options change only then).
void Viewer::sync_environment_turn() {
  const float wanted =
      options_.renderer.environment_options.rotation_deg + static_cast<float>(state_.environment_turn_deg());
  if (renderer_->options().environment_options.rotation_deg == wanted) return;
  RendererOptions changed = renderer_->options();
  changed.environment_options.rotation_deg = wanted;
  renderer_->set_options(changed);
}

// The M key's variant: the scene loaded again with it and a renderer made for it, so the frame is
// what `render --variant NAME` draws (the loader picks each primitive's material and its tangents).
// A scene that fails to load keeps the one shown, with the error on the status line.
Status Viewer::sync_variant() {
  const int wanted = state_.variant();
  const std::string name = wanted < 0 ? "" : state_.variant_names()[static_cast<std::size_t>(wanted)];
  if (!options_.load_variant || name == options_.variant) return {};
  Result<Scene> scene = options_.load_variant(name);
  if (!scene) {
    state_.message(scene.error().message(), true);
    state_.set_variants(state_.variant_names(), index_of(state_.variant_names(), options_.variant));
    return {};
  }
  auto renderer = SceneRenderer::create(*window_, *scene, renderer_->options());
  if (!renderer) return fail(renderer.error());
  renderer_ = std::move(*renderer);
  if (checks_) checks_->wait();  // a check in flight reads the scene replaced here
  options_.scene = std::move(*scene);
  options_.variant = name;
  return {};
}

Status Viewer::draw_frame() {
  const PixelSize size = window_->framebuffer_size();
  if (size.width <= 0 || size.height <= 0) return {};  // minimized
  if (Status current = window_->make_current(); !current) return current;
  if (auto made = ensure_target(size); !made) return made;
  const auto start = Clock::now();
  if (!options_.animation.empty()) {  // the scene moves with the timeline: playing, scrubbing, stepping
    evaluate_pose(options_.scene, options_.animation, state_.playback().time(), pose_);
    renderer_->set_pose(pose_);
  }
  if (renderer_->options().shadows.enabled != state_.shadows()) {
    RendererOptions changed = renderer_->options();
    changed.shadows.enabled = state_.shadows();
    renderer_->set_options(changed);
  }
  sync_environment_turn();
  if (Status switched = sync_variant(); !switched) return switched;
  if (Status drawn = renderer_->draw(*target_, state_.current_view()); !drawn) return drawn;
  OverlayCanvas canvas(ScreenProjector(state_.current_view(), size.width, size.height, state_.overlay_near()),
                       window_->content_scale());
  build_overlay(canvas, size);
  if (!canvas.triangles().empty()) {
    target_->bind();
    overlay_->draw(canvas.triangles(), size.width, size.height);
  }
  target_->resolve();
  blit_to_default_framebuffer(*target_);
  if (auto written = write_pending_screenshots(size); !written) return written;
  window_->swap_buffers();
  draw_ms_ = 1000 * seconds_since(start);
  frame_times_.push_back(Clock::now());
  while (frame_times_.size() > 30) frame_times_.pop_front();
  return {};
}

// Before a --screenshot: the HUD reports the draw time and rate of earlier frames, so two are drawn
// first for it to have real ones (the first includes compiling the shaders).
Status Viewer::screenshot_warmup() {
  for (int i = 0; i < 2 && state_.show_hud(); ++i)
    if (Status drawn = draw_frame(); !drawn) return drawn;
  state_.pending_screenshots().push_back(options_.screenshot_file);
  const PixelSize size = window_->framebuffer_size();
  if (size.width != options_.width || size.height != options_.height)
    log_ << "flythrough: warning: the window system gave a " << size.width << "x" << size.height
         << " framebuffer for the " << options_.width << "x" << options_.height
         << " asked; the screenshot has its size\n";
  return {};
}

// Drawing continuously: poll. A script waiting: wake often. Idle: wake for the file watch.
void Viewer::poll_events() {
  if (state_.playback().playing() || state_.drag() || state_.dirty() || state_.looking()) glfwPollEvents();
  else if (script_ && script_->running()) glfwWaitEventsTimeout(0.01);
  else glfwWaitEventsTimeout(state_.controls().watch_interval_s);
}

// Takes a finished check and starts one for the path as edited when the HUD, overlay, J or a script want
// it; `wait`: until that check is done (a --screenshot shows its result).
void Viewer::update_checks(bool wait) {
  if (!checks_) return;
  if (state_.checks_wanted())
    checks_->update(state_.editor().path(), options_.scene, state_.editor().revision(), Clock::now());
  if (wait) checks_->wait();
  if (!checks_->poll()) return;
  if (checks_->error()) state_.message("check: " + checks_->error()->message(), true);
  else if (checks_->latest()) state_.set_diagnostics(*checks_->latest(), checks_->latest_revision());
}

Status Viewer::run() {
  if (Status opened = open_window(); !opened) return opened;
  state_.set_show_overlay(options_.overlay);
  state_.set_show_hud(options_.hud);
  state_.set_shadows(options_.renderer.shadows.enabled);
  if (options_.load_variant)
    state_.set_variants(options_.scene.variants, index_of(options_.scene.variants, options_.variant));
  state_.start_watching();
  const bool screenshot_run = !options_.screenshot_file.empty();
  if (options_.start_frame) state_.playback().go_to_frame(*options_.start_frame);
  else state_.playback().set_playing(!scripted() && !screenshot_run);
  if (screenshot_run) {
    update_checks(true);
    if (Status warm = screenshot_warmup(); !warm) return warm;
  }
  auto last = Clock::now();
  const auto finished = [&] { return script_ && script_->finished(); };
  while (!window_->should_close() && !state_.close_requested() && !finished()) {
    if (options_.stop != nullptr && options_.stop->load() != 0) break;
    const bool was_playing = state_.playback().playing();  // time starts to run only after Space
    poll_events();
    const auto now = Clock::now();
    const double dt = std::chrono::duration<double>(now - last).count();
    last = now;
    update_held_keys(dt);
    if (state_.playback().playing()) {
      if (was_playing) state_.playback().advance(dt);
      state_.mark_dirty();
    }
    if (state_.watching() &&
        std::chrono::duration<double>(now - last_watch_).count() >= state_.controls().watch_interval_s) {
      last_watch_ = now;
      state_.check_watch();
    }
    state_.expire_status(now);
    update_checks(false);
    if (script_ && !script_->step(state_, viewport())) break;
    if (state_.take_dirty() || !state_.pending_screenshots().empty()) {
      if (Status drawn = draw_frame(); !drawn) return drawn;
      if (screenshot_run) break;
    }
  }
  if (finished()) {
    return *script_->finished();
  }
  if (state_.editor().modified()) log_ << "flythrough: note: unsaved edits of the path were not saved\n";
  return {};
}

}  // namespace

Status run_viewer(GlfwLibrary& display, ViewerOptions options, std::ostream& log) {
  Viewer viewer(display, std::move(options), log);
  return viewer.run();
}

}  // namespace flythrough
