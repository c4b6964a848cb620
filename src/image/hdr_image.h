// HdrImage: linear RGB float pixels, the form environment maps (image-based lighting) arrive in,
// and the reader for the two HDR file formats flythrough accepts: Radiance .hdr (RGBE, decoded as
// stb_image does) and OpenEXR .exr (R, G, B or Y, half or float, read in strips). Top row first,
// rows tightly packed, 3 floats per pixel; alpha is dropped. A map larger than the kept size is
// box-filtered down while it is read (docs/lighting.md, "Environment files").
//
//   std::vector<flythrough::Warning> warnings;
//   flythrough::Result<flythrough::HdrImage> sky = flythrough::read_hdr_image("sky.hdr", &warnings);
//   if (!sky) std::fprintf(stderr, "flythrough: %s\n", sky.error().message().c_str());
//   float red_of_top_left = sky->rgb[0];
#pragma once

#include "base/error.h"

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace flythrough {

struct HdrImage {
  int width = 0;
  int height = 0;
  std::vector<float> rgb;  // width * height * 3 linear values, top row first
};

// The largest map kept: 4096 x 2048 (100 MB of floats). The renderer resamples to 1024 x 512 (its
// level 0) by 2x2 boxes, and the sun is extracted from the kept map, where a texel of 0.088 degrees
// still puts a real sun (0.53 degrees) on ~6 texels; larger files are box-filtered down to it.
inline constexpr int kMaxEnvironmentWidth = 4096;
// Radiance above this (and +inf) is clamped, with one warning: 10x the brightest captured sun
// docs/lighting.md names (1e5), and small enough that sums over any map stay finite in float.
inline constexpr float kMaxEnvironmentRadiance = 1e6f;
// The largest side a file may declare (each read row is width x 12 bytes at most 0.8 MB).
inline constexpr long kMaxEnvironmentFileSide = 65536;

struct HdrReadLimits {
  int max_width = kMaxEnvironmentWidth;  // kept map: at most max_width x max_width / 2
  long max_file_side = kMaxEnvironmentFileSide;
};

// Reads FILE.hdr or FILE.exr (chosen by the extension, case-insensitive) through open_input_file
// (input_file.h: a FIFO, directory or device is refused before any decoder sees it). Errors name the
// file: unreadable, not an image of that format, a side over the limit, fewer bytes than the declared
// size needs, a truncated row, an EXR without R, G, B or Y, a pixel that is NaN or negative.
// Clamped radiance is a warning appended to `warnings` (when given).
Result<HdrImage> read_hdr_image(const std::string& path, std::vector<Warning>* warnings = nullptr,
                                const HdrReadLimits& limits = {});

// The same from bytes in memory; `name` is for messages and its extension picks the format.
Result<HdrImage> decode_hdr_image(std::span<const std::uint8_t> bytes, const std::string& name,
                                  std::vector<Warning>* warnings = nullptr, const HdrReadLimits& limits = {});

// "image is WxH, expected each side 1..N" unless 1 <= width, height <= limits.max_file_side.
Status check_declared_size(const std::string& name, long width, long height, const HdrReadLimits& limits);

}  // namespace flythrough
