#include "image/image.h"

namespace flythrough {

size_t image_byte_size(int width, int height, int channels) {
  if (width < 0 || height < 0 || channels < 0) return 0;
  return static_cast<size_t>(width) * static_cast<size_t>(height) * static_cast<size_t>(channels);
}

Image make_image(int width, int height, int channels, uint8_t fill) {
  Image image;
  image.width = width;
  image.height = height;
  image.channels = channels;
  image.pixels.assign(image_byte_size(width, height, channels), fill);
  return image;
}

std::string image_problem(const Image& image) {
  if (image.width <= 0 || image.height <= 0)
    return "image is " + std::to_string(image.width) + "x" + std::to_string(image.height) +
           ", expected a positive width and height";
  if (image.channels != 3 && image.channels != 4)
    return "image has " + std::to_string(image.channels) + " channels, expected 3 (RGB) or 4 (RGBA)";
  const size_t expected = image_byte_size(image.width, image.height, image.channels);
  if (image.pixels.size() != expected)
    return "image holds " + std::to_string(image.pixels.size()) + " bytes, expected " + std::to_string(expected) +
           " for " + std::to_string(image.width) + "x" + std::to_string(image.height) + "x" +
           std::to_string(image.channels);
  return {};
}

}  // namespace flythrough
