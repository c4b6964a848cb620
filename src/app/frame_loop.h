// The offscreen frame loop: draws frames of a camera path into a render target, reads each back and
// hands its pixels to a sink, in frame order. Drawing and readback overlap: the GL thread draws frame
// k+1 while frame k's pixels are copied out (the target's readback slots). `flythrough render`
// calls it with a PNG sink (png_frame_sink.h); a render-farm chunk calls it with its own frame list
// and a video encoder with its own sink. Which frames to draw is chosen before, GL-free:
//
//   auto frames = select_frames(options.frames, inputs.frame_count);          // --frames, or all (lazy)
//   std::vector<int> to_render = drop_frames(*frames, [&](int k) { return done(k); });
//   PngFrameSink sink(out_dir, inputs.frame_count, transparent, writer, progress);
//   auto times = run_frame_loop(renderer, target, {inputs.path, inputs.fps, to_render, &received_signal(),
//                                                  &inputs.scene, &inputs.animation}, sink);
//   if (!times) std::cerr << "flythrough: " << times.error().message() << "\n";
#pragma once

#include "app/frame_spec.h"
#include "base/error.h"
#include "motion/camera_path.h"
#include "render/camera_view.h"
#include "scene/animate.h"
#include "scene/scene.h"

#include <atomic>
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <vector>

namespace flythrough {

class RenderTarget;
class SceneRenderer;

// The frames of the grid that `spec` (--frames: N, A-B, A-B:STEP, comma lists) names; every frame
// when it is empty. The error's `where` is "--frames". Every command selects its frames here.
Result<FrameSet> select_frames(const std::string& spec, int frame_count);

// `frames` without those `skip` says are done already (--skip-existing), in order: the list the
// loop draws (4 bytes a frame, beside the frame's files).
std::vector<int> drop_frames(const FrameSet& frames, const std::function<bool(int)>& skip);

// One finished frame as the target read it back: RGBA8, premultiplied or not as the renderer wrote
// it, top row first, width * height * 4 bytes, valid only during FrameSink::take.
struct FramePixels {
  int frame = 0;  // index in the path's frame grid
  int width = 0, height = 0;
  std::span<const std::uint8_t> rgba;
};

// Where finished frames go (PNG files, a video encoder, a network peer). take() is called on the
// loop's (GL) thread in frame order; an error stops the loop and is its result.
class FrameSink {
 public:
  virtual ~FrameSink() = default;
  virtual Status take(const FramePixels& pixels) = 0;
};

struct FrameLoopJob {
  const CameraPath& path;
  double fps = kDefaultFps;     // frame k shows the path at time k / fps
  std::span<const int> frames;  // drawn in this order
  // Polled before each frame; non-zero: draw no more, but finish the frames already drawn.
  const std::atomic<int>* stop = nullptr;
  // Called for each frame after its color draw, with the same camera: the dataset passes
  // (`--passes`, `--format exr`: pass_writer.h). Its time counts as drawing.
  std::function<Status(int frame, const ViewCamera& camera)> passes;
  bool color = true;  // false: no color draw and readback, only `passes` (the EXR color comes from there)
  // Scene animation: with both set and the selection not empty, each frame first poses the scene at
  // its time (evaluate_pose, set_pose); otherwise the renderer's pose is left as it is.
  const Scene* scene = nullptr;
  const AnimationSelection* animation = nullptr;
};

// Where the loop's time went, for a summary: drawing, and resolve + readback (on llvmpipe this
// includes waiting for its rasterizer threads). The sink's own time is not in these.
struct FrameLoopTimes {
  double draw_seconds = 0;
  double readback_seconds = 0;
};

// Draws the job's frames and hands each to the sink. An error (a readback failed, the sink refused
// a frame) ends the loop: the frames already handed over stay handed over.
Result<FrameLoopTimes> run_frame_loop(SceneRenderer& renderer, RenderTarget& target, const FrameLoopJob& job,
                                      FrameSink& sink);

}  // namespace flythrough
