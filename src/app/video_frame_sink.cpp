#include "app/video_frame_sink.h"

#include "app/cameras_json.h"
#include "app/exit_codes.h"
#include "app/png_frame_sink.h"
#include "app/signals.h"
#include "app/video_output.h"

#include <chrono>
#include <cstdio>
#include <iostream>

namespace flythrough {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

Status VideoFrameSink::take(const FramePixels& pixels) {
  auto t0 = std::chrono::steady_clock::now();
  Image image = to_output_image(pixels.rgba, pixels.width, pixels.height, /*keep_alpha=*/false);
  convert_seconds_ += seconds_since(t0);
  t0 = std::chrono::steady_clock::now();
  const Status submitted = writer_.submit(std::move(image));
  queue_seconds_ += seconds_since(t0);
  if (!submitted) return submitted;
  frames_.push_back(pixels.frame);
  progress_.frame_done();
  return {};
}

int render_to_video(SceneRenderer& renderer, RenderTarget& target, const VideoRenderJob& job) {
  auto writer = VideoWriter::create(job.out, job.settings);
  if (!writer) {
    std::cerr << "flythrough: " << writer.error().message() << "\n";
    return kExitRuntime;
  }
  Progress progress(static_cast<int>(job.frames.size()), job.quiet);
  VideoFrameSink sink(**writer, progress);
  const auto start = std::chrono::steady_clock::now();
  auto times = run_frame_loop(
      renderer, target, {job.path, job.fps, job.frames, &received_signal(), {}, true, job.scene, job.animation}, sink);
  progress.finish();
  VideoEnd end;
  end.out = job.out;
  if (!times) end.outcome = fail(times.error());
  end.cameras = [&](std::int64_t n) {
    const std::vector<int> encoded(sink.frames().begin(), sink.frames().begin() + n);
    return cameras_json(job.path, job.fps, job.settings.width, job.settings.height, encoded, job.grid_frames);
  };
  std::int64_t frames = 0;
  const int code = finish_video(**writer, end, &frames);
  const double seconds = seconds_since(start);
  if (job.quiet || code != kExitOk) return code;
  const auto per_frame = [&](double s) { return frames == 0 ? 0.0 : 1000 * s / double(frames); };
  char line[400];
  std::snprintf(line, sizeof line,
                "flythrough: %lld frames in %.2f s (%.1f fps) into %s, %s; GL thread ms/frame: draw %.1f, readback "
                "%.1f, to RGB %.1f, waiting for the encoder %.1f; encoder thread %.1f ms/frame\n",
                static_cast<long long>(frames), seconds, seconds > 0 ? double(frames) / seconds : 0.0,
                one_line(job.out).c_str(), video_settings_text(job.settings).c_str(), per_frame(times->draw_seconds),
                per_frame(times->readback_seconds), per_frame(sink.convert_seconds()), per_frame(sink.queue_seconds()),
                per_frame((*writer)->encoder_seconds()));
  std::cerr << line;
  return code;
}

}  // namespace flythrough
