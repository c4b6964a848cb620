// FloatImage: 32-bit float pixels in memory, the unit the render passes (linear color, depth,
// normals) hand to the EXR writer (exr_io.h). Top row first, rows tightly packed, `channels` floats
// per pixel in the order the writer is told to name them.
//
//   flythrough::FloatImage depth = flythrough::make_float_image(1280, 720, 1);
//   depth.pixels[y * depth.width + x] = 4.25f;  // pixel (x, y)
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace flythrough {

struct FloatImage {
  int width = 0;
  int height = 0;
  int channels = 0;  // 1..4
  std::vector<float> pixels;
};

// A width x height image of `channels` floats per pixel, all `fill`.
FloatImage make_float_image(int width, int height, int channels, float fill = 0.0f);

// Channels first .. first + count - 1 of every pixel of `image` as an image of their own (the depth channel
// of the passes' normal + depth image, say). The caller keeps first + count <= image.channels.
FloatImage float_channels(const FloatImage& image, int first, int count);

// Why `image` cannot be written (size, channel count, pixel count), or "" when it is well formed.
std::string float_image_problem(const FloatImage& image);

}  // namespace flythrough
