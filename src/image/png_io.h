// PNG files for rendered frames and golden images, through libpng. Encoding speed sets the frame
// rate of a CPU renderer, so the defaults trade file size for speed: zlib level 1, SUB filter.
// bench/image (CPU ms, min of 5, per 1280x720 RGB frame on the 2-core 2.1 GHz dev VM under load;
// render-like synthetic / gradient with +-6 noise / default scene render stretched to 720p):
//   level 1, Sub (default)           35 / 58 / 32 ms    891 / 1712 / 668 KiB
//   level 1, Sub, Rle strategy       24 / 37 / 32 ms    772 / 1509 / 690 KiB
//   level 6, Sub                    182 / 154 / 212 ms  750 / 1510 / 593 KiB
//   level 6, Adaptive (libpng's)    275 / 206 / 254 ms  739 / 1450 / 581 KiB
// The default is 3.5-8x faster than libpng's for 15-21% more bytes. Parsing is apart from file
// I/O: encode_png/decode_png work on bytes in memory, write_png/read_png add the files.
//
//   flythrough::Image frame = flythrough::make_image(1280, 720, 3);
//   flythrough::Status s = flythrough::write_png("out/frame_00000.png", frame);
//   flythrough::Result<flythrough::Image> golden = flythrough::read_png("goldens/box.png");
//   if (!golden) std::fprintf(stderr, "%s\n", golden.error().message().c_str());
#pragma once

#include "image/atomic_file.h"
#include "image/image.h"

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace flythrough {

// Which PNG row filter the encoder applies (PNG spec section 9). Adaptive tries all five per row
// and keeps the one with the smallest sum of residuals: libpng's default, smallest files, slowest.
enum class PngFilter { None, Sub, Up, Average, Paeth, Adaptive };

// How zlib searches for repeats (zlib's deflateInit2 strategy). Default: libpng's choice, LZ77
// matches at any distance (Z_FILTERED on filtered rows). Rle: only runs of one byte value (Z_RLE);
// on the synthetic frames above it was ~35% faster and ~13% smaller, on the real render equally
// fast and 3% larger, so it is an option, not the default. HuffmanOnly: no matching (Z_HUFFMAN_ONLY).
enum class PngStrategy { Default, Rle, HuffmanOnly };

struct PngOptions {
  // zlib level 0 (store) .. 9 (smallest). 1 is the fastest level that still compresses; libpng's
  // own default is 6.
  int compression_level = 1;
  // SUB (difference to the left neighbour) costs one subtraction per byte and suits the smooth
  // shading of rendered frames; Adaptive is libpng's default.
  PngFilter filter = PngFilter::Sub;
  PngStrategy strategy = PngStrategy::Default;
};

// Level 6, Adaptive, Default strategy: what libpng does when nothing is set (byte-identical output).
inline constexpr PngOptions kLibpngDefaultOptions{6, PngFilter::Adaptive, PngStrategy::Default};

// Untrusted input limits for decoding, so a corrupt or hostile header cannot demand gigabytes.
struct PngReadLimits {
  uint32_t max_width = 1u << 16;  // PNG allows 2^31-1; nothing we render or compare is wider
  uint32_t max_height = 1u << 16;
  uint64_t max_pixels = 1u << 27;  // 128 Mpixel = 512 MiB as RGBA8 (8K UHD is 33 Mpixel)
  // read_png: bigger files are refused before reading. The largest PNG within max_pixels, stored
  // uncompressed, is ~512 MiB plus filter bytes and chunk overhead.
  uint64_t max_file_bytes = 600ull << 20;
};

// Why `options` cannot be used (e.g. "PNG compression level 12 is outside 0..9"), or "" if valid.
std::string png_options_problem(const PngOptions& options);

// Encodes an RGB8 image as PNG colour type 2 and an RGBA8 image as type 6 (straight alpha), 8 bits
// per channel, not interlaced, no ancillary chunks. Deterministic: same input, same bytes. The bytes
// are a complete PNG file; an Error has only `what` (the image or options at fault).
[[nodiscard]] Result<std::vector<uint8_t>> encode_png(const Image& image, const PngOptions& options = {});

// Encodes and writes atomically (see atomic_file.h): the file is complete or absent. Errors name
// `path` and say what failed, e.g. "out/f.png: file: cannot write: writing out/.f.png.tmp-12-12: File too
// large".
[[nodiscard]] Status write_png(const std::string& path, const Image& image, const PngOptions& options = {},
                               const FileWriteOptions& file_options = {});

// Decodes any valid PNG. 8-bit RGB stays RGB8 (3 channels) and 8-bit RGBA stays RGBA8; every other
// kind (palette, gray, gray+alpha, 16-bit, 1/2/4-bit, or RGB with a tRNS colour key) becomes RGBA8,
// with alpha 255 where the file has none, 16-bit samples rounded to 8 bits, interlacing undone and
// no gamma correction (the stored values, as a golden comparison needs). `name` is used in errors:
// "<name>: corrupt PNG near byte 1234: IDAT: CRC error" (Error{name, "", what}).
[[nodiscard]] Result<Image> decode_png(std::span<const uint8_t> bytes, const std::string& name,
                                       const PngReadLimits& limits = {});

// Reads the file and decodes it as decode_png does; errors begin with `path`.
[[nodiscard]] Result<Image> read_png(const std::string& path, const PngReadLimits& limits = {});

}  // namespace flythrough
