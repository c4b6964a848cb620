#include "viewer/viewer.h"

#include "image/atomic_file.h"
#include "image/image.h"
#include "image/png_io.h"
#include "motion/camera_path.h"
#include "pathfile/path_file.h"
#include "render/render_target.h"
#include "viewer/file_watch.h"
#include "viewer/free_camera.h"
#include "viewer/glfw_window.h"
#include "viewer/overlay_canvas.h"
#include "viewer/overlay_renderer.h"
#include "viewer/path_editor.h"
#include "viewer/path_overlay.h"
#include "viewer/playback.h"
#include "viewer/screen_projection.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <iostream>
#include <variant>

namespace flythrough {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// The camera `render` uses for a path sample (render_command.cpp), so frames match.
ViewCamera path_view(const CameraSample& camera) {
  return ViewCamera{camera.position, camera.frame.forward, camera.frame.up, camera.fov_deg};
}

enum class CameraMode { Path, Free };

// What a left-button drag moves.
struct DragTarget {
  int knot = -1;
  std::optional<TangentHandle> handle;  // none: the knot itself
  glm::dvec3 plane_point{0};            // the dragged point where the drag started
  glm::dvec3 plane_normal{0, 0, 1};     // the view direction then: the plane faces the camera
  glm::dvec3 grab_offset{0};            // hit point minus the dragged point, so it does not jump
};

enum class ScriptWait { None, Time, Key, Reload, Screenshot };

// Settings of the interaction, one place for the numbers.
struct Controls {
  double look_degrees_per_pixel = 0.15;
  double scrub_seconds = 1.0;
  double fly_speed = 0.1;          // free-camera speed in move scales per second (see move_scale)
  double fast_factor = 4;          // Shift
  double nudge = 0.005;            // Ctrl+arrow knot step in move scales (Shift: 10x)
  double pick_radius_pixels = 10;  // how near a click must be to a knot or handle (times content scale)
  double message_seconds = 4;
  double watch_interval_s = 0.25;  // path file polls: 4 a second
};

class Viewer {
 public:
  Viewer(ViewerOptions options, std::ostream& log)
      : options_(std::move(options)), log_(log), editor_(options_.path),
        playback_(timeline_for(editor_.path())) {}

  ViewerOutcome run();

 private:
  PlaybackTimeline timeline_for(const CameraPath& path) const {
    return {path.duration(), options_.fps.value_or(path.fps()), path.closed()};
  }
  double scene_radius() const;
  // The distance unit of flying and nudging: the scene's radius, but no more than half the path's
  // length, so a huge ground plane does not make a walk-through path's edits coarse.
  double move_scale() const { return std::min(scene_radius(), 0.5 * editor_.path().length()); }
  glm::dvec3 scene_center() const;
  CameraSample path_camera() const { return editor_.path().at(playback_.time()); }
  ViewCamera current_view() const {
    return mode_ == CameraMode::Path ? path_view(path_camera()) : free_camera_.view();
  }

  bool open_window(ViewerOutcome* outcome);
  void install_callbacks();
  bool ensure_target(PixelSize size, std::string* error);
  bool draw_frame(std::string* error);
  void build_overlay(OverlayCanvas& canvas, PixelSize size) const;
  bool write_screenshot(const std::string& file, PixelSize size, std::string* error);

  // Input: every path from keys, mouse and script goes through these.
  void on_key(int key, int mods, bool repeat);
  void on_mouse_button(int button, bool pressed, glm::dvec2 pixel, int mods);
  void on_cursor(glm::dvec2 pixel);
  void on_scroll(double offset);
  void update_held_keys(double dt);

  void message(const std::string& text, bool error = false);
  bool apply(const EditResult& result);
  bool require_editing();
  void edited();
  void toggle_camera();
  void toggle_orbit();
  void enter_free_camera();
  bool save(const std::string& file);
  void reload(const char* why);
  void nudge(const glm::dvec3& axis, int mods);

  bool step_script();
  bool run_command(const ScriptCommand& command, std::string* error);
  void fail_script(const ScriptCommand& command, const std::string& why);

  ViewerOptions options_;
  std::ostream& log_;
  Controls controls_;
  PathEditor editor_;
  Playback playback_;
  CameraMode mode_ = CameraMode::Path;
  FreeCameraMode last_free_mode_ = FreeCameraMode::Fly;
  FreeCamera free_camera_;
  bool free_camera_placed_ = false;
  bool show_overlay_ = false, show_hud_ = false, show_help_ = false;
  bool dirty_ = true;
  bool quit_armed_ = false;

  std::unique_ptr<GlfwLibrary> glfw_;
  std::unique_ptr<GlfwWindow> window_;
  std::optional<SceneRenderer> renderer_;
  std::optional<RenderTarget> target_;
  std::optional<OverlayRenderer> overlay_;

  FileWatch watch_;
  Clock::time_point last_watch_ = Clock::now();
  int reloads_ = 0;
  std::string path_error_;
  std::string status_;
  bool status_is_error_ = false;
  Clock::time_point status_until_ = Clock::now();

  std::optional<DragTarget> drag_;
  bool looking_ = false;
  glm::dvec2 cursor_{0};  // framebuffer pixels
  bool cursor_seen_ = false;

  std::deque<Clock::time_point> frame_times_;
  double draw_ms_ = 0;

  std::vector<std::string> pending_screenshots_;
  size_t pc_ = 0;
  ScriptWait wait_ = ScriptWait::None;
  Clock::time_point wait_start_ = Clock::now();
  double wait_seconds_ = 0;
  int wait_reloads_ = 0;
  std::vector<KeyChord> received_keys_;  // window-system key presses not yet consumed by wait-key
  std::optional<ViewerOutcome> finished_;
};

double Viewer::scene_radius() const {
  const Aabb& b = options_.scene.bounds;
  if (!b.empty()) {
    const double r = 0.5 * glm::length(glm::dvec3(b.max) - glm::dvec3(b.min));
    if (r > 0) return r;
  }
  return std::max(1e-3, 0.5 * editor_.path().length());
}

glm::dvec3 Viewer::scene_center() const {
  const Aabb& b = options_.scene.bounds;
  return b.empty() ? glm::dvec3(0) : 0.5 * (glm::dvec3(b.min) + glm::dvec3(b.max));
}

void Viewer::message(const std::string& text, bool error) {
  status_ = text;
  status_is_error_ = error;
  status_until_ = Clock::now() + std::chrono::milliseconds(int(controls_.message_seconds * 1000));
  log_ << "flythrough: " << text << "\n" << std::flush;
  dirty_ = true;
}

bool Viewer::apply(const EditResult& result) {
  message(result.message, !result.ok);
  if (result.ok) edited();
  return result.ok;
}

void Viewer::edited() {
  playback_.set_timeline(timeline_for(editor_.path()));
  dirty_ = true;
}

bool Viewer::require_editing() {
  if (mode_ == CameraMode::Free) return true;
  message("editing works in the free camera: press C");
  return false;
}

void Viewer::enter_free_camera() {
  // The first time from where the path camera is; later back where the free camera was left.
  if (!free_camera_placed_) {
    const CameraSample c = path_camera();
    free_camera_ = FreeCamera::from_pose(c.position, c.frame.forward, c.fov_deg, editor_.spec().orientation.up);
    free_camera_placed_ = true;
  }
  mode_ = CameraMode::Free;
}

void Viewer::toggle_camera() {
  if (mode_ == CameraMode::Free) {
    last_free_mode_ = free_camera_.mode();
    editor_.end_drag();
    drag_.reset();
    mode_ = CameraMode::Path;
    message("camera: path");
    return;
  }
  enter_free_camera();
  if (last_free_mode_ == FreeCameraMode::Orbit && free_camera_.mode() != FreeCameraMode::Orbit)
    free_camera_.set_orbit(scene_center());
  message(std::string("camera: ") + (last_free_mode_ == FreeCameraMode::Orbit ? "orbit" : "free"));
}

void Viewer::toggle_orbit() {
  if (mode_ == CameraMode::Path) {
    enter_free_camera();
    if (free_camera_.mode() != FreeCameraMode::Orbit) free_camera_.set_orbit(scene_center());
  } else if (free_camera_.mode() == FreeCameraMode::Orbit) {
    free_camera_.set_fly();
  } else {
    free_camera_.set_orbit(scene_center());
  }
  message(std::string("camera: ") + (free_camera_.mode() == FreeCameraMode::Orbit ? "orbit" : "free"));
}

bool Viewer::save(const std::string& file) {
  const IoStatus written = write_file_atomically(file, write_path_json(editor_.spec()));
  if (!written.ok()) {
    message("save failed: " + written.error, true);
    return false;
  }
  editor_.mark_saved();
  std::error_code ec;
  if (watch_.active() && std::filesystem::equivalent(watch_.file(), file, ec)) watch_.acknowledge();
  if (!watch_.active()) {
    // The embedded or orbit path now has a file: watch and reload that from here on.
    options_.path_file = file;
    options_.path_name = file;
    watch_ = FileWatch(file);
  }
  message("saved " + file);
  return true;
}

void Viewer::reload(const char* why) {
  ++reloads_;
  if (options_.path_file.empty()) {
    message("nothing to reload: the path is not from a file (save it with Ctrl+S first)");
    return;
  }
  PathResult result = load_path_file(options_.path_file);
  if (const auto* error = std::get_if<PathError>(&result)) {
    path_error_ = error->message();
    log_ << "flythrough: " << path_error_ << " (keeping the last good path)\n" << std::flush;
    dirty_ = true;
    return;
  }
  const auto& parsed = std::get<ParsedPath>(result);
  for (const auto& w : parsed.warnings) log_ << "flythrough: warning: " << w << "\n";
  try {
    const bool discarded = editor_.modified();
    editor_.reset(parsed.spec);
    path_error_.clear();
    edited();
    message(std::string("reloaded ") + options_.path_file + " (" + why + ")" +
            (discarded ? "; unsaved edits discarded" : ""));
  } catch (const std::invalid_argument& e) {
    path_error_ = options_.path_file + ": (root): " + e.what();
    log_ << "flythrough: " << path_error_ << " (keeping the last good path)\n" << std::flush;
  }
  dirty_ = true;
}

void Viewer::nudge(const glm::dvec3& axis, int mods) {
  if (!require_editing()) return;
  if (!editor_.selection()) {
    message("no knot selected: click one or press Tab");
    return;
  }
  const double step = controls_.nudge * move_scale() * ((mods & GLFW_MOD_SHIFT) ? 10 : 1);
  apply(editor_.translate_knot(*editor_.selection(), axis * step));
}

void Viewer::on_key(int key, int mods, bool repeat) {
  const bool ctrl = (mods & GLFW_MOD_CONTROL) != 0, shift = (mods & GLFW_MOD_SHIFT) != 0;
  dirty_ = true;
  if (key != GLFW_KEY_ESCAPE) quit_armed_ = false;
  // Keys that repeat while held.
  switch (key) {
    case GLFW_KEY_LEFT:
      if (ctrl) nudge({-1, 0, 0}, mods);
      else playback_.step_frames(-1);
      return;
    case GLFW_KEY_RIGHT:
      if (ctrl) nudge({1, 0, 0}, mods);
      else playback_.step_frames(1);
      return;
    case GLFW_KEY_UP:
      if (ctrl) nudge({0, 0, -1}, mods);
      return;
    case GLFW_KEY_DOWN:
      if (ctrl) nudge({0, 0, 1}, mods);
      return;
    case GLFW_KEY_PAGE_UP:
      if (ctrl) nudge({0, 1, 0}, mods);
      return;
    case GLFW_KEY_PAGE_DOWN:
      if (ctrl) nudge({0, -1, 0}, mods);
      return;
    case GLFW_KEY_LEFT_BRACKET: playback_.scrub(-controls_.scrub_seconds); return;
    case GLFW_KEY_RIGHT_BRACKET: playback_.scrub(controls_.scrub_seconds); return;
    default: break;
  }
  if (repeat) return;
  // While the right button is held, letters fly the camera (update_held_keys) instead.
  if (looking_ && (key == GLFW_KEY_W || key == GLFW_KEY_A || key == GLFW_KEY_S || key == GLFW_KEY_D ||
                   key == GLFW_KEY_Q || key == GLFW_KEY_E))
    return;
  switch (key) {
    case GLFW_KEY_SPACE: playback_.toggle_playing(); return;
    case GLFW_KEY_EQUAL:
    case GLFW_KEY_KP_ADD: playback_.faster(); return;
    case GLFW_KEY_MINUS:
    case GLFW_KEY_KP_SUBTRACT: playback_.slower(); return;
    case GLFW_KEY_HOME: playback_.home(); return;
    case GLFW_KEY_END: playback_.end(); return;
    case GLFW_KEY_L:
      playback_.toggle_looping();
      message(playback_.looping() ? "loop on" : "loop off");
      return;
    case GLFW_KEY_C: toggle_camera(); return;
    case GLFW_KEY_O: toggle_orbit(); return;
    case GLFW_KEY_P: show_overlay_ = !show_overlay_; return;
    case GLFW_KEY_I: show_hud_ = !show_hud_; return;
    case GLFW_KEY_H: show_help_ = !show_help_; return;
    case GLFW_KEY_R: reload("R"); return;
    case GLFW_KEY_S:
      if (ctrl) {
        save(options_.save_file);
      } else {
        std::string file;
        for (int n = 1; n < 100000; ++n) {
          char name[64];
          std::snprintf(name, sizeof name, "flythrough_view_%05d.png", n);
          if (!std::filesystem::exists(name)) {
            file = name;
            break;
          }
        }
        if (!file.empty()) pending_screenshots_.push_back(file);
      }
      return;
    case GLFW_KEY_Z:
      if (ctrl) {
        const EditResult r = shift ? editor_.redo() : editor_.undo();
        message(r.message, !r.ok);
        if (r.ok) edited();
      }
      return;
    case GLFW_KEY_Y:
      if (ctrl) {
        const EditResult r = editor_.redo();
        message(r.message, !r.ok);
        if (r.ok) edited();
      }
      return;
    case GLFW_KEY_ESCAPE:
      if (editor_.selection()) {
        editor_.select(std::nullopt);
      } else if (editor_.modified() && !quit_armed_) {
        quit_armed_ = true;
        message("unsaved edits: Ctrl+S saves them, Esc again quits");
      } else {
        window_->set_should_close(true);
      }
      return;
    default: break;
  }
  // Editing keys.
  switch (key) {
    case GLFW_KEY_TAB:
      if (!require_editing()) return;
      if (shift) editor_.select_previous();
      else editor_.select_next();
      message("selected knot " + std::to_string(*editor_.selection()));
      return;
    case GLFW_KEY_N:
    case GLFW_KEY_INSERT:
      if (!require_editing()) return;
      apply(shift ? editor_.insert_at_point(free_camera_.position()) : editor_.insert_at_param(path_camera().param));
      return;
    case GLFW_KEY_DELETE:
    case GLFW_KEY_BACKSPACE:
    case GLFW_KEY_X:
      if (!require_editing()) return;
      if (editor_.selection()) apply(editor_.delete_knot(*editor_.selection()));
      else message("no knot selected: click one or press Tab");
      return;
    case GLFW_KEY_B:
    case GLFW_KEY_T:
      if (!require_editing()) return;
      if (!editor_.selection()) {
        message("no knot selected: click one or press Tab");
        return;
      }
      apply(key == GLFW_KEY_B ? editor_.toggle_broken(*editor_.selection())
                              : editor_.reset_tangents(*editor_.selection()));
      return;
    case GLFW_KEY_V:
      if (require_editing()) apply(editor_.cycle_ease());
      return;
    case GLFW_KEY_F:
      if (require_editing()) apply(editor_.cycle_orientation(scene_center()));
      return;
    default: break;
  }
}

void Viewer::on_mouse_button(int button, bool pressed, glm::dvec2 pixel, int) {
  cursor_ = pixel;
  dirty_ = true;
  if (button == GLFW_MOUSE_BUTTON_RIGHT) {
    looking_ = pressed && mode_ == CameraMode::Free;
    return;
  }
  if (button != GLFW_MOUSE_BUTTON_LEFT) return;
  if (!pressed) {
    if (drag_) editor_.end_drag();
    drag_.reset();
    return;
  }
  if (mode_ != CameraMode::Free) return;
  const PixelSize size = window_->framebuffer_size();
  const ScreenProjector projector(free_camera_.view(), size.width, size.height, 1e-3 * scene_radius());
  // Candidates in groups, the first group with a hit wins: the selected knot's handles (they sit
  // near it), then the knots, then the other knots' handles; in a group the nearest on screen.
  struct Candidate {
    int knot;
    std::optional<TangentHandle> handle;
    glm::dvec3 point;
  };
  std::vector<std::vector<Candidate>> groups(3);
  const auto selected = editor_.selection();
  for (int i = 0; i < editor_.knot_count(); ++i) {
    groups[1].push_back({i, std::nullopt, editor_.spec().curve.points[size_t(i)].p});
    if (!show_overlay_) continue;  // handles are only there to grab while they are drawn
    for (TangentHandle h : {TangentHandle::In, TangentHandle::Out})
      if (editor_.has_tangent(i, h)) groups[selected && *selected == i ? 0 : 2].push_back({i, h, editor_.handle_position(i, h)});
  }
  const double radius = controls_.pick_radius_pixels * window_->content_scale();
  std::optional<Candidate> hit;
  for (const auto& group : groups) {
    std::vector<glm::dvec3> points;
    for (const auto& c : group) points.push_back(c.point);
    if (auto i = nearest_on_screen(points, projector, pixel, radius)) {
      hit = group[*i];
      break;
    }
  }
  if (!hit) {
    editor_.select(std::nullopt);
    return;
  }
  const Candidate& c = *hit;
  editor_.select(c.knot);
  DragTarget drag;
  drag.knot = c.knot;
  drag.handle = c.handle;
  drag.plane_point = c.point;
  drag.plane_normal = free_camera_.forward();
  if (auto at = intersect_plane(projector.pixel_ray(pixel), drag.plane_point, drag.plane_normal))
    drag.grab_offset = *at - drag.plane_point;
  drag_ = drag;
  editor_.begin_drag();
}

void Viewer::on_cursor(glm::dvec2 pixel) {
  const glm::dvec2 delta = pixel - cursor_;
  cursor_ = pixel;
  if (looking_ && mode_ == CameraMode::Free) {
    const double k = controls_.look_degrees_per_pixel / window_->content_scale();
    free_camera_.look(delta.x * k, -delta.y * k);
    dirty_ = true;
    return;
  }
  if (!drag_) return;
  const PixelSize size = window_->framebuffer_size();
  const ScreenProjector projector(free_camera_.view(), size.width, size.height, 1e-3 * scene_radius());
  const auto at = intersect_plane(projector.pixel_ray(pixel), drag_->plane_point, drag_->plane_normal);
  if (!at) return;
  const glm::dvec3 target = *at - drag_->grab_offset;
  // A position the path refuses (e.g. onto a neighbour) is skipped; the drag goes on.
  const EditResult r = drag_->handle ? editor_.set_handle_position(drag_->knot, *drag_->handle, target)
                                     : editor_.move_knot(drag_->knot, target);
  if (r.ok) edited();
}

void Viewer::on_scroll(double offset) {
  playback_.scrub(offset * controls_.scrub_seconds);
  dirty_ = true;
}

void Viewer::update_held_keys(double dt) {
  if (!looking_ || mode_ != CameraMode::Free || !(dt > 0)) return;
  GLFWwindow* w = window_->handle();
  auto down = [w](int key) { return glfwGetKey(w, key) == GLFW_PRESS ? 1.0 : 0.0; };
  const glm::dvec3 direction(down(GLFW_KEY_D) - down(GLFW_KEY_A), down(GLFW_KEY_E) - down(GLFW_KEY_Q),
                             down(GLFW_KEY_W) - down(GLFW_KEY_S));
  if (direction == glm::dvec3(0)) return;
  const bool fast = down(GLFW_KEY_LEFT_SHIFT) > 0 || down(GLFW_KEY_RIGHT_SHIFT) > 0;
  free_camera_.move(direction, controls_.fly_speed * move_scale() * (fast ? controls_.fast_factor : 1) * dt);
  dirty_ = true;
}

bool Viewer::open_window(ViewerOutcome* outcome) {
  auto library = GlfwLibrary::init();
  if (!library) {
    *outcome = {ViewerOutcome::Status::NoDisplay, library.error().message()};
    return false;
  }
  glfw_ = std::move(*library);
  WindowOptions window_options;
  window_options.width = options_.width;
  window_options.height = options_.height;
  window_options.title = "flythrough view - " + options_.scene_name + " - " + options_.path_name;
  window_options.vsync = options_.vsync;
  auto window = GlfwWindow::create(*glfw_, window_options);
  if (!window) {
    *outcome = {ViewerOutcome::Status::Failed, window.error().message()};
    return false;
  }
  window_ = std::move(*window);
  auto renderer = SceneRenderer::create(*window_, options_.scene, options_.renderer);
  if (!renderer) {
    *outcome = {ViewerOutcome::Status::Failed, renderer.error().message()};
    return false;
  }
  renderer_ = std::move(*renderer);
  auto overlay = OverlayRenderer::create(*window_);
  if (!overlay) {
    *outcome = {ViewerOutcome::Status::Failed, overlay.error().message()};
    return false;
  }
  overlay_ = std::move(*overlay);
  const PixelSize fb = window_->framebuffer_size();
  log_ << "flythrough: view: " << window_->renderer_string() << " (OpenGL " << window_->version_string() << ") via "
       << window_->description() << ", " << fb.width << "x" << fb.height << ", " << options_.samples << "x MSAA\n";
  install_callbacks();
  return true;
}

void Viewer::install_callbacks() {
  GLFWwindow* w = window_->handle();
  glfwSetWindowUserPointer(w, this);
  glfwSetKeyCallback(w, [](GLFWwindow* window, int key, int, int action, int mods) {
    Viewer* v = static_cast<Viewer*>(glfwGetWindowUserPointer(window));
    if (action == GLFW_RELEASE || key == GLFW_KEY_UNKNOWN) return;
    if (action == GLFW_PRESS) v->received_keys_.push_back({key, mods});
    v->on_key(key, mods, action == GLFW_REPEAT);
  });
  glfwSetMouseButtonCallback(w, [](GLFWwindow* window, int button, int action, int mods) {
    Viewer* v = static_cast<Viewer*>(glfwGetWindowUserPointer(window));
    // Where the pointer was when the button went down, in event order: glfwGetCursorPos asks the
    // X server for where it is now, which is later when events queue up.
    glm::dvec2 at = v->cursor_;
    if (!v->cursor_seen_) {
      double x = 0, y = 0;
      glfwGetCursorPos(window, &x, &y);
      at = glm::dvec2(x, y) * v->window_->content_scale();
    }
    v->on_mouse_button(button, action == GLFW_PRESS, at, mods);
  });
  glfwSetCursorPosCallback(w, [](GLFWwindow* window, double x, double y) {
    Viewer* v = static_cast<Viewer*>(glfwGetWindowUserPointer(window));
    v->cursor_seen_ = true;
    v->on_cursor(glm::dvec2(x, y) * v->window_->content_scale());
  });
  glfwSetScrollCallback(w, [](GLFWwindow* window, double, double y) {
    static_cast<Viewer*>(glfwGetWindowUserPointer(window))->on_scroll(y);
  });
  glfwSetFramebufferSizeCallback(w, [](GLFWwindow* window, int, int) {
    static_cast<Viewer*>(glfwGetWindowUserPointer(window))->dirty_ = true;
  });
  glfwSetWindowRefreshCallback(w, [](GLFWwindow* window) {
    static_cast<Viewer*>(glfwGetWindowUserPointer(window))->dirty_ = true;
  });
}

bool Viewer::ensure_target(PixelSize size, std::string* error) {
  if (target_ && target_->width() == size.width && target_->height() == size.height) return true;
  target_.reset();
  // The same description as `render` uses, so both draw through identical framebuffers.
  auto target = RenderTarget::create(*window_, {size.width, size.height, options_.samples, DepthFormat::Depth24, 2});
  if (!target) {
    *error = target.error().message();
    return false;
  }
  target_ = std::move(*target);
  return true;
}

void Viewer::build_overlay(OverlayCanvas& canvas, PixelSize size) const {
  const CameraSample camera = path_camera();
  if (show_overlay_) {
    PathOverlayStyle style;
    style.axes_length = 0.006 * std::max(editor_.path().length(), 1e-9);
    style.line_width = 2;
    draw_path_overlay(canvas, editor_, camera, mode_ == CameraMode::Free, style);
  }
  double top = 10 * canvas.pixel_scale();
  if (!path_error_.empty()) {
    top += draw_panel(canvas, 10 * canvas.pixel_scale(), top,
                      {"path error: " + path_error_, "showing the last good path"}, kPanelText, kErrorBackground) +
           6 * canvas.pixel_scale();
  }
  if (show_hud_) {
    HudInfo info;
    info.t = playback_.time();
    info.duration = editor_.path().duration();
    info.frame = playback_.frame();
    info.frame_count = playback_.frame_count();
    info.on_frame = playback_.on_frame();
    info.s = camera.s;
    info.length = editor_.path().length();
    info.param = camera.param;
    // Central difference over +-1 ms: the timing curves are C1, so this is exact to ~1e-6 relative.
    const double h = 1e-3, t0 = std::max(0.0, info.t - h), t1 = std::min(info.duration, info.t + h);
    info.speed = t1 > t0 ? (editor_.path().s_at_time(t1) - editor_.path().s_at_time(t0)) / (t1 - t0) : 0;
    info.playback_speed = playback_.speed();
    info.playing = playback_.playing();
    info.looping = playback_.looping();
    info.camera = mode_ == CameraMode::Path ? "path" : free_camera_.mode() == FreeCameraMode::Orbit ? "orbit" : "free";
    if (frame_times_.size() >= 2) {
      const double span = std::chrono::duration<double>(frame_times_.back() - frame_times_.front()).count();
      if (span > 0) info.render_fps = double(frame_times_.size() - 1) / span;
    }
    info.draw_ms = draw_ms_;
    info.path_name = options_.path_name;
    info.modified = editor_.modified();
    info.ease = editor_.spec().timing.mode == TimingMode::KnotTimes ? "(knot-times)" : ease_name(editor_.spec().timing.ease.kind);
    info.orientation = orientation_name(editor_.spec().orientation.mode);
    info.knots = editor_.knot_count();
    info.selected = editor_.selection();
    draw_panel(canvas, 10 * canvas.pixel_scale(), top, hud_lines(info), kPanelText, kPanelBackground);
  }
  if (show_help_) {
    const auto lines = help_lines();
    const glm::dvec2 box = panel_size(canvas, lines);
    draw_panel(canvas, std::max(0.0, 0.5 * (size.width - box.x)), std::max(0.0, 0.5 * (size.height - box.y)), lines,
               kPanelText, kHelpBackground);
  }
  if ((show_hud_ || show_overlay_ || status_is_error_) && !status_.empty() && Clock::now() < status_until_)
    draw_panel(canvas, 10 * canvas.pixel_scale(), -10 * canvas.pixel_scale(), {status_}, kPanelText,
               status_is_error_ ? kErrorBackground : kPanelBackground);
}

bool Viewer::write_screenshot(const std::string& file, PixelSize size, std::string* error) {
  const GladGLContext& gl = window_->gl();
  Image image = make_image(size.width, size.height, 3);
  gl.BindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  gl.ReadBuffer(GL_BACK);
  gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
  std::vector<std::uint8_t> rows(image.pixels.size());
  gl.ReadPixels(0, 0, size.width, size.height, GL_RGB, GL_UNSIGNED_BYTE, rows.data());
  const GLenum status = gl.GetError();
  if (status != GL_NO_ERROR) {
    *error = "screenshot " + file + ": reading the window failed: " + gl_error_name(status);
    return false;
  }
  const size_t stride = size_t(size.width) * 3;
  for (int y = 0; y < size.height; ++y)  // GL rows start at the bottom, PNG rows at the top
    std::copy_n(rows.data() + size_t(size.height - 1 - y) * stride, stride, image.pixels.data() + size_t(y) * stride);
  // One image, not a sequence: the smallest file is worth the encoder's extra ~0.3 s.
  const IoStatus written = write_png(file, image, PngOptions{9, PngFilter::Adaptive, PngStrategy::Default});
  if (!written.ok()) {
    *error = "screenshot: " + written.error;
    return false;
  }
  log_ << "flythrough: screenshot " << file << " (" << size.width << "x" << size.height << ", frame "
       << playback_.frame() << ", t " << playback_.time() << " s)\n" << std::flush;
  return true;
}

bool Viewer::draw_frame(std::string* error) {
  const PixelSize size = window_->framebuffer_size();
  if (size.width <= 0 || size.height <= 0) return true;  // minimized
  if (!window_->make_current(error)) return false;
  if (!ensure_target(size, error)) return false;
  const auto start = Clock::now();
  if (!renderer_->draw(*target_, current_view())) {
    *error = renderer_->last_error();
    return false;
  }
  OverlayCanvas canvas(ScreenProjector(current_view(), size.width, size.height,
                                       mode_ == CameraMode::Path ? 0.01 * editor_.path().length() : 1e-3 * scene_radius()),
                       window_->content_scale());
  build_overlay(canvas, size);
  if (!canvas.triangles().empty()) {
    target_->bind();
    overlay_->draw(canvas.triangles(), size.width, size.height);
  }
  target_->resolve();
  const GladGLContext& gl = window_->gl();
  gl.BindFramebuffer(GL_READ_FRAMEBUFFER, target_->resolved_framebuffer());
  gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
  gl.BlitFramebuffer(0, 0, size.width, size.height, 0, 0, size.width, size.height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
  for (const std::string& file : pending_screenshots_) {
    std::string why;
    if (!write_screenshot(file, size, &why)) {
      if (options_.script || !options_.screenshot_file.empty()) {
        *error = why;
        return false;
      }
      message(why, true);
    } else if (options_.screenshot_file.empty() && !options_.script) {
      message("screenshot " + file);
    }
  }
  pending_screenshots_.clear();
  window_->swap_buffers();
  draw_ms_ = 1000 * seconds_since(start);
  frame_times_.push_back(Clock::now());
  while (frame_times_.size() > 30) frame_times_.pop_front();
  return true;
}

void Viewer::fail_script(const ScriptCommand& command, const std::string& why) {
  finished_ = ViewerOutcome{ViewerOutcome::Status::Failed,
                            options_.script_name + ":" + std::to_string(command.line) + ": " + command.text + ": " + why};
}

bool Viewer::run_command(const ScriptCommand& c, std::string* error) {
  auto edit = [&](const EditResult& r) {
    if (!apply(r)) *error = r.message;
    return r.ok;
  };
  auto knot_ok = [&]() {
    if (c.knot >= 0 && c.knot < editor_.knot_count()) return true;
    *error = "no knot " + std::to_string(c.knot) + " (the path has " + std::to_string(editor_.knot_count()) + ")";
    return false;
  };
  const auto& n = c.numbers;
  dirty_ = true;
  switch (c.op) {
    case ScriptOp::Key: on_key(c.key.key, c.key.mods, false); return true;
    case ScriptOp::WaitKey:
    case ScriptOp::Wait:
    case ScriptOp::WaitReload:
    case ScriptOp::Screenshot: return true;  // handled by step_script
    case ScriptOp::Frame:
      if (c.knot >= playback_.frame_count()) {
        *error = "no frame " + std::to_string(c.knot) + " (the grid has " + std::to_string(playback_.frame_count()) + ")";
        return false;
      }
      playback_.set_playing(false);
      playback_.go_to_frame(c.knot);
      return true;
    case ScriptOp::Time:
      playback_.set_playing(false);
      playback_.set_time(n[0]);
      return true;
    case ScriptOp::Play: playback_.set_playing(true); return true;
    case ScriptOp::Pause: playback_.set_playing(false); return true;
    case ScriptOp::Camera:
      if (c.word == "path") {
        if (mode_ == CameraMode::Free) toggle_camera();
      } else {
        if (mode_ == CameraMode::Path) enter_free_camera();
        if (c.word == "orbit") free_camera_.set_orbit(scene_center());
        else free_camera_.set_fly();
      }
      return true;
    case ScriptOp::Pose:
      if (mode_ == CameraMode::Path) enter_free_camera();
      free_camera_.set_fly();
      free_camera_.set_pose({n[0], n[1], n[2]}, glm::dvec3(n[3], n[4], n[5]) - glm::dvec3(n[0], n[1], n[2]));
      return true;
    case ScriptOp::Overlay: show_overlay_ = c.word == "on"; return true;
    case ScriptOp::Hud: show_hud_ = c.word == "on"; return true;
    case ScriptOp::Help: show_help_ = c.word == "on"; return true;
    case ScriptOp::Select:
      if (c.knot >= 0 && !knot_ok()) return false;
      editor_.select(c.knot >= 0 ? std::optional<int>(c.knot) : std::nullopt);
      return true;
    case ScriptOp::Move: return knot_ok() && edit(editor_.move_knot(c.knot, {n[0], n[1], n[2]}));
    case ScriptOp::Translate: return knot_ok() && edit(editor_.translate_knot(c.knot, {n[0], n[1], n[2]}));
    case ScriptOp::InsertParam: return edit(editor_.insert_at_param(n[0]));
    case ScriptOp::InsertAt: return edit(editor_.insert_at_point({n[0], n[1], n[2]}));
    case ScriptOp::Delete: return knot_ok() && edit(editor_.delete_knot(c.knot));
    case ScriptOp::Break: return knot_ok() && edit(editor_.toggle_broken(c.knot));
    case ScriptOp::ResetTangents: return knot_ok() && edit(editor_.reset_tangents(c.knot));
    case ScriptOp::Tangent:
      return knot_ok() && edit(editor_.set_tangent(c.knot, c.word == "in" ? TangentHandle::In : TangentHandle::Out,
                                                   {n[0], n[1], n[2]}));
    case ScriptOp::Ease: return edit(editor_.cycle_ease());
    case ScriptOp::Orientation: return edit(editor_.cycle_orientation(scene_center()));
    case ScriptOp::Undo: return edit(editor_.undo());
    case ScriptOp::Redo: return edit(editor_.redo());
    case ScriptOp::Click:
    case ScriptOp::Drag:
    case ScriptOp::DragKnot: {
      if (mode_ != CameraMode::Free) {
        *error = "mouse editing needs the free camera (camera free, or pose ...)";
        return false;
      }
      glm::dvec2 from(0), to(0);
      if (c.op == ScriptOp::DragKnot) {
        if (!knot_ok()) return false;
        const PixelSize size = window_->framebuffer_size();
        const ScreenProjector projector(free_camera_.view(), size.width, size.height, 1e-3 * scene_radius());
        const auto p = projector.project(editor_.spec().curve.points[size_t(c.knot)].p);
        if (!p) {
          *error = "knot " + std::to_string(c.knot) + " is behind the camera";
          return false;
        }
        from = *p;
        to = *p + glm::dvec2(n[0], n[1]);
      } else {
        from = {n[0], n[1]};
        to = c.op == ScriptOp::Drag ? glm::dvec2(n[2], n[3]) : from;
      }
      on_cursor(from);
      on_mouse_button(GLFW_MOUSE_BUTTON_LEFT, true, from, 0);
      if (c.op == ScriptOp::DragKnot && (!drag_ || drag_->knot != c.knot || drag_->handle)) {
        on_mouse_button(GLFW_MOUSE_BUTTON_LEFT, false, from, 0);
        *error = "clicking knot " + std::to_string(c.knot) + " where it shows did not pick it";
        return false;
      }
      constexpr int kSteps = 8;  // a drag is several cursor moves, as a hand makes it
      if (c.op != ScriptOp::Click)
        for (int i = 1; i <= kSteps; ++i) on_cursor(from + (to - from) * (double(i) / kSteps));
      on_mouse_button(GLFW_MOUSE_BUTTON_LEFT, false, to, 0);
      return true;
    }
    case ScriptOp::Save: {
      const std::string file = c.word.empty() ? options_.save_file : c.word;
      if (!save(file)) {
        *error = status_;
        return false;
      }
      return true;
    }
    case ScriptOp::Reload: reload("script"); return true;
    case ScriptOp::Print: {
      const CameraSample cam = path_camera();
      const ViewCamera view = current_view();
      char line[512];
      std::snprintf(line, sizeof line,
                    "t=%.17g frame=%d s=%.17g u=%.17g speed=%g camera=%s position=%.17g,%.17g,%.17g knots=%d selected=%d "
                    "playing=%d overlay=%d modified=%d\n",
                    playback_.time(), playback_.frame(), cam.s, cam.param, playback_.speed(),
                    mode_ == CameraMode::Path ? "path" : (free_camera_.mode() == FreeCameraMode::Orbit ? "orbit" : "free"),
                    view.position.x, view.position.y, view.position.z, editor_.knot_count(),
                    editor_.selection() ? *editor_.selection() : -1, playback_.playing() ? 1 : 0, show_overlay_ ? 1 : 0,
                    editor_.modified() ? 1 : 0);
      std::fputs(line, stdout);
      std::fflush(stdout);
      return true;
    }
    case ScriptOp::Quit:
      finished_ = ViewerOutcome{};
      return true;
  }
  return true;
}

// Runs script commands until one has to wait; false once the viewer should stop.
bool Viewer::step_script() {
  if (!options_.script) return true;
  const ViewScript& script = *options_.script;
  while (pc_ < script.size() && !finished_) {
    const ScriptCommand& c = script[pc_];
    if (wait_ != ScriptWait::None) {
      const double waited = seconds_since(wait_start_);
      bool done = false;
      switch (wait_) {
        case ScriptWait::Time: done = waited >= wait_seconds_; break;
        case ScriptWait::Screenshot: done = pending_screenshots_.empty(); break;
        case ScriptWait::Reload: done = reloads_ > wait_reloads_; break;
        case ScriptWait::Key: {
          // Shift only counts when the chord names it: xdotool sends "plus" as shift+equal.
          auto match = [&](const KeyChord& k) {
            const int relevant = GLFW_MOD_CONTROL | GLFW_MOD_ALT | GLFW_MOD_SUPER;
            return k.key == c.key.key && (k.mods & relevant) == (c.key.mods & relevant) &&
                   (!(c.key.mods & GLFW_MOD_SHIFT) || (k.mods & GLFW_MOD_SHIFT));
          };
          auto it = std::find_if(received_keys_.begin(), received_keys_.end(), match);
          if (it != received_keys_.end()) {
            received_keys_.erase(it);
            done = true;
          }
          break;
        }
        case ScriptWait::None: break;
      }
      if (!done) {
        if ((wait_ == ScriptWait::Key || wait_ == ScriptWait::Reload) && waited > options_.script_wait_timeout_s) {
          fail_script(c, wait_ == ScriptWait::Key ? "no such key press within " + std::to_string(int(options_.script_wait_timeout_s)) + " s"
                                                  : "the path file did not change within " + std::to_string(int(options_.script_wait_timeout_s)) + " s");
          return false;
        }
        return true;
      }
      wait_ = ScriptWait::None;
      ++pc_;
      continue;
    }
    std::string error;
    wait_start_ = Clock::now();
    switch (c.op) {
      case ScriptOp::Wait:
        wait_ = ScriptWait::Time;
        wait_seconds_ = c.numbers[0];
        continue;
      case ScriptOp::WaitKey: wait_ = ScriptWait::Key; continue;
      case ScriptOp::WaitReload:
        wait_ = ScriptWait::Reload;
        wait_reloads_ = reloads_;
        continue;
      case ScriptOp::Screenshot:
        pending_screenshots_.push_back(c.word);
        wait_ = ScriptWait::Screenshot;
        dirty_ = true;
        return true;  // the frame about to be drawn is the one written
      default: break;
    }
    if (!run_command(c, &error)) {
      fail_script(c, error);
      return false;
    }
    ++pc_;
  }
  return !finished_;
}

ViewerOutcome Viewer::run() {
  ViewerOutcome outcome;
  if (!open_window(&outcome)) return outcome;
  show_overlay_ = options_.overlay;
  show_hud_ = options_.hud;
  if (!options_.path_file.empty()) watch_ = FileWatch(options_.path_file);
  const bool screenshot_run = !options_.screenshot_file.empty();
  if (options_.start_frame) {
    playback_.go_to_frame(*options_.start_frame);
  } else {
    playback_.set_playing(!options_.script && !screenshot_run);
  }
  if (screenshot_run) {
    // The HUD reports the draw time and rate of earlier frames: draw two first so it has real ones
    // (the first includes compiling the shaders).
    for (int i = 0; i < 2 && show_hud_; ++i) {
      std::string error;
      if (!draw_frame(&error)) return {ViewerOutcome::Status::Failed, error};
    }
    pending_screenshots_.push_back(options_.screenshot_file);
    const PixelSize size = window_->framebuffer_size();
    if (size.width != options_.width || size.height != options_.height)
      log_ << "flythrough: warning: the window system gave a " << size.width << "x" << size.height
           << " framebuffer for the " << options_.width << "x" << options_.height << " asked; the screenshot has its size\n";
  }
  auto last = Clock::now();
  while (!window_->should_close() && !finished_) {
    if (options_.stop != nullptr && options_.stop->load() != 0) break;
    const bool was_playing = playback_.playing();  // time starts to run only after Space
    // Drawing continuously: poll. A script waiting: wake often. Idle: wake for the file watch.
    if (playback_.playing() || drag_ || dirty_ || looking_) glfwPollEvents();
    else if (options_.script && pc_ < options_.script->size()) glfwWaitEventsTimeout(0.01);
    else glfwWaitEventsTimeout(controls_.watch_interval_s);
    const auto now = Clock::now();
    const double dt = std::chrono::duration<double>(now - last).count();
    last = now;
    update_held_keys(dt);
    if (playback_.playing()) {
      if (was_playing) playback_.advance(dt);
      dirty_ = true;
    }
    if (watch_.active() && std::chrono::duration<double>(now - last_watch_).count() >= controls_.watch_interval_s) {
      last_watch_ = now;
      if (watch_.changed()) reload("file changed");
    }
    if (!status_.empty() && now >= status_until_) {
      status_.clear();
      dirty_ = true;
    }
    if (!step_script()) break;
    if (dirty_ || !pending_screenshots_.empty()) {
      dirty_ = false;
      std::string error;
      if (!draw_frame(&error)) return {ViewerOutcome::Status::Failed, error};
      if (screenshot_run) break;
    }
  }
  if (finished_) return *finished_;
  if (editor_.modified()) log_ << "flythrough: note: unsaved edits of the path were not saved\n";
  return outcome;
}

}  // namespace

ViewerOutcome run_viewer(ViewerOptions options, std::ostream& log) {
  Viewer viewer(std::move(options), log);
  return viewer.run();
}

}  // namespace flythrough
