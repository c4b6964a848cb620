// `flythrough check`'s report of a path's per-frame checks (inspect/path_check.h): the findings against the
// limits (collision, near-clip, empty-view, seam, jerk, angular-velocity, angular-acceleration), the JSON
// document (docs/check.md's schema), the per-frame CSV, the human summary, and the one-line warnings that
// `render` prints before its first frame. Units in the report: scene units, seconds, degrees.
//
//   CheckLimits limits;                                   // --max-* options; unset: not checked
//   CheckReport report = make_check_report(check, path, limits);
//   std::cout << check_summary(report, {.scene = "a.glb", .path = "a.json"});
//   return report.findings.empty() ? kExitOk : kExitFindings;
#pragma once

#include "base/error.h"
#include "app/render_inputs.h"
#include "inspect/path_check.h"
#include "motion/camera_path.h"
#include "motion/motion_derivatives.h"
#include "scene/animate.h"
#include "scene/scene.h"
#include "viewer/path_diagnostics.h"

#include <optional>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace flythrough {

// Below this share of the view rays hitting geometry a frame is `empty-view` (docs/check.md: why 0.005).
inline constexpr double kDefaultMinCoverage = 0.005;

struct CheckLimits {
  std::optional<double> max_acceleration_jump;     // units / s^2, at knots and ease points
  std::optional<double> max_jerk;                  // units / s^3
  std::optional<double> max_angular_velocity;      // deg / s
  std::optional<double> max_angular_acceleration;  // deg / s^2
  double min_coverage = kDefaultMinCoverage;       // 0..1
};

struct Finding {
  std::string kind;             // collision, near-clip, empty-view, seam, jerk, angular-velocity, angular-acceleration
  std::string frames;           // a --frames spec
  std::string message;          // one line, the summary's
  std::vector<int> frame_list;  // the same frames, increasing
};

struct CheckReport {
  PathCheck check;
  std::vector<MotionJump> knots, ease_points;
  std::vector<Finding> findings;
  double fps = 30;
  CheckLimits limits;
};

// Runs the checks of the loaded inputs' path at `frames` (increasing), with the renderer's near plane (the
// 24-bit depth rule of render/camera_view.h over the scene's bounds) and its animation; `full` adds the
// motion and the coverage grid (render's pre-check runs collision and near clip only).
Result<PathCheck> check_inputs(const LoadedInputs& inputs, std::vector<int> frames, double aspect, bool full);

CheckReport make_check_report(PathCheck check, const CameraPath& path, double fps, const CheckLimits& limits);

// The --max-* and --min-coverage options of `check` (and `view`, whose HUD and overlay show the findings).
void add_check_limit_options(CLI::App* sub, CheckLimits& limits);

// What the viewer shows of a report (viewer/path_diagnostics.h): each frame's numbers (index = frame; the
// report must cover frames 0..N-1) and the findings.
PathDiagnostics path_diagnostics(const CheckReport& report);

// The viewer's checker: check's full checks of every frame of the grid at `fps` (none: the path's own
// rate), with the renderer's near plane, `animation` posed per frame, and `limits`. Runs on any thread.
PathChecker view_path_checker(AnimationSelection animation, std::optional<double> fps, double aspect,
                              CheckLimits limits);

struct CheckNames {
  std::string scene, path;
};

std::string check_json(const CheckReport& report, const CheckNames& names);
std::string check_csv(const CheckReport& report);
std::string check_summary(const CheckReport& report, const CheckNames& names);

// "camera passes through geometry at frames 50-52, 68, 76": the collision and near-clip findings'
// messages for render's warnings (frame numbers only, no limits).
std::vector<std::string> geometry_warnings(const PathCheck& check);

// "50-52, 68, 76": a frame list as render's warning and the summary say it.
std::string frames_text(const std::vector<int>& frames);

}  // namespace flythrough
