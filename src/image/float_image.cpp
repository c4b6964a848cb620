#include "image/float_image.h"

#include "image/image.h"

namespace flythrough {

FloatImage make_float_image(int width, int height, int channels, float fill) {
  FloatImage image;
  image.width = width;
  image.height = height;
  image.channels = channels;
  image.pixels.assign(image_byte_size(width, height, channels), fill);
  return image;
}

std::string float_image_problem(const FloatImage& image) {
  if (image.width <= 0 || image.height <= 0)
    return "image is " + std::to_string(image.width) + "x" + std::to_string(image.height) +
           ", expected a positive width and height";
  if (image.channels < 1 || image.channels > 4)
    return "image has " + std::to_string(image.channels) + " channels, expected 1 to 4";
  if (image.pixels.size() != image_byte_size(image.width, image.height, image.channels))
    return "image holds " + std::to_string(image.pixels.size()) + " floats, expected " +
           std::to_string(image_byte_size(image.width, image.height, image.channels));
  return {};
}

}  // namespace flythrough
