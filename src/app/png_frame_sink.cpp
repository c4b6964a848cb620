#include "app/png_frame_sink.h"

#include "app/cameras_json.h"

#include "image/jpeg_io.h"

#include <chrono>
#include <cstring>
#include <filesystem>

namespace flythrough {

Image to_output_image(std::span<const std::uint8_t> rgba, int width, int height, bool keep_alpha) {
  Image image = make_image(width, height, keep_alpha ? 4 : 3);
  if (keep_alpha) {
    image.pixels.assign(rgba.begin(), rgba.end());
    return image;
  }
  // Four-byte copies overlapping by one byte (the next pixel overwrites the alpha): 0.5 ms instead
  // of 1.4 ms for byte stores at 1280x720 (docs/performance.md). The last pixel is copied by itself
  // so nothing is written past the end.
  const size_t pixels = size_t(width) * size_t(height);
  const std::uint8_t* src = rgba.data();
  std::uint8_t* dst = image.pixels.data();
  for (size_t i = 0; i + 1 < pixels; ++i, src += 4, dst += 3) std::memcpy(dst, src, 4);
  if (pixels > 0) std::memcpy(dst, src, 3);
  return image;
}

ImageFrameSink::ImageFrameSink(std::string out_dir, int frame_count, bool keep_alpha, FrameWriter& writer,
                               Progress& progress, ImageFormat format, int quality)
    : out_dir_(std::move(out_dir)),
      frame_count_(frame_count),
      keep_alpha_(keep_alpha),
      format_(format),
      quality_(quality),
      writer_(writer),
      progress_(progress) {}

Status ImageFrameSink::take(const FramePixels& pixels) {
  const auto seconds_since = [](std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  auto t0 = std::chrono::steady_clock::now();
  Image image = to_output_image(pixels.rgba, pixels.width, pixels.height, keep_alpha_);
  convert_seconds_ += seconds_since(t0);
  t0 = std::chrono::steady_clock::now();
  const bool jpeg = format_ == ImageFormat::Jpeg;
  std::string path =
      (std::filesystem::path(out_dir_) / frame_file_name(pixels.frame, frame_count_, jpeg ? ".jpg" : ".png")).string();
  const Status submitted =
      jpeg ? writer_.submit_task(path, [path, quality = quality_,
                                        frame = std::move(image)] { return write_jpeg(path, frame, quality); })
           : writer_.submit(std::move(path), std::move(image));
  queue_seconds_ += seconds_since(t0);
  // The image layer's message is already the whole line.
  if (!submitted) return fail(submitted.error());
  progress_.frame_done();
  return {};
}

}  // namespace flythrough
