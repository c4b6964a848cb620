#include "scene/detail/png_inflate.h"

#include <zlib.h>

#include <algorithm>
#include <array>
#include <cstring>

namespace flythrough::detail {
namespace {

constexpr unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};

std::uint32_t be32(const unsigned char* p) {
  return std::uint32_t(p[0]) << 24 | std::uint32_t(p[1]) << 16 | std::uint32_t(p[2]) << 8 | p[3];
}

// Rows of one (sub)image: a filter byte each plus ceil(width * bits per pixel / 8).
std::uint64_t image_bytes(std::uint64_t w, std::uint64_t h, std::uint64_t bits_per_pixel) {
  if (w == 0 || h == 0) return 0;
  return h * (1 + (w * bits_per_pixel + 7) / 8);
}

}  // namespace

std::optional<std::uint64_t> png_declared_inflated_bytes(const unsigned char* bytes, std::size_t size) {
  if (bytes == nullptr || size < 33 || std::memcmp(bytes, kSignature, 8) != 0) return std::nullopt;
  if (be32(bytes + 8) != 13 || std::memcmp(bytes + 12, "IHDR", 4) != 0) return std::nullopt;
  const std::uint64_t w = be32(bytes + 16), h = be32(bytes + 20);
  const unsigned depth = bytes[24], color = bytes[25], interlace = bytes[28];
  const unsigned channels = color == 0 ? 1 : color == 2 ? 3 : color == 3 ? 1 : color == 4 ? 2 : color == 6 ? 4 : 0;
  if (channels == 0 || depth == 0 || depth > 16 || interlace > 1 || w > (1u << 31) || h > (1u << 31)) {
    return std::nullopt;
  }
  const std::uint64_t bpp = std::uint64_t(channels) * depth;
  if (interlace == 0) return image_bytes(w, h, bpp);
  // Adam7: pass p starts at (x0, y0) and steps (dx, dy).
  static constexpr int kX0[7] = {0, 4, 0, 2, 0, 1, 0}, kY0[7] = {0, 0, 4, 0, 2, 0, 1};
  static constexpr int kDx[7] = {8, 8, 4, 4, 2, 2, 1}, kDy[7] = {8, 8, 8, 4, 4, 2, 2};
  std::uint64_t total = 0;
  for (int p = 0; p < 7; ++p) {
    const std::uint64_t pw = w > std::uint64_t(kX0[p]) ? (w - kX0[p] + kDx[p] - 1) / kDx[p] : 0;
    const std::uint64_t ph = h > std::uint64_t(kY0[p]) ? (h - kY0[p] + kDy[p] - 1) / kDy[p] : 0;
    total += image_bytes(pw, ph, bpp);
  }
  return total;
}

bool png_inflates_beyond(const unsigned char* bytes, std::size_t size, std::uint64_t limit) {
  if (bytes == nullptr || size < 8 || std::memcmp(bytes, kSignature, 8) != 0) return false;
  z_stream z{};
  if (inflateInit(&z) != Z_OK) return false;
  std::array<unsigned char, 64 * 1024> scratch;
  std::uint64_t inflated = 0;
  bool beyond = false, done = false;
  for (std::size_t at = 8; !done && !beyond && at + 12 <= size;) {
    const std::uint64_t length = be32(bytes + at);
    if (length > size - at - 12) break;  // a truncated chunk: stb_image reports it
    const unsigned char* type = bytes + at + 4;
    if (std::memcmp(type, "IEND", 4) == 0) break;
    if (std::memcmp(type, "IDAT", 4) == 0) {
      z.next_in = const_cast<unsigned char*>(bytes + at + 8);
      z.avail_in = static_cast<uInt>(length);
      while (z.avail_in > 0 && !done && !beyond) {
        z.next_out = scratch.data();
        z.avail_out = static_cast<uInt>(scratch.size());
        const int r = inflate(&z, Z_NO_FLUSH);
        inflated += scratch.size() - z.avail_out;
        beyond = inflated > limit;
        done = r == Z_STREAM_END || (r != Z_OK && r != Z_BUF_ERROR) || (r == Z_BUF_ERROR && z.avail_out != 0);
      }
    }
    at += 12 + static_cast<std::size_t>(length);
  }
  inflateEnd(&z);
  return beyond;
}

}  // namespace flythrough::detail
