// A cheap check that a PNG file on disk is whole and of the expected size, for resuming renders
// (--skip-existing): the signature, an IHDR with the width, height and 8-bit RGB/RGBA layout asked
// for, and an IEND chunk as the file's last 12 bytes. It reads 45 bytes, not the image: a frame cut
// short by a crash, an empty file or a frame of another size fails it; a frame whose compressed
// data was corrupted in the middle passes (only a full decode finds that, ~100x the cost).
//
//   if (png_file_is_complete("out/frame_00042.png", {1280, 720, 3})) skip(42);
#pragma once

#include <string>

namespace flythrough {

struct PngShape {
  int width = 0, height = 0;
  int channels = 3;  // 3 RGB, 4 RGBA
};

bool png_file_is_complete(const std::string& path, const PngShape& shape);

}  // namespace flythrough
