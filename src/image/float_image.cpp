#include "image/float_image.h"

#include "image/image.h"

namespace flythrough {

FloatImage make_float_image(int width, int height, int channels, float fill) {
  return FloatImage{width, height, channels, std::vector<float>(image_byte_size(width, height, channels), fill)};
}

FloatImage float_channels(const FloatImage& image, int first, int count) {
  FloatImage out = make_float_image(image.width, image.height, count);
  const std::size_t pixels = std::size_t(image.width) * std::size_t(image.height);
  const std::size_t stride = std::size_t(image.channels);
  for (std::size_t i = 0; i < pixels; ++i)
    for (int c = 0; c < count; ++c) out.pixels[i * count + c] = image.pixels[i * stride + first + c];
  return out;
}

std::string float_image_problem(const FloatImage& image) {
  // The same size rule as 8-bit images, read through a stand-in with as many samples as floats.
  if (image.channels < 1 || image.channels > 4)
    return "image has " + std::to_string(image.channels) + " channels, expected 1 to 4";
  const Image shape{image.width, image.height, 4, std::vector<uint8_t>()};
  if (std::string problem = image_problem(shape); problem.find("expected a positive") != std::string::npos)
    return problem;
  if (image.pixels.size() != image_byte_size(image.width, image.height, image.channels))
    return "image holds " + std::to_string(image.pixels.size()) + " floats, expected " +
           std::to_string(image_byte_size(image.width, image.height, image.channels));
  return {};
}

}  // namespace flythrough
