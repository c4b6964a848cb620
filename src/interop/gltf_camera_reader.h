// Reads a camera's move out of a glTF document: the node that holds the camera, its own animation
// channels (translation, rotation; LINEAR, STEP or CUBICSPLINE samplers, float data) and an animated
// yfov (KHR_animation_pointer "/cameras/N/perspective/yfov"), under its parents' static transforms.
// One key per distinct key time of those channels, in world space. A small reader of its own, apart
// from src/scene's loader: it needs the animation data only for this one node.
//
//   Result<GltfFile> file = read_gltf_file("flight.glb");
//   Result<CameraTrack> track = read_gltf_camera(*file, "");   // "" first animated camera, "2", "Camera"
#pragma once

#include "base/error.h"
#include "interop/camera_track.h"
#include "interop/gltf_file.h"

#include <string>

namespace flythrough {

// `camera`: "" (the first camera node with an animation, else the first camera node), a camera
// index N (the first node holding cameras[N]), or a node or camera name. A static camera gives one key.
Result<CameraTrack> read_gltf_camera(const GltfFile& file, const std::string& camera);

}  // namespace flythrough
