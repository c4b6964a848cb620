// The camera move in the pose files of the NeRF / splatting tools: nerfstudio's camera_path.json
// (what `ns-render camera-path` reads), a COLMAP text model (cameras.txt, images.txt, points3D.txt)
// and, read back, nerfstudio camera paths and NeRF transforms.json (our cameras.json). docs/interop.md
// says which convention each uses and what each keeps.
//
//   std::string text = nerfstudio_camera_path(path, bake_track(path, 30), 1280, 720);
//   ColmapModel model = colmap_model(track, 1280, 720);
//   Result<CameraTrack> track = read_nerfstudio(text, "camera_path.json", false);
#pragma once

#include "base/error.h"
#include "interop/camera_track.h"

#include <string>
#include <string_view>

namespace flythrough {

// keyframes at the path's knots (transition = time to the next knot), the baked camera_path (one
// pose per key: camera_to_world row-major 4x4 flattened, vertical fov in degrees, aspect), size,
// fps, seconds, camera_type perspective, is_cycle for loops.
std::string nerfstudio_camera_path(const CameraPath& path, const CameraTrack& track, int width, int height);

// The poses of a nerfstudio camera path: the baked camera_path at t = k / fps (a loop when is_cycle,
// lasting `seconds`), or, with `keyframes` (or when camera_path is absent), the keyframes with
// their transitions as the times between them. Fov kept per key.
Result<CameraTrack> read_nerfstudio(std::string_view text, const std::string& file, bool keyframes);

// NeRF transforms.json (cameras.json): frames in the order given, at their "time" (else k / 30 s),
// each frame's transform_matrix (OpenGL camera-to-world) and fov from fl_y / h or camera_angle_x.
Result<CameraTrack> read_transforms(std::string_view text, const std::string& file);

struct ColmapModel {
  std::string cameras, images, points3D;  // the three text files
};

// One PINHOLE camera (one per image when the fov changes), images named like render's frames
// (frame_00000.png), world-to-camera quaternion QW QX QY QZ and translation in COLMAP's camera
// axes (X right, Y down, Z forward).
ColmapModel colmap_model(const CameraTrack& track, int width, int height);

// COLMAP's world-to-camera rotation (as a unit quaternion w >= 0) and translation of a key.
void colmap_pose(const CameraKey& key, dquat& rotation, dvec3& translation);

}  // namespace flythrough
