// Image: 8-bit RGB or RGBA pixels in memory, the unit the renderer hands to the PNG writer.
// Top row first, rows tightly packed (width * channels bytes each); RGBA is straight (not
// premultiplied) alpha, as PNG stores it.
//
//   flythrough::Image frame = flythrough::make_image(1280, 720, 3);
//   frame.pixels[(y * frame.width + x) * frame.channels + 0] = 255;  // red of pixel (x, y)
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace flythrough {

struct Image {
  int width = 0;
  int height = 0;
  int channels = 0;  // 3 = RGB8, 4 = RGBA8
  std::vector<uint8_t> pixels;
};

// A width x height image with every byte set to `fill`.
Image make_image(int width, int height, int channels, uint8_t fill = 0);

// Bytes an image of these dimensions holds (0 if any is negative).
size_t image_byte_size(int width, int height, int channels);

// Why `image` cannot be written (e.g. "image has 2 channels, expected 3 (RGB) or 4 (RGBA)"),
// or an empty string when it is a well-formed RGB8/RGBA8 image.
std::string image_problem(const Image& image);

}  // namespace flythrough
