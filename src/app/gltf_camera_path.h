// `render SCENE --camera gltf:N|gltf:NAME`: the scene's own camera as the camera path. An animated
// camera becomes the keyed path `path from-gltf` prints (exact at every key); a static one becomes a
// one-frame path at its pose (two knots, the second a hair ahead, never reached by a frame).
//
//   Result<PathSpec> spec = gltf_camera_path("Cameras.gltf", "gltf:0");
#pragma once

#include "base/error.h"
#include "motion/path_spec.h"

#include <string>

namespace flythrough {

// `option` is the --camera value ("gltf:N" or "gltf:NAME"); errors name --camera or the scene.
// `allow_outside_links`: --allow-outside-links, as for the scene loader (buffer files by link).
Result<PathSpec> gltf_camera_path(const std::string& scene_file, const std::string& option,
                                  bool allow_outside_links = false);

}  // namespace flythrough
