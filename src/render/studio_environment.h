// The built-in `studio` environment (the default of --environment): a neutral photo studio made by
// code, no image file. A soft grey gradient from a dark floor to a brighter ceiling, and four broad
// soft-edged light panels: a key panel high at the front left (seen from a camera on +Z looking
// down -Z, glTF's front view), a dimmer fill at the right, a rim panel behind and a strip overhead.
// Neutral white, so materials keep their colors; bright enough that a white Lambert surface facing
// the key reaches about the level today's default key light gives.
//
//   flythrough::HdrImage studio = flythrough::studio_environment(1024);  // 1024 x 512, ~20 ms
//   auto env = flythrough::prefilter_environment(studio, {});
#pragma once

#include "image/hdr_image.h"

namespace flythrough {

// The studio as an equirectangular image `width` x width/2 (width >= 8), linear RGB.
HdrImage studio_environment(int width);

}  // namespace flythrough
