#include "scene/detail/webp.h"

#include <webp/decode.h>

#include <cstring>
#include <new>

namespace flythrough::detail {

bool is_webp(const unsigned char* bytes, std::size_t size) {
  return bytes != nullptr && size >= 12 && std::memcmp(bytes, "RIFF", 4) == 0 && std::memcmp(bytes + 8, "WEBP", 4) == 0;
}

bool webp_size(const unsigned char* bytes, std::size_t size, int& width, int& height) {
  return WebPGetInfo(bytes, size, &width, &height) != 0 && width > 0 && height > 0;
}

bool webp_decode(const unsigned char* bytes, std::size_t size, std::vector<unsigned char>& rgba, int& width,
                 int& height, std::string& why) {
  std::uint8_t* px = WebPDecodeRGBA(bytes, size, &width, &height);
  if (px == nullptr) {
    why = "libwebp cannot decode it";
    return false;
  }
  // An exception must not leave a decoding worker thread: the budget makes this rare.
  try {
    rgba.assign(px, px + std::size_t(width) * std::size_t(height) * 4);
  } catch (const std::bad_alloc&) {
    why = "out of memory";
  }
  WebPFree(px);
  return why.empty();
}

}  // namespace flythrough::detail
