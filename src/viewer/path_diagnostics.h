// What the viewer shows of `flythrough check` (docs/check.md) for the path being edited: per frame of the
// grid the clearance, speed, jerk and angular velocity, and the frames of each finding (collision,
// near-clip, empty-view, and a --max-* limit exceeded). The checks live in src/inspect, which only the app
// includes; the app hands the viewer a PathChecker that runs them, so the viewer stays free of Embree.
// DiagnosticsWorker runs the checker on its own thread, one run at a time and at most one start per
// interval, so dragging a knot re-checks a few times a second while frames keep drawing.
//
//   DiagnosticsWorker worker(checker, 0.25);
//   worker.update(editor.path(), scene, editor.revision(), Clock::now());   // every loop turn
//   if (worker.poll()) state.set_diagnostics(*worker.latest(), worker.latest_revision());
//   worker.wait();                                                          // before the scene goes
#pragma once

#include "base/error.h"
#include "motion/camera_path.h"
#include "scene/scene.h"

#include <chrono>
#include <functional>
#include <future>
#include <optional>
#include <string>
#include <vector>

namespace flythrough {

struct FrameDiagnostics {
  std::optional<double> clearance;  // scene units to the nearest triangle; none: no geometry
  double speed = 0;                 // units / s
  double jerk = 0;                  // |p'''|, units / s^3
  double angular_velocity = 0;      // deg / s
};

// The frames of one kind of finding, increasing, as `check` lists them.
struct FindingFrames {
  std::string kind;  // collision, near-clip, empty-view, seam, jerk, angular-velocity, angular-acceleration
  std::vector<int> frames;
  std::string message;  // check's one-line summary ("camera passes through geometry at frames 50-52")
};

struct PathDiagnostics {
  std::vector<FrameDiagnostics> frames;  // index = frame of the grid
  std::vector<FindingFrames> findings;
};

// Runs the checks for `path` over `scene` on the viewer's frame grid (the app's check_path; any thread).
using PathChecker = std::function<Result<PathDiagnostics>(const CameraPath& path, const Scene& scene)>;

// The first frame of the next (forward) or previous run of finding frames after / before `frame`, wrapping
// around the grid; none when there are no findings. Frames of one run (consecutive numbers of any kind)
// are one stop, so the key walks from crossing to crossing, not frame by frame.
std::optional<int> next_finding_frame(const PathDiagnostics& diagnostics, int frame, bool forward);

// The findings at `frame`, in the order `check` lists kinds.
std::vector<const FindingFrames*> findings_at(const PathDiagnostics& diagnostics, int frame);

class DiagnosticsWorker {
 public:
  using Clock = std::chrono::steady_clock;

  DiagnosticsWorker(PathChecker checker, double min_interval_s)
      : checker_(std::move(checker)), min_interval_s_(min_interval_s) {}
  ~DiagnosticsWorker() { wait(); }
  DiagnosticsWorker(const DiagnosticsWorker&) = delete;
  DiagnosticsWorker& operator=(const DiagnosticsWorker&) = delete;

  // Starts checking `path` (copied) for `revision` when that revision was not started yet, no run is in
  // flight and `min_interval_s` has passed since the last start. `scene` must stay alive until the run
  // ends: call wait() before replacing it.
  void update(const CameraPath& path, const Scene& scene, int revision, Clock::time_point now);
  // Takes a finished run's result; true when latest() (or error()) changed.
  bool poll();
  // Blocks until the run in flight (if any) ends; poll() then takes it.
  void wait();
  bool running() const { return running_.valid(); }

  const std::optional<PathDiagnostics>& latest() const { return latest_; }
  int latest_revision() const { return latest_revision_; }
  // Why the last run failed (Embree would not start); cleared by a later success.
  const std::optional<Error>& error() const { return error_; }

 private:
  PathChecker checker_;
  double min_interval_s_;
  std::future<Result<PathDiagnostics>> running_;
  int running_revision_ = -1, started_revision_ = -1;
  std::optional<Clock::time_point> last_start_;
  std::optional<PathDiagnostics> latest_;
  int latest_revision_ = -1;
  std::optional<Error> error_;
};

}  // namespace flythrough
