// What a frame of the fly-through is drawn with, in one place for every program that draws one:
// the camera view of a path sample and the render target it is drawn into. `flythrough render`
// and the viewer both call these, so the viewer shows the frame `render` writes (same camera, same
// framebuffer layout at the same size and samples).
//
//   const flythrough::CameraSample sample = path.at(frame / fps);
//   auto target = flythrough::RenderTarget::create(context, flythrough::frame_target(1280, 720, 4));
//   renderer.draw(*target, flythrough::frame_view(sample));
#pragma once

#include "motion/camera_path.h"
#include "render/camera_view.h"
#include "render/render_target.h"

namespace flythrough {

// The pinhole camera of a path sample: its position, forward and up, and its vertical fov.
ViewCamera frame_view(const CameraSample& camera);

// The framebuffer a frame is drawn into: width x height, `samples` MSAA samples, 24-bit depth and two
// readback slots (readback of one frame overlaps drawing of the next).
RenderTargetDesc frame_target(int width, int height, int samples);

}  // namespace flythrough
