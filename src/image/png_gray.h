// Single-channel PNG files for the dataset passes: 16-bit gray (depth in fixed point, object ids)
// and 8-bit gray (masks), through libpng's simplified API. 16-bit samples are stored as given
// (libpng writes gAMA 1.0 for them, which no loader applies to data like this).
//
//   std::vector<std::uint16_t> ids(w * h);  // top row first
//   flythrough::Status s = flythrough::write_png_gray16("out/frame_00000.id.png", w, h, ids);
//   auto back = flythrough::read_png_gray16("out/frame_00000.id.png");  // the same values
#pragma once

#include "base/error.h"
#include "image/atomic_file.h"

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace flythrough {

struct GrayImage16 {
  int width = 0, height = 0;
  std::vector<std::uint16_t> pixels;  // top row first
};

[[nodiscard]] Status write_png_gray16(const std::string& path, int width, int height,
                                      std::span<const std::uint16_t> pixels, const FileWriteOptions& options = {});
// 16-bit RGB, 3 samples a pixel stored as given: KITTI's optical-flow PNGs (the flow passes).
[[nodiscard]] Status write_png_rgb16(const std::string& path, int width, int height, std::span<const std::uint16_t> rgb,
                                     const FileWriteOptions& options = {});
[[nodiscard]] Status write_png_gray8(const std::string& path, int width, int height,
                                     std::span<const std::uint8_t> pixels, const FileWriteOptions& options = {});

// Reads a gray PNG's samples as 16-bit values (an 8-bit file's v becomes v * 257); errors name `path`.
[[nodiscard]] Result<GrayImage16> read_png_gray16(const std::string& path);

}  // namespace flythrough
