#include "image/png_gray.h"

#include <png.h>

#include <fstream>
#include <iterator>

namespace flythrough {

namespace {

Status write_gray(const std::string& path, int width, int height, const void* pixels, std::size_t count,
                  std::uint32_t format, const FileWriteOptions& options) {
  if (width <= 0 || height <= 0 || count != std::size_t(width) * std::size_t(height))
    return cannot_write(path, std::to_string(count) + " samples for a " + std::to_string(width) + "x" +
                                  std::to_string(height) + " image");
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  image.width = png_uint_32(width);
  image.height = png_uint_32(height);
  image.format = format;
  png_alloc_size_t size = 0;
  if (!png_image_write_to_memory(&image, nullptr, &size, 0, pixels, 0, nullptr))
    return cannot_write(path, std::string("libpng: ") + image.message);
  std::vector<std::uint8_t> bytes(size);
  if (!png_image_write_to_memory(&image, bytes.data(), &size, 0, pixels, 0, nullptr))
    return cannot_write(path, std::string("libpng: ") + image.message);
  bytes.resize(size);
  return write_file_atomically(path, bytes, options);
}

}  // namespace

Status write_png_gray16(const std::string& path, int width, int height, std::span<const std::uint16_t> pixels,
                        const FileWriteOptions& options) {
  return write_gray(path, width, height, pixels.data(), pixels.size(), PNG_FORMAT_LINEAR_Y, options);
}

Status write_png_rgb16(const std::string& path, int width, int height, std::span<const std::uint16_t> rgb,
                       const FileWriteOptions& options) {
  if (rgb.size() % 3 != 0) return cannot_write(path, std::to_string(rgb.size()) + " samples are not RGB triples");
  return write_gray(path, width, height, rgb.data(), rgb.size() / 3, PNG_FORMAT_LINEAR_RGB, options);
}

Status write_png_gray8(const std::string& path, int width, int height, std::span<const std::uint8_t> pixels,
                       const FileWriteOptions& options) {
  return write_gray(path, width, height, pixels.data(), pixels.size(), PNG_FORMAT_GRAY, options);
}

Result<GrayImage16> read_png_gray16(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return fail(path, "file", "cannot read");
  const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&image, bytes.data(), bytes.size()))
    return fail(path, "", std::string("corrupt PNG: ") + image.message);
  if ((image.format & PNG_FORMAT_FLAG_COLOR) != 0) {
    png_image_free(&image);
    return fail(path, "", "not a gray PNG");
  }
  const bool sixteen = (image.format & PNG_FORMAT_FLAG_LINEAR) != 0;
  GrayImage16 out{int(image.width), int(image.height), {}};
  std::vector<std::uint8_t> eight;
  image.format = sixteen ? PNG_FORMAT_LINEAR_Y : PNG_FORMAT_GRAY;
  const std::size_t count = std::size_t(image.width) * image.height;
  if (sixteen) out.pixels.resize(count);
  else eight.resize(count);
  void* buffer = sixteen ? static_cast<void*>(out.pixels.data()) : static_cast<void*>(eight.data());
  if (!png_image_finish_read(&image, nullptr, buffer, 0, nullptr))
    return fail(path, "", std::string("corrupt PNG: ") + image.message);
  if (!sixteen) {
    out.pixels.resize(count);
    for (std::size_t i = 0; i < count; ++i) out.pixels[i] = std::uint16_t(eight[i] * 257);  // 255 -> 65535
  }
  return out;
}

}  // namespace flythrough
