// What a frame file's first bytes say about it, read without decoding the image: PNG's IHDR,
// JPEG's frame header (libjpeg's jpeg_read_header, never jpeg_start_decompress), EXR's header
// (OpenEXR's C API, exr_start_read: the attributes, no pixels). `--skip-existing` and `verify`
// compare it with the job's size first, so a planted file that declares 10^9 x 10^9 pixels, or
// garbage, is a bad frame found from at most kMaxImageHeaderBytes, never decoded.
//
//   auto header = read_image_header("out/frame_00042.jpg");          // {Jpeg, 1280, 720, 3, 8}
//   bool done = header && header->width == 1280 && image_file_is_complete("out/frame_00042.jpg", header->kind);
#pragma once

#include "base/error.h"

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

namespace flythrough {

enum class ImageKind { Png, Jpeg, Exr };

struct ImageHeader {
  ImageKind kind = ImageKind::Png;
  int width = 0, height = 0;
  int channels = 0;   // PNG: by color type (1 gray, 2 gray+alpha, 3 RGB or palette, 4 RGBA); JPEG: 3 (decoded as
                      // RGB); EXR: the channel list's length
  int bit_depth = 0;  // PNG's bit depth, JPEG's sample precision, EXR: 16 or 32 (its first channel)
};

// A header is searched for in the file's first bytes only: ours are under 1 KB (a JPEG's APP0,
// tables and SOF; an EXR's dozen attributes), and a header past 1 MiB is not one of our frames.
inline constexpr std::size_t kMaxImageHeaderBytes = 1 << 20;

// The header of PNG, JPEG or EXR bytes (the file's start; the rest may be missing). The Error has
// only `what` ("not a PNG, JPEG or EXR file", "JPEG header: ...", "declares 2147483647x1 pixels").
Result<ImageHeader> parse_image_header(std::span<const std::uint8_t> bytes);

// Reads at most kMaxImageHeaderBytes of a regular file (a FIFO or device is refused without
// blocking) and parses them; errors begin with `path`.
Result<ImageHeader> read_image_header(const std::string& path);

// Whether the file ends as a whole file of its kind does: PNG's IEND chunk as its last 12 bytes,
// JPEG's EOI marker as its last 2; EXR: every line block present (OpenEXR's isComplete, whose offset
// table is sized by the header, so call it only after the header matched what you expect).
bool image_file_is_complete(const std::string& path, ImageKind kind);

}  // namespace flythrough
