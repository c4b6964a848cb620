// The frame loop's sink for `flythrough render`: each frame becomes OUTDIR/frame_NNNNN.png (RGB, or
// RGBA with straight alpha for a transparent background), compressed on the FrameWriter's encoder
// threads. It also ticks the progress bar and times its own share of the GL thread.
//
//   FrameWriter writer(writer_options);
//   Progress progress(int(frames.size()), quiet);
//   PngFrameSink sink(out_dir, frame_count, /*keep_alpha=*/false, writer, progress);
//   auto times = run_frame_loop(renderer, target, job, sink);   // then writer.finish()
#pragma once

#include "app/frame_loop.h"
#include "app/progress.h"

#include "image/frame_writer.h"
#include "image/image.h"

#include <string>

namespace flythrough {

// The target's RGBA readback as the PNG holds it: RGB, or RGBA with straight alpha.
Image to_output_image(std::span<const std::uint8_t> rgba, int width, int height, bool keep_alpha);

class PngFrameSink : public FrameSink {
 public:
  // `frame_count` (of the whole grid) sets the digits of the file names.
  PngFrameSink(std::string out_dir, int frame_count, bool keep_alpha, FrameWriter& writer, Progress& progress);

  Status take(const FramePixels& pixels) override;

  // GL-thread time spent converting RGBA to RGB, and blocked on a full encoder queue.
  double convert_seconds() const { return convert_seconds_; }
  double queue_seconds() const { return queue_seconds_; }

 private:
  std::string out_dir_;
  int frame_count_ = 0;
  bool keep_alpha_ = false;
  FrameWriter& writer_;
  Progress& progress_;
  double convert_seconds_ = 0, queue_seconds_ = 0;
};

}  // namespace flythrough
