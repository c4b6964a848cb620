#include "viewer/viewer_state.h"

#include "image/atomic_file.h"
#include "motion/arc_length_spec.h"
#include "pathfile/path_file.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <glm/geometric.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <ostream>
#include <variant>

namespace flythrough {

ViewerState::ViewerState(ViewerStateOptions options, std::ostream& log)
    : options_(std::move(options)), log_(log), editor_(options_.path), playback_(timeline_for(editor_.path())) {}

void ViewerState::start_watching() {
  if (!options_.path_file.empty()) watch_ = FileWatch(options_.path_file);
}

std::string ViewerState::camera_name() const {
  return mode_ == CameraMode::Path ? "path" : free_camera_.mode() == FreeCameraMode::Orbit ? "orbit" : "free";
}

double ViewerState::scene_radius() const {
  const Aabb& b = options_.scene_bounds;
  if (!b.empty()) {
    const double r = 0.5 * glm::length(glm::dvec3(b.max) - glm::dvec3(b.min));
    if (r > 0) return r;
  }
  return std::max(1e-3, 0.5 * editor_.path().length());
}

glm::dvec3 ViewerState::scene_center() const {
  const Aabb& b = options_.scene_bounds;
  return b.empty() ? glm::dvec3(0) : 0.5 * (glm::dvec3(b.min) + glm::dvec3(b.max));
}

double ViewerState::overlay_near() const {
  return mode_ == CameraMode::Path ? 0.01 * editor_.path().length() : 1e-3 * scene_radius();
}

ScreenProjector ViewerState::free_projector(const Viewport& viewport) const {
  return ScreenProjector(free_camera_.view(), viewport.width, viewport.height, 1e-3 * scene_radius());
}

void ViewerState::expire_status(Clock::time_point now) {
  if (!status_.empty() && now >= status_until_) {
    status_.clear();
    dirty_ = true;
  }
}

void ViewerState::message(const std::string& text, bool error) {
  status_ = text;
  status_is_error_ = error;
  status_until_ = Clock::now() + std::chrono::milliseconds(int(controls_.message_seconds * 1000));
  log_ << "flythrough: " << text << "\n" << std::flush;
  dirty_ = true;
}

bool ViewerState::apply(const EditResult& result) {
  message(edit_message(result), !result);
  if (result) edited();
  return result.has_value();
}

void ViewerState::edited() {
  playback_.set_timeline(timeline_for(editor_.path()));
  dirty_ = true;
}

bool ViewerState::require_editing() {
  if (mode_ == CameraMode::Free) return true;
  message("editing works in the free camera: press C");
  return false;
}

bool ViewerState::require_selection() {
  if (editor_.selection()) return true;
  message("no knot selected: click one or press Tab");
  return false;
}

void ViewerState::enter_free_camera() {
  // The first time from where the path camera is; later back where the free camera was left.
  if (!free_camera_placed_) {
    const CameraSample c = path_camera();
    free_camera_ = FreeCamera::from_pose(c.position, c.frame.forward, c.fov_deg, editor_.spec().orientation.up);
    free_camera_placed_ = true;
  }
  mode_ = CameraMode::Free;
}

void ViewerState::toggle_camera() {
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

void ViewerState::toggle_orbit() {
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

void ViewerState::set_camera(const std::string& mode) {
  if (mode == "path") {
    if (mode_ == CameraMode::Free) toggle_camera();
    return;
  }
  if (mode_ == CameraMode::Path) enter_free_camera();
  if (mode == "orbit") free_camera_.set_orbit(scene_center());
  else free_camera_.set_fly();
}

void ViewerState::set_pose(const glm::dvec3& eye, const glm::dvec3& target) {
  if (mode_ == CameraMode::Path) enter_free_camera();
  free_camera_.set_fly();
  free_camera_.set_pose(eye, target - eye);
}

bool ViewerState::save(const std::string& file) {
  const Status written = write_file_atomically(file, write_path_json(editor_.spec()));
  if (!written) {
    message("save failed: " + written.error().message(), true);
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

void ViewerState::reload(const char* why) {
  ++reloads_;
  if (options_.path_file.empty()) {
    message("nothing to reload: the path is not from a file (save it with Ctrl+S first)");
    return;
  }
  Result<ParsedPath> result = load_path_file(options_.path_file);
  if (!result) {
    keep_last_good_path(result.error());
    dirty_ = true;
    return;
  }
  const auto& parsed = *result;
  for (const Warning& w : parsed.warnings) log_ << "flythrough: warning: " << w.message() << "\n";
  const bool discarded = editor_.modified();
  if (Status reset = editor_.reset(parsed.spec); !reset) {
    keep_last_good_path({options_.path_file, "(root)", reset.error().what});
  } else {
    path_error_.reset();
    edited();
    message(std::string("reloaded ") + options_.path_file + " (" + why + ")" +
            (discarded ? "; unsaved edits discarded" : ""));
  }
  dirty_ = true;
}

// A reload that failed: logged, and shown over the frame until a load succeeds; the path stays.
void ViewerState::keep_last_good_path(Error error) {
  log_ << "flythrough: " << error.message() << " (keeping the last good path)\n" << std::flush;
  path_error_ = std::move(error);
}

void ViewerState::check_watch() {
  if (watch_.active() && watch_.changed()) reload("file changed");
}

HudInfo ViewerState::hud_info(double render_fps, double draw_ms) const {
  const CameraSample camera = path_camera();
  const CameraPath& path = editor_.path();
  HudInfo info;
  info.t = playback_.time();
  info.duration = path.duration();
  info.frame = playback_.frame();
  info.frame_count = playback_.frame_count();
  info.on_frame = playback_.on_frame();
  info.s = camera.s;
  info.length = path.length();
  info.param = camera.param;
  // Central difference over +-1 ms: the timing curves are C1, so this is exact to ~1e-6 relative.
  const double h = 1e-3, t0 = std::max(0.0, info.t - h), t1 = std::min(info.duration, info.t + h);
  info.speed = t1 > t0 ? (path.s_at_time(t1) - path.s_at_time(t0)) / (t1 - t0) : 0;
  info.playback_speed = playback_.speed();
  info.playing = playback_.playing();
  info.looping = playback_.looping();
  info.camera = camera_name();
  info.render_fps = render_fps;
  info.draw_ms = draw_ms;
  info.shadows = shadows_;
  info.path_name = options_.path_name;
  info.modified = editor_.modified();
  info.ease =
      editor_.spec().timing.mode == TimingMode::KnotTimes ? "(knot-times)" : ease_name(editor_.spec().timing.ease.kind);
  info.orientation = orientation_name(editor_.spec().orientation.mode);
  if (!is_default(editor_.spec().arc_length)) info.arc_length = describe(editor_.spec().arc_length);
  info.knots = editor_.knot_count();
  info.selected = editor_.selection();
  info.checking = checks_wanted() && !diagnostics_current();
  if (diagnostics_ && info.frame >= 0 && info.frame < static_cast<int>(diagnostics_->frames.size())) {
    info.check = diagnostics_->frames[static_cast<std::size_t>(info.frame)];
    for (const FindingFrames& finding : diagnostics_->findings) info.findings.push_back(finding.kind);
    for (const FindingFrames* finding : findings_at(*diagnostics_, info.frame))
      info.findings_here.push_back(finding->kind);
  }
  return info;
}

// --- Keys

void ViewerState::press_key(int key, int mods, bool repeat) {
  dirty_ = true;
  if (key != GLFW_KEY_ESCAPE) quit_armed_ = false;
  // While the right button is held, letters fly the camera (Viewer's held keys) instead.
  if (looking_ && (key == GLFW_KEY_W || key == GLFW_KEY_A || key == GLFW_KEY_S || key == GLFW_KEY_D ||
                   key == GLFW_KEY_Q || key == GLFW_KEY_E))
    return;
  if (const KeyBinding* binding = find_key_binding(key, mods, repeat)) perform(binding->action, mods);
}

void ViewerState::set_variants(std::vector<std::string> names, int current) {
  variant_names_ = std::move(names);
  variant_ = current >= 0 && current < static_cast<int>(variant_names_.size()) ? current : -1;
}

// The default materials, then each variant in file order, then the default again.
void ViewerState::cycle_variant() {
  if (variant_names_.empty()) {
    message("no material variants in this scene (KHR_materials_variants)");
    return;
  }
  variant_ = variant_ + 1 < static_cast<int>(variant_names_.size()) ? variant_ + 1 : -1;
  message(variant_ < 0 ? "variant: the default materials" : "variant: " + variant_names_[variant_]);
  dirty_ = true;
}

void ViewerState::perform(KeyAction action, int mods) {
  switch (action) {
    case KeyAction::None: return;
    case KeyAction::ToggleCamera: toggle_camera(); return;
    case KeyAction::ToggleOrbit: toggle_orbit(); return;
    case KeyAction::ToggleOverlay: show_overlay_ = !show_overlay_; return;
    case KeyAction::ToggleHud: show_hud_ = !show_hud_; return;
    case KeyAction::ToggleHelp: show_help_ = !show_help_; return;
    case KeyAction::ToggleShadows:
      shadows_ = !shadows_;
      message(shadows_ ? "shadows on" : "shadows off");
      return;
    case KeyAction::Screenshot: queue_numbered_screenshot(); return;
    case KeyAction::Reload: reload("R"); return;
    case KeyAction::Save: save(options_.save_file); return;
    case KeyAction::Undo: apply(editor_.undo()); return;
    case KeyAction::Redo: apply(editor_.redo()); return;
    case KeyAction::Escape: escape(); return;
    case KeyAction::TurnEnvironmentLeft: turn_environment((mods & GLFW_MOD_SHIFT) ? -90.0 : -15.0); return;
    case KeyAction::TurnEnvironmentRight: turn_environment((mods & GLFW_MOD_SHIFT) ? 90.0 : 15.0); return;
    case KeyAction::CycleVariant: cycle_variant(); return;
    case KeyAction::NextFinding: jump_to_finding(true); return;
    case KeyAction::PreviousFinding: jump_to_finding(false); return;
    case KeyAction::NudgeLeft: nudge({-1, 0, 0}, mods); return;
    case KeyAction::NudgeRight: nudge({1, 0, 0}, mods); return;
    case KeyAction::NudgeForward: nudge({0, 0, -1}, mods); return;
    case KeyAction::NudgeBack: nudge({0, 0, 1}, mods); return;
    case KeyAction::NudgeUp: nudge({0, 1, 0}, mods); return;
    case KeyAction::NudgeDown: nudge({0, -1, 0}, mods); return;
    case KeyAction::SelectNext:
    case KeyAction::SelectPrevious:
    case KeyAction::InsertAtPathCamera:
    case KeyAction::InsertAtFreeCamera:
    case KeyAction::DeleteKnot:
    case KeyAction::ToggleBroken:
    case KeyAction::ResetTangents:
    case KeyAction::CycleEase:
    case KeyAction::CycleOrientation: perform_edit(action, mods); return;
    default: perform_playback(action); return;
  }
}

void ViewerState::set_diagnostics(PathDiagnostics diagnostics, int revision) {
  diagnostics_ = std::move(diagnostics);
  diagnostics_revision_ = revision;
  dirty_ = true;
}

void ViewerState::jump_to_finding(bool forward) {
  checks_requested_ = true;
  if (!diagnostics_) {
    message("checking the path (flythrough check): press J again in a moment");
    return;
  }
  const std::optional<int> frame = next_finding_frame(*diagnostics_, playback_.frame(), forward);
  const std::string stale = diagnostics_current() ? "" : " (the edited path is being checked again)";
  if (!frame) {
    message("flythrough check finds nothing on this path" + stale);
    return;
  }
  playback_.set_playing(false);
  playback_.go_to_frame(*frame);
  std::string kinds;
  for (const FindingFrames* finding : findings_at(*diagnostics_, *frame))
    kinds += (kinds.empty() ? "" : ", ") + finding->kind;
  message("frame " + std::to_string(*frame) + ": " + kinds + stale);
  dirty_ = true;
}

void ViewerState::turn_environment(double degrees) {
  environment_turn_deg_ = std::fmod(environment_turn_deg_ + degrees, 360.0);
  if (environment_turn_deg_ < 0.0) environment_turn_deg_ += 360.0;
  char text[64];
  std::snprintf(text, sizeof text, "environment turned %g degrees", environment_turn_deg_);
  message(text);
  dirty_ = true;
}

void ViewerState::perform_playback(KeyAction action) {
  switch (action) {
    case KeyAction::TogglePlaying: playback_.toggle_playing(); return;
    case KeyAction::PreviousFrame: playback_.step_frames(-1); return;
    case KeyAction::NextFrame: playback_.step_frames(1); return;
    case KeyAction::ScrubBack: playback_.scrub(-controls_.scrub_seconds); return;
    case KeyAction::ScrubForward: playback_.scrub(controls_.scrub_seconds); return;
    case KeyAction::Faster: playback_.faster(); return;
    case KeyAction::Slower: playback_.slower(); return;
    case KeyAction::Home: playback_.home(); return;
    case KeyAction::End: playback_.end(); return;
    case KeyAction::ToggleLooping:
      playback_.toggle_looping();
      message(playback_.looping() ? "loop on" : "loop off");
      return;
    default: return;
  }
}

void ViewerState::perform_edit(KeyAction action, int) {
  if (!require_editing()) return;
  switch (action) {
    case KeyAction::SelectNext:
    case KeyAction::SelectPrevious:
      if (action == KeyAction::SelectPrevious) editor_.select_previous();
      else editor_.select_next();
      message("selected knot " + std::to_string(*editor_.selection()));
      return;
    case KeyAction::InsertAtPathCamera: apply(editor_.insert_at_param(path_camera().param)); return;
    case KeyAction::InsertAtFreeCamera: apply(editor_.insert_at_point(free_camera_.position())); return;
    case KeyAction::DeleteKnot:
      if (require_selection()) apply(editor_.delete_knot(*editor_.selection()));
      return;
    case KeyAction::ToggleBroken:
      if (require_selection()) apply(editor_.toggle_broken(*editor_.selection()));
      return;
    case KeyAction::ResetTangents:
      if (require_selection()) apply(editor_.reset_tangents(*editor_.selection()));
      return;
    case KeyAction::CycleEase: apply(editor_.cycle_ease()); return;
    case KeyAction::CycleOrientation: apply(editor_.cycle_orientation(scene_center())); return;
    default: return;
  }
}

void ViewerState::nudge(const glm::dvec3& axis, int mods) {
  if (!require_editing() || !require_selection()) return;
  const double step = controls_.nudge * move_scale() * ((mods & GLFW_MOD_SHIFT) ? 10 : 1);
  apply(editor_.translate_knot(*editor_.selection(), axis * step));
}

void ViewerState::escape() {
  if (editor_.selection()) {
    editor_.select(std::nullopt);
  } else if (editor_.modified() && !quit_armed_) {
    quit_armed_ = true;
    message("unsaved edits: Ctrl+S saves them, Esc again quits");
  } else {
    close_requested_ = true;
  }
}

void ViewerState::queue_numbered_screenshot() {
  for (int n = 1; n < 100000; ++n) {
    char name[64];
    std::snprintf(name, sizeof name, "flythrough_view_%05d.png", n);
    if (!std::filesystem::exists(name)) {
      pending_screenshots_.push_back(name);
      return;
    }
  }
}

}  // namespace flythrough
