// ViewerState: everything the viewer knows and does apart from the window and GL. It holds the
// edited path, the playback clock, the camera (path or free), what is shown, the status message and
// the file watch, and runs the actions that keys (key_bindings.h), the mouse and scripts
// (script_runner.h) ask for. The window (viewer.cpp) feeds it events and draws what it says; tests
// drive it without a display.
//
//   ViewerState state({.scene_bounds = scene.bounds, .path = spec, .save_file = "tour.json"}, std::cerr);
//   state.press_key(GLFW_KEY_C, 0, false);             // "camera: free"
//   state.mouse_button(GLFW_MOUSE_BUTTON_LEFT, true, {640, 360}, {1280, 720, 1});
//   ViewCamera view = state.current_view();            // what the frame shows
#pragma once

#include "base/error.h"
#include "motion/path_spec.h"
#include "render/camera_view.h"
#include "render/frame_view.h"
#include "scene/scene.h"
#include "viewer/file_watch.h"
#include "viewer/free_camera.h"
#include "viewer/hud.h"
#include "viewer/key_bindings.h"
#include "viewer/path_diagnostics.h"
#include "viewer/path_editor.h"
#include "viewer/playback.h"
#include "viewer/screen_projection.h"

#include <algorithm>
#include <chrono>
#include <iosfwd>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace flythrough {

enum class CameraMode { Path, Free };

// The framebuffer the mouse points into: pixels, and pixels per screen unit.
struct Viewport {
  int width = 0, height = 0;
  double content_scale = 1;
};

// What a left-button drag moves.
struct DragTarget {
  int knot = -1;
  std::optional<TangentHandle> handle;  // none: the knot itself
  glm::dvec3 plane_point{0};            // the dragged point where the drag started
  glm::dvec3 plane_normal{0, 0, 1};     // the view direction then: the plane faces the camera
  glm::dvec3 grab_offset{0};            // hit point minus the dragged point, so it does not jump
};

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

struct ViewerStateOptions {
  Aabb scene_bounds{};
  PathSpec path{};              // valid; what the viewer starts with
  std::string path_name{};      // for the HUD
  std::string path_file{};      // watched and reloaded; empty: none
  std::string save_file{};      // where Ctrl+S writes
  std::optional<double> fps{};  // the frame grid's rate; default: the path's
};

class ViewerState {
 public:
  using Clock = std::chrono::steady_clock;

  // Progress and problems go to `log` as "flythrough: ..." lines.
  ViewerState(ViewerStateOptions options, std::ostream& log);

  const Controls& controls() const { return controls_; }
  const PathEditor& editor() const { return editor_; }
  PathEditor& editor() { return editor_; }  // edits go through apply(), which rebuilds the timeline
  const Playback& playback() const { return playback_; }
  Playback& playback() { return playback_; }
  const FreeCamera& free_camera() const { return free_camera_; }
  CameraMode mode() const { return mode_; }
  std::string camera_name() const;  // "path", "free", "orbit"
  CameraSample path_camera() const { return editor_.path().at(playback_.time()); }
  ViewCamera current_view() const {
    // frame_view: the camera `render` uses for the same frame, so the paused viewer matches it.
    return mode_ == CameraMode::Path ? frame_view(path_camera()) : free_camera_.view();
  }
  double scene_radius() const;
  glm::dvec3 scene_center() const;
  // The distance unit of flying and nudging: the scene's radius, but no more than half the path's
  // length, so a huge ground plane does not make a walk-through path's edits coarse.
  double move_scale() const { return std::min(scene_radius(), 0.5 * editor_.path().length()); }
  // The near distance of the overlay's projection for the current camera.
  double overlay_near() const;

  bool show_overlay() const { return show_overlay_; }
  bool show_hud() const { return show_hud_; }
  bool show_help() const { return show_help_; }
  void set_show_overlay(bool on) { show_overlay_ = on; }
  void set_show_hud(bool on) { show_hud_ = on; }
  void set_show_help(bool on) { show_help_ = on; }
  // Shadow maps (G); the window applies it to its renderer's options before the next draw.
  bool shadows() const { return shadows_; }
  void set_shadows(bool on) { shadows_ = on; }
  // Degrees the environment keys have turned it, added to --environment-rotation; in [0, 360).
  double environment_turn_deg() const { return environment_turn_deg_; }
  void turn_environment(double degrees);
  // KHR_materials_variants (M): the scene's variant names and the one drawn (-1: the default
  // materials); the window loads the scene again when variant() changes.
  void set_variants(std::vector<std::string> names, int current);
  int variant() const { return variant_; }
  const std::vector<std::string>& variant_names() const { return variant_names_; }
  void cycle_variant();

  // Something changed that the window should draw.
  bool dirty() const { return dirty_; }
  void mark_dirty() { dirty_ = true; }
  bool take_dirty() { return std::exchange(dirty_, false); }
  bool close_requested() const { return close_requested_; }  // Esc quit

  const std::string& status() const { return status_; }
  bool status_is_error() const { return status_is_error_; }
  bool status_showing(Clock::time_point now) const { return !status_.empty() && now < status_until_; }
  // Clears an expired message (and asks for a redraw).
  void expire_status(Clock::time_point now);
  // Why the watched path file last failed to load, while the last good path stays shown; none once
  // a load succeeds. The window shows it over the frame.
  const std::optional<Error>& path_error() const { return path_error_; }
  const std::string& path_file() const { return options_.path_file; }
  const std::string& path_name() const { return options_.path_name; }
  const std::string& save_file() const { return options_.save_file; }
  int reloads() const { return reloads_; }
  bool watching() const { return watch_.active(); }
  bool looking() const { return looking_; }
  const std::optional<DragTarget>& drag() const { return drag_; }
  glm::dvec2 cursor() const { return cursor_; }

  // Screenshot files asked for and not yet written by the window.
  std::vector<std::string>& pending_screenshots() { return pending_screenshots_; }
  const std::vector<std::string>& pending_screenshots() const { return pending_screenshots_; }

  // --- Actions: keys, mouse and scripts all come through these.
  void message(const std::string& text, bool error = false);
  bool apply(const EditResult& result);  // shows the result's message; true when it was done
  void press_key(int key, int mods, bool repeat);
  void perform(KeyAction action, int mods);
  void mouse_button(int button, bool pressed, glm::dvec2 pixel, const Viewport& viewport);
  void cursor_moved(glm::dvec2 pixel, const Viewport& viewport);
  void scroll(double offset);
  // Flies the free camera while looking: direction in camera axes (right, up, forward).
  void fly(const glm::dvec3& direction, bool fast, double dt);
  void toggle_camera();
  void toggle_orbit();
  void set_camera(const std::string& mode);  // "path", "free", "orbit"
  void set_pose(const glm::dvec3& eye, const glm::dvec3& target);
  void select(std::optional<int> knot) { editor_.select(knot); }
  bool save(const std::string& file);
  void reload(const char* why);
  void start_watching();  // polls path_file from now on (when there is one)
  void check_watch();     // reloads when the watched file changed
  // Where knot `knot` shows through the free camera; none behind it.
  std::optional<glm::dvec2> knot_on_screen(int knot, const Viewport& viewport) const;
  HudInfo hud_info(double render_fps, double draw_ms) const;

  // `check`'s view of the path (path_diagnostics.h), computed by the window's worker for an editor
  // revision; shown by the HUD and the overlay, walked by J. Stale while an edited path is re-checked.
  void set_diagnostics(PathDiagnostics diagnostics, int revision);
  const std::optional<PathDiagnostics>& diagnostics() const { return diagnostics_; }
  bool diagnostics_current() const { return diagnostics_ && diagnostics_revision_ == editor_.revision(); }
  // Whether the window should keep the checks up to date: the overlay or HUD shows them, or J or a
  // script's wait-check asked for them.
  bool checks_wanted() const { return show_overlay_ || show_hud_ || checks_requested_; }
  void request_checks() { checks_requested_ = true; }
  // J / Shift+J: pauses at the first frame of the next (previous) run of finding frames.
  void jump_to_finding(bool forward);

 private:
  PlaybackTimeline timeline_for(const CameraPath& path) const {
    return {path.duration(), options_.fps.value_or(path.fps()), path.closed()};
  }
  ScreenProjector free_projector(const Viewport& viewport) const;
  bool require_editing();
  bool require_selection();
  void edited();
  void enter_free_camera();
  void nudge(const glm::dvec3& axis, int mods);
  void escape();
  void queue_numbered_screenshot();
  void perform_playback(KeyAction action);
  void perform_edit(KeyAction action, int mods);
  void keep_last_good_path(Error error);

  ViewerStateOptions options_;
  std::ostream& log_;
  Controls controls_;
  PathEditor editor_;
  Playback playback_;
  CameraMode mode_ = CameraMode::Path;
  FreeCameraMode last_free_mode_ = FreeCameraMode::Fly;
  FreeCamera free_camera_;
  bool free_camera_placed_ = false;
  bool show_overlay_ = false, show_hud_ = false, show_help_ = false;
  bool shadows_ = true;
  double environment_turn_deg_ = 0.0;
  std::vector<std::string> variant_names_;
  int variant_ = -1;
  bool dirty_ = true;
  bool quit_armed_ = false;
  bool close_requested_ = false;

  FileWatch watch_;
  int reloads_ = 0;
  std::optional<Error> path_error_;
  std::string status_;
  bool status_is_error_ = false;
  Clock::time_point status_until_ = Clock::now();

  std::optional<DragTarget> drag_;
  bool looking_ = false;
  glm::dvec2 cursor_{0};  // framebuffer pixels
  std::vector<std::string> pending_screenshots_;

  std::optional<PathDiagnostics> diagnostics_;
  int diagnostics_revision_ = -1;
  bool checks_requested_ = false;
};

}  // namespace flythrough
