// The frame loop's image sink for `flythrough render`: each frame becomes OUTDIR/frame_NNNNN.png
// (RGB, or RGBA with straight alpha for a transparent background) or, with --format jpeg,
// frame_NNNNN.jpg (RGB at --quality), compressed on the FrameWriter's encoder threads. It also
// ticks the progress bar and times its own share of the GL thread. (EXR frames come from the
// linear color pass instead: pass_writer.h.)
//
//   FrameWriter writer(writer_options);
//   Progress progress(int(frames.size()), quiet);
//   PngFrameSink sink(out_dir, frame_count, /*keep_alpha=*/false, writer, progress);
//   auto times = run_frame_loop(renderer, target, job, sink);   // then writer.finish()
#pragma once

#include "app/frame_loop.h"
#include "app/output_spec.h"
#include "app/progress.h"

#include "image/frame_writer.h"
#include "image/image.h"

#include <string>

namespace flythrough {

// The target's RGBA readback as the PNG holds it: RGB, or RGBA with straight alpha.
Image to_output_image(std::span<const std::uint8_t> rgba, int width, int height, bool keep_alpha);

class ImageFrameSink : public FrameSink {
 public:
  // `frame_count` (of the whole grid) sets the digits of the file names. `format` Png or Jpeg
  // (`quality` 1..100; JPEG needs keep_alpha false).
  ImageFrameSink(std::string out_dir, int frame_count, bool keep_alpha, FrameWriter& writer, Progress& progress,
                 ImageFormat format = ImageFormat::Png, int quality = 90);

  Status take(const FramePixels& pixels) override;

  // GL-thread time spent converting RGBA to RGB, and blocked on a full encoder queue.
  double convert_seconds() const { return convert_seconds_; }
  double queue_seconds() const { return queue_seconds_; }

 private:
  std::string out_dir_;
  int frame_count_ = 0;
  bool keep_alpha_ = false;
  ImageFormat format_ = ImageFormat::Png;
  int quality_ = 90;
  FrameWriter& writer_;
  Progress& progress_;
  double convert_seconds_ = 0, queue_seconds_ = 0;
};
using PngFrameSink = ImageFrameSink;  // its name before JPEG

}  // namespace flythrough
