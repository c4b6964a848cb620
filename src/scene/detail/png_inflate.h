// A PNG's compressed pixel stream measured before stb_image decodes it (internal to src/scene).
// stb_image inflates the IDAT chunks into a buffer that it doubles until the stream ends, whatever
// the header declares, so a 1 MB "zlib bomb" PNG of 1x1 pixels grew to gigabytes outside the load's
// budget. Inflating into a small scratch buffer and stopping past the declared size bounds it.
//
//   const std::optional<std::uint64_t> declared = png_declared_inflated_bytes(bytes, size);
//   if (declared && png_inflates_beyond(bytes, size, *declared + kPngInflateSlack)) refuse();
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>

namespace flythrough::detail {

// Trailing bytes past the declared size that are still decoded (stb_image ignores them): an encoder
// that pads the stream is not refused, and a bomb cannot exceed its image's charge by more.
inline constexpr std::uint64_t kPngInflateSlack = std::uint64_t(1) << 20;

// What the IHDR's width, height, bit depth, color type and interlace method say the IDAT stream
// inflates to: one filter byte per row plus the packed pixels, summed over the 7 Adam7 passes when
// interlaced. nullopt when `bytes` is not a PNG with a well-formed IHDR (stb_image then reports it).
std::optional<std::uint64_t> png_declared_inflated_bytes(const unsigned char* bytes, std::size_t size);

// True when the concatenated IDAT chunks inflate to more than `limit` bytes. Streams through a 64 KiB
// buffer and stops at the limit, so memory is bounded and a bomb costs at most `limit` bytes of work;
// a stream zlib rejects is false (stb_image reports it).
bool png_inflates_beyond(const unsigned char* bytes, std::size_t size, std::uint64_t limit);

}  // namespace flythrough::detail
