// CameraTrack: a camera move as poses at key times, the form every interchange format holds (a glTF
// animation, nerfstudio's camera_path, COLMAP's images, transforms.json's frames). bake_track samples
// a CameraPath on its render frame grid; path_from_track turns keys back into a path v1 spec that
// passes through every key exactly (knot-times timing at the key times, keyed orientation, fov keys).
//
//   CameraTrack track = bake_track(path, 30);              // one key per frame of the grid
//   Result<PathSpec> spec = path_from_track(track, "camera.gltf");
//   std::string text = write_path_json(*spec);
#pragma once

#include "base/error.h"
#include "motion/camera_path.h"

#include <string>
#include <vector>

namespace flythrough {

struct CameraKey {
  double t = 0;  // seconds
  dvec3 position{0};
  dquat rotation{1, 0, 0, 0};  // camera-to-world, glTF camera: looks down local -Z, +Y up
  double fov_deg = 60;         // vertical
};

struct CameraTrack {
  std::vector<CameraKey> keys;  // times strictly increasing, the first at 0
  double fps = kDefaultFps;     // the frame rate the keys were baked at (or the file's)
  bool closed = false;          // a loop: the move returns to keys[0] at `duration`
  double duration = 0;          // the move's length: the last key's time, or later for a loop
};

// The rotation of a camera frame (columns right, up, -forward), unit, w >= 0.
dquat rotation_of(const CameraFrame& frame);
// The frame a rotation gives (forward = q (0,0,-1), up = q (0,1,0)).
CameraFrame frame_of(const dquat& rotation);

// Keys at the render frame grid t_k = k / fps (closed paths without the duplicate end frame).
// Consecutive rotations are kept in one hemisphere (q and -q are one rotation), so formats that
// interpolate quaternions component-wise take the short way.
CameraTrack bake_track(const CameraPath& path, double fps);

// The key times of `track`'s knots when it is a path's own knots: the time the camera passes knot
// i (knot-times: the file's times; arc-length: found by bisection on the timing curve to 1e-12 s).
std::vector<double> knot_times(const CameraPath& path);

// A path v1 spec through every key (needs >= 2 keys at distinct positions, 3 for a loop); `file`
// labels errors. The spec is checked by writing and re-reading it.
Result<PathSpec> path_from_track(const CameraTrack& track, const std::string& file);

// A float32 key time grid recovered: when every time is float(k / F) for one frame rate F of at most
// three decimals, the times become k / F exactly and fps F (glTF stores times as float32).
void snap_to_frame_grid(CameraTrack& track);

}  // namespace flythrough
