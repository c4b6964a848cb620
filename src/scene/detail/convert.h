// Turning a parsed tinygltf::Model into our Scene (internal to src/scene): validates what tinygltf
// does not (indices, hierarchy, references), decodes geometry to float/uint32 triangle lists,
// flattens the chosen scene's node tree into draw instances without recursion, and fills materials,
// textures, lights, cameras, bounds and statistics.
//
//   Scene scene;
//   if (Status s = convert_model(ctx, model, image_warned, scene); !s) return s;
#pragma once

#include "base/error.h"
#include "scene/detail/load_context.h"
#include "scene/scene.h"
#include "scene/detail/tinygltf_config.h"

#include <vector>

namespace flythrough::detail {

// `image_warned[i]` is true when image i was already reported (missing file, undecodable), so it
// gets its fallback without a second warning. The model's pixel buffers are moved into the scene.
Status convert_model(LoadContext& ctx, tinygltf::Model& model, const std::vector<bool>& image_warned, Scene& scene);

// The stand-in for a missing image: 8x8 pixels, magenta and black in 2x2 cells.
SceneImage fallback_image(std::string name);

}  // namespace flythrough::detail
