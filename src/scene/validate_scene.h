// Checks that a Scene's indices and sizes are consistent, so that code uploading or drawing it may
// trust them: a Scene may be built in memory, not only by the loader, and every build type checks.
// The error's `where` names the object (e.g. "primitives[0]"), its `what` the problem.
//
//   if (flythrough::Status valid = flythrough::validate_scene(scene); !valid) {
//     std::cerr << valid.error().message() << "\n";  // primitives[0]: indices[5] = 9 is out of range (8 vertices)
//   }
#pragma once

#include "base/error.h"
#include "scene/scene.h"

namespace flythrough {

// Success when every image has width * height * 4 bytes, every texture, material, primitive and
// draw index is in range, sampler modes are glTF's, per-vertex arrays match the positions and
// indices form whole triangles; else the first problem found, in the order images, textures,
// materials, primitives, draws.
Status validate_scene(const Scene& scene);

}  // namespace flythrough
