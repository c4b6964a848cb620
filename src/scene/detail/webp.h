// WebP images (EXT_texture_webp) through Debian's libwebp, beside stb_image's formats (internal to
// src/scene): the header check that queue_image does before charging the budget, and the decode.
//
//   int w = 0, h = 0;
//   if (is_webp(bytes, size) && webp_size(bytes, size, w, h)) { /* charge w * h * 4 */ }
//   std::vector<unsigned char> rgba; std::string why;
//   if (!webp_decode(bytes, size, rgba, w, h, why)) { /* warn: why */ }
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace flythrough::detail {

// True when the bytes start as a WebP file does ("RIFF", 4 size bytes, "WEBP").
bool is_webp(const unsigned char* bytes, std::size_t size);
// The size from the header; false when libwebp refuses it.
bool webp_size(const unsigned char* bytes, std::size_t size, int& width, int& height);
// RGBA8 pixels, rows top to bottom; false (and `why`) when the data does not decode.
bool webp_decode(const unsigned char* bytes, std::size_t size, std::vector<unsigned char>& rgba, int& width,
                 int& height, std::string& why);

}  // namespace flythrough::detail
