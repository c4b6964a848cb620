// The frame loop's sink for `flythrough render -o OUT.mp4`: each frame read back is turned into RGB
// on the GL thread and queued to the video writer, whose own thread encodes it while the next
// frames are drawn (video_writer.h). render_to_video() is the whole video job around it: the writer,
// the loop, OUT.cameras.json for the frames in the file, the summary or interruption message.
//
//   VideoRenderJob job{inputs.path, inputs.fps, frames, inputs.frame_count, "out/clip.mp4", settings, quiet};
//   int code = render_to_video(renderer, target, job);   // 0, 1, 130 (SIGINT) or 143 (SIGTERM)
#pragma once

#include "app/frame_loop.h"
#include "app/progress.h"

#include "motion/path_spec.h"
#include "video/video_writer.h"

#include <span>
#include <string>
#include <vector>

namespace flythrough {

class VideoFrameSink : public FrameSink {
 public:
  VideoFrameSink(VideoWriter& writer, Progress& progress) : writer_(writer), progress_(progress) {}

  Status take(const FramePixels& pixels) override;

  const std::vector<int>& frames() const { return frames_; }  // handed to the writer, in order
  double convert_seconds() const { return convert_seconds_; }
  double queue_seconds() const { return queue_seconds_; }  // blocked on the encoder's full queue

 private:
  VideoWriter& writer_;
  Progress& progress_;
  std::vector<int> frames_;
  double convert_seconds_ = 0, queue_seconds_ = 0;
};

struct VideoRenderJob {
  const CameraPath& path;
  double fps = kDefaultFps;
  std::span<const int> frames;  // drawn and encoded in this order
  int grid_frames = 0;          // frames in the path's grid (cameras.json's file names)
  std::string out;
  VideoSettings settings;
  bool quiet = false;
  const Scene* scene = nullptr;  // with animation: posed per frame (frame_loop.h)
  const AnimationSelection* animation = nullptr;
};

int render_to_video(SceneRenderer& renderer, RenderTarget& target, const VideoRenderJob& job);

}  // namespace flythrough
