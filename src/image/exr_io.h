// OpenEXR files for the linear-light outputs of `render --format exr` and the depth / normal passes:
// scanline images, ZIP compression (lossless; 16-line blocks), channels named by the caller,
// stored as half (16-bit) or full (32-bit) floats. Written through OpenEXR 3.1's C++ API into
// memory, then atomically (atomic_file.h), so a file is complete or absent.
//
//   flythrough::FloatImage color = ...;  // RGBA, premultiplied linear light
//   flythrough::Status s = flythrough::write_exr("out/frame_00000.exr", color, {"R", "G", "B", "A"},
//                                                flythrough::ExrPixel::Half);
//   flythrough::FloatImage depth = ...;  // one channel
//   s = flythrough::write_exr("out/frame_00000.depth.exr", depth, {"Z"}, flythrough::ExrPixel::Float);
#pragma once

#include "base/error.h"
#include "image/atomic_file.h"
#include "image/float_image.h"

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace flythrough {

enum class ExrPixel { Half, Float };

// The file's bytes; `names` has one name per channel of `image`, in pixel order. An Error has only
// `what` (the image or names at fault, or OpenEXR's message).
[[nodiscard]] Result<std::vector<std::uint8_t>> encode_exr(const FloatImage& image,
                                                           const std::vector<std::string>& names, ExrPixel pixel);

// Encodes and writes atomically; errors name `path` ("out/f.exr: file: cannot write: ...").
[[nodiscard]] Status write_exr(const std::string& path, const FloatImage& image, const std::vector<std::string>& names,
                               ExrPixel pixel, const FileWriteOptions& file_options = {});

// The data window's width and height of a whole EXR file (OpenEXR's isComplete: every line block
// present), for --skip-existing and verify; errors name `path`.
[[nodiscard]] Result<std::pair<int, int>> read_exr_size(const std::string& path);

}  // namespace flythrough
