// ScriptRunner: runs a ViewScript (view_script.h) against a ViewerState between frames, through the
// same actions keys and the mouse use. Waits (wait, wait-key, wait-reload, wait-check, screenshot) hold the
// script until their condition holds; a failing command or a timed-out wait ends the run with an
// error naming the script line.
//
//   ScriptRunner runner(std::move(script), "demo.txt", 30);
//   runner.key_received({GLFW_KEY_RIGHT, 0});           // from the window system, for wait-key
//   if (!runner.step(state, viewport)) return runner.finished();  // quit, or the error
#pragma once

#include "base/error.h"
#include "viewer/key_chord.h"
#include "viewer/view_script.h"
#include "viewer/viewer_state.h"

#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace flythrough {

class ScriptRunner {
 public:
  ScriptRunner(ViewScript script, std::string name, double wait_timeout_s)
      : script_(std::move(script)), name_(std::move(name)), wait_timeout_s_(wait_timeout_s) {}

  // A key press from the window system: what wait-key waits for.
  void key_received(const KeyChord& chord) { received_keys_.push_back(chord); }
  // Commands are left to run (or to wait for).
  bool running() const { return pc_ < script_.size(); }
  // Runs commands until one has to wait; false once the viewer should stop (see finished()).
  bool step(ViewerState& state, const Viewport& viewport);
  // Set by quit (success) or by a failure ("SCRIPT:LINE: COMMAND: why").
  const std::optional<Status>& finished() const { return finished_; }

 private:
  using Clock = std::chrono::steady_clock;
  enum class Wait { None, Time, Key, Reload, Check, Screenshot };

  bool wait_done(const ScriptCommand& command, const ViewerState& state);
  bool start_wait(const ScriptCommand& command, ViewerState& state);
  Status run_command(const ScriptCommand& command, ViewerState& state, const Viewport& viewport);
  Status run_mouse(const ScriptCommand& command, ViewerState& state, const Viewport& viewport);
  void fail(const ScriptCommand& command, const std::string& why);

  ViewScript script_;
  std::string name_;
  double wait_timeout_s_;
  size_t pc_ = 0;
  Wait wait_ = Wait::None;
  Clock::time_point wait_start_ = Clock::now();
  double wait_seconds_ = 0;
  int wait_reloads_ = 0;
  int reloads_at_previous_command_ = 0;  // state.reloads() when the command before this one started
  std::vector<KeyChord> received_keys_;  // window-system key presses not yet consumed by wait-key
  std::optional<Status> finished_;
};

}  // namespace flythrough
