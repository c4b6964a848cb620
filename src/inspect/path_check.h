// The per-frame checks of a camera path against its scene, GL-free (docs/check.md): for every frame of the
// grid the motion (motion/motion_derivatives.h: speed, acceleration, jerk, angular velocity and
// acceleration, fov rate), the clearance (nearest triangle of the scene posed at t), the coverage (share of
// a grid of view rays that hit geometry), near clip (geometry in view nearer than the near plane) and the
// frames where the camera passes through a triangle between two positions (sub-frame segments). What
// `flythrough check` prints and `render` warns about; the limits on the motion are the app's.
//
//   CheckSettings settings{.fps = 30, .aspect = 16.0 / 9, .near_plane = [](const CameraSample&, const Aabb&) { return 0.1; }};
//   settings.frames = {0, 1, 2};
//   Result<PathCheck> check = check_path(path, scene, &selection, settings);
//   for (int frame : check->collision_frames) ...
#pragma once

#include "base/error.h"
#include "motion/camera_path.h"
#include "motion/motion_derivatives.h"
#include "scene/animate.h"
#include "scene/scene.h"

#include <functional>
#include <optional>
#include <vector>

namespace flythrough {

// Sub-frame collision steps between frames k and k + 1: max(kMinSubsteps, ceil(chord / clearance_k)),
// at most kMaxSubsteps, so a step is no longer than the clearance where the camera starts it (a straight
// step shorter than the clearance cannot reach a triangle), and at least 8 (the rule).
inline constexpr int kMinSubsteps = 8;
inline constexpr int kMaxSubsteps = 1024;

struct CheckSettings {
  std::vector<int> frames;  // frame numbers on the grid t = k / fps, increasing
  double fps = 30;
  double aspect = 16.0 / 9;  // width / height of the image
  // The near plane's distance for a camera and the world bounds of the geometry as posed (the renderer's rule,
  // from the app: the renderer's planes follow its posed bounds too); unset: no near-clip check.
  std::function<double(const CameraSample&, const Aabb&)> near_plane;
  bool motion = true;                     // the motion derivatives per frame (render's pre-check leaves them out)
  bool coverage = true;                   // the view-ray grid (coverage; near clip also uses it)
  int grid_width = 32, grid_height = 18;  // view rays: cell centres of this grid over the image
};

struct FrameCheck {
  int frame = 0;
  double time = 0;
  MotionDerivatives motion;
  std::optional<double> clearance;  // nullopt: no geometry
  double coverage = 0;
  bool near_clip = false;
};

struct PathCheck {
  std::vector<FrameCheck> frames;
  std::vector<int> collision_frames;  // the frame nearest each crossing, increasing, each once
  std::vector<int> near_clip_frames;
  std::size_t triangles = 0;  // in the rest pose
  bool animated = false;      // the geometry was posed per frame
};

// `selection` nullptr or empty: the rest pose for every frame. An Error only when Embree does not start.
Result<PathCheck> check_path(const CameraPath& path, const Scene& scene, const AnimationSelection* selection,
                             const CheckSettings& settings);

}  // namespace flythrough
