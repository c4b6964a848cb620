// The optical-flow passes of `render --passes ...,flow,backward_flow` (docs/dataset.md): per frame, the
// flow to the next (previous) frame of the job's frame set, from the exact cameras and the scene posed
// on the CPU at both times (inspect/surface_flow.h), computed and encoded on the FrameWriter's threads.
//   exr:       frame_N.flow.exr  32-bit float X (pixels right), Y (pixels down), occluded, valid (0 / 1)
//   png, jpeg: frame_N.flow.png  KITTI's 16-bit RGB: R = X * 64 + 2^15, G = Y * 64 + 2^15, B = valid;
//              frame_N.flow_occluded.png  8-bit gray, 255 where the point is hidden or off screen there
// (backward_flow: frame_N.backward_flow.*). The job's last frame has zero, invalid forward flow and its
// first zero, invalid backward flow, so every chunk of a job writes the same files.
//
//   FlowPasses flow(inputs, job, spec, out_dir, frame_count, width, height);
//   if (Status s = flow.take(k, writer); !s) return s;   // on the GL thread, in frame order
#pragma once

#include "app/frame_spec.h"
#include "app/output_spec.h"
#include "app/render_inputs.h"

#include "base/error.h"
#include "image/frame_writer.h"
#include "inspect/surface_flow.h"

#include <map>
#include <memory>
#include <optional>
#include <string>

namespace flythrough {

// The frame of `set` after (before) `frame`, or nullopt at its end (start).
std::optional<int> next_frame_in(const FrameSet& set, int frame);
std::optional<int> previous_frame_in(const FrameSet& set, int frame);

// KITTI's fixed point of one flow component: round(v * 64 + 2^15), clamped to 16 bits (+-512 px).
std::uint16_t kitti_flow_value(float v);

class FlowPasses {
 public:
  FlowPasses(const LoadedInputs& inputs, const FrameSet& job, OutputSpec spec, std::string out_dir, int frame_count,
             int width, int height);

  // Queues frame `frame`'s flow files (the spec's flow and backward_flow), posing the scene at its
  // neighbours' times as needed (a static scene is posed once).
  [[nodiscard]] Status take(int frame, FrameWriter& writer);

 private:
  Result<std::shared_ptr<const PosedSurfaces>> surfaces_at(int frame);
  FlowCamera camera_at(int frame) const;
  Status queue(int frame, std::optional<int> other, bool backward, FrameWriter& writer);

  const LoadedInputs& inputs_;
  const FrameSet& job_;
  OutputSpec spec_;
  std::string out_dir_;
  int frame_count_ = 0, width_ = 0, height_ = 0;
  bool animated_ = false;
  std::map<int, std::shared_ptr<const PosedSurfaces>> posed_;  // a few frames around the current one
};

}  // namespace flythrough
