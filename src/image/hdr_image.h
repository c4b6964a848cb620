// HdrImage: linear RGB float pixels, the form environment maps (image-based lighting) arrive in,
// and the reader for the two HDR file formats flythrough accepts: Radiance .hdr (RGBE, through
// stb_image) and OpenEXR .exr (through OpenEXR's RGBA interface; half or float channels). Top row
// first, rows tightly packed, 3 floats per pixel; alpha is dropped.
//
//   flythrough::Result<flythrough::HdrImage> sky = flythrough::read_hdr_image("sky.hdr");
//   if (!sky) std::fprintf(stderr, "flythrough: %s\n", sky.error().message().c_str());
//   float red_of_top_left = sky->rgb[0];
#pragma once

#include "base/error.h"

#include <string>
#include <vector>

namespace flythrough {

struct HdrImage {
  int width = 0;
  int height = 0;
  std::vector<float> rgb;  // width * height * 3 linear values, top row first
};

// Reads FILE.hdr or FILE.exr (chosen by the extension, case-insensitive). Errors name the file:
// unreadable, not an image of that format, a side over 16384, or a pixel that is NaN, infinite or
// negative (environment radiance must be finite and non-negative).
Result<HdrImage> read_hdr_image(const std::string& path);

}  // namespace flythrough
