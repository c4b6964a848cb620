#include "viewer/script_runner.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace flythrough {

namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

Status failure(std::string what) { return fail("", "", std::move(what)); }

Status knot_exists(const ScriptCommand& c, const ViewerState& state) {
  if (c.knot >= 0 && c.knot < state.editor().knot_count()) return {};
  return failure("no knot " + std::to_string(c.knot) + " (the path has " + std::to_string(state.editor().knot_count()) +
                 ")");
}

// The edit done, or its refusal as the error.
Status edit(ViewerState& state, const EditResult& result) {
  if (state.apply(result)) return {};
  return fail(result.error());
}

// " clearance=... findings=collision,near-clip" at the current frame, then the newline.
std::string check_state(const ViewerState& state) {
  const auto& diagnostics = state.diagnostics();
  const int frame = state.playback().frame();
  double clearance = std::nan("");
  std::string kinds = diagnostics ? "" : "?";
  if (diagnostics) {
    if (frame >= 0 && frame < static_cast<int>(diagnostics->frames.size()))
      clearance = diagnostics->frames[static_cast<std::size_t>(frame)].clearance.value_or(clearance);
    for (const FindingFrames& finding : diagnostics->findings) kinds += (kinds.empty() ? "" : ",") + finding.kind;
    if (kinds.empty()) kinds = "none";
  }
  char text[64];
  std::snprintf(text, sizeof text, " clearance=%.17g", clearance);
  return text + (" findings=" + kinds) + "\n";
}

void print_state(const ViewerState& state) {
  const CameraSample cam = state.path_camera();
  const ViewCamera view = state.current_view();
  const Playback& playback = state.playback();
  const PathEditor& editor = state.editor();
  char line[512];
  std::snprintf(line, sizeof line,
                "t=%.17g frame=%d s=%.17g u=%.17g speed=%g camera=%s position=%.17g,%.17g,%.17g knots=%d selected=%d "
                "playing=%d overlay=%d modified=%d",
                playback.time(), playback.frame(), cam.s, cam.param, playback.speed(), state.camera_name().c_str(),
                view.position.x, view.position.y, view.position.z, editor.knot_count(),
                editor.selection() ? *editor.selection() : -1, playback.playing() ? 1 : 0, state.show_overlay() ? 1 : 0,
                editor.modified() ? 1 : 0);
  std::fputs(line, stdout);
  std::fputs(check_state(state).c_str(), stdout);
  std::fflush(stdout);
}

}  // namespace

void ScriptRunner::fail(const ScriptCommand& command, const std::string& why) {
  finished_ = failure(name_ + ":" + std::to_string(command.line) + ": " + command.text + ": " + why);
}

Status ScriptRunner::run_mouse(const ScriptCommand& c, ViewerState& state, const Viewport& viewport) {
  if (state.mode() != CameraMode::Free)
    return failure("mouse editing needs the free camera (camera free, or pose ...)");
  const auto& n = c.numbers;
  glm::dvec2 from(0), to(0);
  if (c.op == ScriptOp::DragKnot) {
    if (auto known = knot_exists(c, state); !known) return known;
    const auto p = state.knot_on_screen(c.knot, viewport);
    if (!p) return failure("knot " + std::to_string(c.knot) + " is behind the camera");
    from = *p;
    to = *p + glm::dvec2(n[0], n[1]);
  } else {
    from = {n[0], n[1]};
    to = c.op == ScriptOp::Drag ? glm::dvec2(n[2], n[3]) : from;
  }
  state.cursor_moved(from, viewport);
  state.mouse_button(GLFW_MOUSE_BUTTON_LEFT, true, from, viewport);
  const auto& drag = state.drag();
  if (c.op == ScriptOp::DragKnot && (!drag || drag->knot != c.knot || drag->handle)) {
    state.mouse_button(GLFW_MOUSE_BUTTON_LEFT, false, from, viewport);
    return failure("clicking knot " + std::to_string(c.knot) + " where it shows did not pick it");
  }
  constexpr int kSteps = 8;  // a drag is several cursor moves, as a hand makes it
  if (c.op != ScriptOp::Click)
    for (int i = 1; i <= kSteps; ++i) state.cursor_moved(from + (to - from) * (double(i) / kSteps), viewport);
  state.mouse_button(GLFW_MOUSE_BUTTON_LEFT, false, to, viewport);
  return {};
}

Status ScriptRunner::run_command(const ScriptCommand& c, ViewerState& state, const Viewport& viewport) {
  const auto& n = c.numbers;
  const auto knot_edit = [&](auto&& make_edit) -> Status {
    if (auto known = knot_exists(c, state); !known) return known;
    return edit(state, make_edit(state.editor()));
  };
  Playback& playback = state.playback();
  state.mark_dirty();
  switch (c.op) {
    case ScriptOp::Key: state.press_key(c.key.key, c.key.mods, false); return {};
    case ScriptOp::WaitKey:
    case ScriptOp::Wait:
    case ScriptOp::WaitReload:
    case ScriptOp::WaitCheck:
    case ScriptOp::Screenshot: return {};  // waits: handled by step
    case ScriptOp::Frame:
      if (c.knot >= playback.frame_count())
        return failure("no frame " + std::to_string(c.knot) + " (the grid has " +
                       std::to_string(playback.frame_count()) + ")");
      playback.set_playing(false);
      playback.go_to_frame(c.knot);
      return {};
    case ScriptOp::Time:
      playback.set_playing(false);
      playback.set_time(n[0]);
      return {};
    case ScriptOp::Play: playback.set_playing(true); return {};
    case ScriptOp::Pause: playback.set_playing(false); return {};
    case ScriptOp::Camera: state.set_camera(c.word); return {};
    case ScriptOp::Pose: state.set_pose({n[0], n[1], n[2]}, {n[3], n[4], n[5]}); return {};
    case ScriptOp::Overlay: state.set_show_overlay(c.word == "on"); return {};
    case ScriptOp::Hud: state.set_show_hud(c.word == "on"); return {};
    case ScriptOp::Help: state.set_show_help(c.word == "on"); return {};
    case ScriptOp::Select:
      if (c.knot >= 0) {
        if (auto known = knot_exists(c, state); !known) return known;
      }
      state.select(c.knot >= 0 ? std::optional<int>(c.knot) : std::nullopt);
      return {};
    case ScriptOp::Move: return knot_edit([&](PathEditor& e) { return e.move_knot(c.knot, {n[0], n[1], n[2]}); });
    case ScriptOp::Translate:
      return knot_edit([&](PathEditor& e) { return e.translate_knot(c.knot, {n[0], n[1], n[2]}); });
    case ScriptOp::InsertParam: return edit(state, state.editor().insert_at_param(n[0]));
    case ScriptOp::InsertAt: return edit(state, state.editor().insert_at_point({n[0], n[1], n[2]}));
    case ScriptOp::Delete: return knot_edit([&](PathEditor& e) { return e.delete_knot(c.knot); });
    case ScriptOp::Break: return knot_edit([&](PathEditor& e) { return e.toggle_broken(c.knot); });
    case ScriptOp::ResetTangents: return knot_edit([&](PathEditor& e) { return e.reset_tangents(c.knot); });
    case ScriptOp::Tangent:
      return knot_edit([&](PathEditor& e) {
        return e.set_tangent(c.knot, c.word == "in" ? TangentHandle::In : TangentHandle::Out, {n[0], n[1], n[2]});
      });
    case ScriptOp::Ease: return edit(state, state.editor().cycle_ease());
    case ScriptOp::Orientation: return edit(state, state.editor().cycle_orientation(state.scene_center()));
    case ScriptOp::Undo: return edit(state, state.editor().undo());
    case ScriptOp::Redo: return edit(state, state.editor().redo());
    case ScriptOp::Click:
    case ScriptOp::Drag:
    case ScriptOp::DragKnot: return run_mouse(c, state, viewport);
    case ScriptOp::Save:
      if (!state.save(c.word.empty() ? state.save_file() : c.word)) return failure(state.status());
      return {};
    case ScriptOp::Reload: state.reload("script"); return {};
    case ScriptOp::Print: print_state(state); return {};
    case ScriptOp::Quit: finished_ = Status{}; return {};
  }
  return {};
}

// Whether the wait of `c` (the current command) is over; a timeout ends the script.
bool ScriptRunner::wait_done(const ScriptCommand& c, const ViewerState& state) {
  const double waited = seconds_since(wait_start_);
  bool done = false;
  switch (wait_) {
    case Wait::Time: done = waited >= wait_seconds_; break;
    case Wait::Screenshot: done = state.pending_screenshots().empty(); break;
    case Wait::Reload: done = state.reloads() > wait_reloads_; break;
    case Wait::Check: done = state.diagnostics_current(); break;
    case Wait::Key: {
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
    case Wait::None: break;
  }
  if (!done && wait_ != Wait::Time && wait_ != Wait::Screenshot && waited > wait_timeout_s_) {
    const std::string limit = std::to_string(int(wait_timeout_s_)) + " s";
    fail(c, wait_ == Wait::Key      ? "no such key press within " + limit
            : wait_ == Wait::Reload ? "the path file did not change within " + limit
                                    : "the path check did not finish within " + limit);
  }
  return done;
}

// Starts the wait `c` is, if it is one; true when it is.
bool ScriptRunner::start_wait(const ScriptCommand& c, ViewerState& state) {
  switch (c.op) {
    case ScriptOp::Wait:
      wait_ = Wait::Time;
      wait_seconds_ = c.numbers[0];
      return true;
    case ScriptOp::WaitKey: wait_ = Wait::Key; return true;
    case ScriptOp::WaitReload:
      // Counted from the start of the command before: a change made once that command is seen to
      // be done (a screenshot on disk) may be reloaded before this wait starts, and still counts.
      wait_ = Wait::Reload;
      wait_reloads_ = reloads_at_previous_command_;
      return true;
    case ScriptOp::WaitCheck:
      state.request_checks();
      wait_ = Wait::Check;
      return true;
    case ScriptOp::Screenshot:
      state.pending_screenshots().push_back(c.word);
      wait_ = Wait::Screenshot;
      state.mark_dirty();
      return true;
    default: return false;
  }
}

bool ScriptRunner::step(ViewerState& state, const Viewport& viewport) {
  while (pc_ < script_.size() && !finished_) {
    const ScriptCommand& c = script_[pc_];
    if (wait_ != Wait::None) {
      if (!wait_done(c, state)) return !finished_;
      wait_ = Wait::None;
      ++pc_;
      continue;
    }
    wait_start_ = Clock::now();
    const int reloads_now = state.reloads();
    const bool waits = start_wait(c, state);
    reloads_at_previous_command_ = reloads_now;
    if (waits) {
      // The frame about to be drawn is the one a screenshot writes.
      if (c.op == ScriptOp::Screenshot) return true;
      continue;
    }
    if (auto done = run_command(c, state, viewport); !done) {
      fail(c, done.error().message());
      return false;
    }
    ++pc_;
  }
  return !finished_;
}

}  // namespace flythrough
