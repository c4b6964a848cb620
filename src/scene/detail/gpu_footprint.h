// What the renderer's GPU copy of a loaded scene will allocate (internal to src/scene), charged to the
// load's budget before the scene is handed over: with llvmpipe every GPU byte is host memory too, so
// a file whose counts are small but whose GPU copy is huge is refused at load, naming the object.
//
//   if (Status s = charge_gpu_upload(ctx, scene); !s) return s;  // the last step of a load
#pragma once

#include "scene/detail/load_context.h"
#include "scene/scene.h"

namespace flythrough::detail {

// Charges the vertex arrays, index buffers and images (pixels plus 1/3 for mips), and what
// render/deform.cpp builds: each used skin's joint matrices (scene/deform.h's usable_joints, 64 bytes
// each, in the data texture and its staging copy) and the renderer's copy of the skins and node
// matrices, each instanced draw's matrices (the GPU buffer and the renderer's copy of the draw), each
// morphed primitive's delta texture (16 bytes per vertex, slot and target, plus the staging copy)
// and each skinned primitive's JOINTS/WEIGHTS buffer (as floats, plus the staging copy).
Status charge_gpu_upload(LoadContext& ctx, const Scene& scene);

}  // namespace flythrough::detail
