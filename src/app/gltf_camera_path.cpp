#include "app/gltf_camera_path.h"

#include "interop/camera_track.h"
#include "interop/gltf_camera_reader.h"
#include "interop/gltf_file.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace flythrough {

Result<PathSpec> gltf_camera_path(const std::string& scene_file, const std::string& option, bool allow_outside_links) {
  if (option.rfind("gltf:", 0) != 0 || option.size() == 5)
    return fail("", "--camera", "expected gltf:N or gltf:NAME (a camera of the scene), got " + quoted(option));
  if (scene_file.empty()) return fail("", "--camera", "needs a scene file (the embedded default scene has no camera)");
  auto file = read_gltf_file(scene_file);
  if (!file) return fail(file.error());
  file->allow_outside_links = allow_outside_links;
  auto track = read_gltf_camera(*file, option.substr(5));
  if (!track) return fail(track.error());
  if (track->keys.size() > 1) return path_from_track(*track, scene_file);
  // A still camera: one frame (duration half a frame at 30 fps) exactly at its pose.
  const CameraKey& key = track->keys.front();
  const CameraFrame frame = frame_of(key.rotation);
  const double hair = 1e-6 * std::max(1.0, glm::length(key.position));
  PathSpec spec;
  spec.fps = kDefaultFps;
  spec.duration = 0.5 / spec.fps;
  spec.fov = key.fov_deg;
  spec.curve.points = {KnotSpec{key.position, {}, {}}, KnotSpec{key.position + frame.forward * hair, {}, {}}};
  spec.timing.mode = TimingMode::KnotTimes;
  spec.timing.times = {0, spec.duration};
  spec.orientation.mode = OrientationMode::Keyed;
  spec.orientation.rotations = {key.rotation, key.rotation};
  return spec;
}

}  // namespace flythrough
