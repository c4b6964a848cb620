#include "image/hdr_image.h"

#include <OpenEXR/ImfArray.h>
#include <OpenEXR/ImfRgbaFile.h>
#include <stb/stb_image.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <exception>
#include <filesystem>
#include <memory>

namespace flythrough {

namespace {

constexpr int kMaxSide = 16384;

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

Status check_pixels(const std::string& path, const HdrImage& image) {
  if (image.width < 1 || image.height < 1 || image.width > kMaxSide || image.height > kMaxSide)
    return fail(path, "",
                "image is " + std::to_string(image.width) + "x" + std::to_string(image.height) +
                    ", expected each side 1.." + std::to_string(kMaxSide));
  for (std::size_t i = 0; i < image.rgb.size(); ++i) {
    const float v = image.rgb[i];
    if (!std::isfinite(v) || v < 0.0f) {
      const std::size_t pixel = i / 3;
      return fail(path,
                  "pixel (" + std::to_string(pixel % std::size_t(image.width)) + ", " +
                      std::to_string(pixel / std::size_t(image.width)) + ")",
                  "radiance " + std::to_string(v) + " is not finite and non-negative");
    }
  }
  return {};
}

Result<HdrImage> read_hdr(const std::string& path) {
  int w = 0, h = 0, channels = 0;
  stbi_set_flip_vertically_on_load_thread(0);  // rows top to bottom, whatever others set globally
  if (!stbi_is_hdr(path.c_str())) {
    const char* reason = stbi_failure_reason();
    if (!std::filesystem::is_regular_file(path)) return fail(path, "", "cannot read the file");
    return fail(path, "", std::string("not a Radiance HDR image") + (reason ? std::string(" (") + reason + ")" : ""));
  }
  std::unique_ptr<float, void (*)(void*)> data(stbi_loadf(path.c_str(), &w, &h, &channels, 3), stbi_image_free);
  if (!data) {
    const char* reason = stbi_failure_reason();
    return fail(path, "", std::string("cannot decode the Radiance HDR image: ") + (reason ? reason : "unknown error"));
  }
  HdrImage image{w, h, {}};
  image.rgb.assign(data.get(), data.get() + std::size_t(w) * std::size_t(h) * 3);
  return image;
}

Result<HdrImage> read_exr(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) return fail(path, "", "cannot read the file");
  try {
    Imf::RgbaInputFile file(path.c_str(), 1);  // one thread: the caller's threads do the heavy work
    const Imath::Box2i window = file.dataWindow();
    const long w = long(window.max.x) - window.min.x + 1, h = long(window.max.y) - window.min.y + 1;
    if (w < 1 || h < 1 || w > kMaxSide || h > kMaxSide)
      return fail(path, "",
                  "image is " + std::to_string(w) + "x" + std::to_string(h) + ", expected each side 1.." +
                      std::to_string(kMaxSide));
    Imf::Array2D<Imf::Rgba> pixels(h, w);
    file.setFrameBuffer(&pixels[0][0] - window.min.x - window.min.y * w, 1, std::size_t(w));
    file.readPixels(window.min.y, window.max.y);
    HdrImage image{int(w), int(h), {}};
    image.rgb.resize(std::size_t(w) * std::size_t(h) * 3);
    for (long y = 0; y < h; ++y) {
      for (long x = 0; x < w; ++x) {
        const Imf::Rgba& p = pixels[y][x];
        float* out = &image.rgb[(std::size_t(y) * std::size_t(w) + std::size_t(x)) * 3];
        out[0] = float(p.r);
        out[1] = float(p.g);
        out[2] = float(p.b);
      }
    }
    return image;
  } catch (const std::exception& e) {
    return fail(path, "", std::string("cannot read the OpenEXR image: ") + e.what());
  }
}

}  // namespace

Result<HdrImage> read_hdr_image(const std::string& path) {
  const std::string ext = lower_extension(path);
  Result<HdrImage> image = ext == ".hdr"   ? read_hdr(path)
                           : ext == ".exr" ? read_exr(path)
                                           : Result<HdrImage>(fail(path, "", "expected a .hdr or .exr file"));
  if (!image) return image;
  if (Status ok = check_pixels(path, *image); !ok) return fail(ok.error());
  return image;
}

}  // namespace flythrough
