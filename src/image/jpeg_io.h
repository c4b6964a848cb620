// JPEG files for `render --format jpeg` (libjpeg-turbo through its libjpeg API): baseline, 4:2:0
// chroma subsampling, quality 1..100 (`--quality`, libjpeg's scale; 90 by default in the CLI). RGB8
// only: JPEG has no alpha, so a transparent render cannot be written as JPEG (the CLI refuses it).
// Decoding is for tests and checks (the quality round trip, --skip-existing's completeness check).
//
//   flythrough::Status s = flythrough::write_jpeg("out/frame_00000.jpg", rgb_frame, 90);
//   flythrough::Result<flythrough::Image> back = flythrough::decode_jpeg(bytes, "out/frame_00000.jpg");
#pragma once

#include "base/error.h"
#include "image/atomic_file.h"
#include "image/image.h"

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace flythrough {

// An RGB8 image as a JFIF file; an Error has only `what` (the image or quality at fault).
[[nodiscard]] Result<std::vector<std::uint8_t>> encode_jpeg(const Image& image, int quality);

// Encodes and writes atomically; errors name `path`.
[[nodiscard]] Status write_jpeg(const std::string& path, const Image& image, int quality,
                                const FileWriteOptions& file_options = {});

// Any baseline or progressive JPEG into RGB8; `name` is used in errors ("<name>: corrupt JPEG: ...").
[[nodiscard]] Result<Image> decode_jpeg(std::span<const std::uint8_t> bytes, const std::string& name);

// Reads the file and decodes it as decode_jpeg does; errors begin with `path`.
[[nodiscard]] Result<Image> read_jpeg(const std::string& path);

}  // namespace flythrough
