// Builds PNG files byte by byte with zlib, independent of the encoder under test, so the decoder
// can be checked on kinds we never write (palette, gray, 16-bit, interlaced) and on broken files.
#pragma once

#include <zlib.h>

#include <cstdint>
#include <string>
#include <vector>

namespace flythrough::test {

using Bytes = std::vector<uint8_t>;

inline void put_u32(Bytes& out, uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<uint8_t>(v >> shift));
}

inline uint32_t get_u32(const Bytes& in, size_t at) {
  return uint32_t{in[at]} << 24 | uint32_t{in[at + 1]} << 16 | uint32_t{in[at + 2]} << 8 | in[at + 3];
}

// length, type, data, CRC-32 of type + data (PNG spec 5.3).
inline Bytes png_chunk(const std::string& type, const Bytes& data) {
  Bytes out;
  put_u32(out, static_cast<uint32_t>(data.size()));
  Bytes body(type.begin(), type.end());
  body.insert(body.end(), data.begin(), data.end());
  out.insert(out.end(), body.begin(), body.end());
  put_u32(out, static_cast<uint32_t>(crc32(0, body.data(), static_cast<uInt>(body.size()))));
  return out;
}

inline const Bytes kPngSignature = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};

struct PngSpec {
  uint32_t width = 1, height = 1;
  uint8_t bit_depth = 8, color_type = 2, interlace = 0;
  Bytes scanlines;                  // already filtered: each row starts with its filter byte
  std::vector<Bytes> extra_chunks;  // PLTE, tRNS: between IHDR and IDAT
  bool with_iend = true;
};

inline Bytes build_png(const PngSpec& spec) {
  Bytes ihdr;
  put_u32(ihdr, spec.width);
  put_u32(ihdr, spec.height);
  ihdr.insert(ihdr.end(), {spec.bit_depth, spec.color_type, 0, 0, spec.interlace});
  uLongf packed_size = compressBound(static_cast<uLong>(spec.scanlines.size()));
  Bytes packed(packed_size);
  compress(packed.data(), &packed_size, spec.scanlines.data(), static_cast<uLong>(spec.scanlines.size()));
  packed.resize(packed_size);

  Bytes out = kPngSignature;
  const auto append = [&](const Bytes& b) { out.insert(out.end(), b.begin(), b.end()); };
  append(png_chunk("IHDR", ihdr));
  for (const Bytes& c : spec.extra_chunks) append(c);
  append(png_chunk("IDAT", packed));
  if (spec.with_iend) append(png_chunk("IEND", {}));
  return out;
}

struct ChunkView {
  std::string type;
  size_t data_at = 0;  // offset of the chunk's data in the file
  uint32_t length = 0;
};

inline std::vector<ChunkView> list_chunks(const Bytes& png) {
  std::vector<ChunkView> chunks;
  for (size_t at = 8; at + 12 <= png.size();) {
    ChunkView c;
    c.length = get_u32(png, at);
    c.type.assign(png.begin() + at + 4, png.begin() + at + 8);
    c.data_at = at + 8;
    chunks.push_back(c);
    at += 12 + c.length;
  }
  return chunks;
}

// The concatenated IDAT payload (the zlib stream).
inline Bytes idat_stream(const Bytes& png) {
  Bytes stream;
  for (const ChunkView& c : list_chunks(png))
    if (c.type == "IDAT") stream.insert(stream.end(), png.begin() + c.data_at, png.begin() + c.data_at + c.length);
  return stream;
}

// Inflates the IDAT stream into the filtered scanlines; empty on a zlib error.
inline Bytes inflate_idat(const Bytes& png, size_t expected_size) {
  const Bytes stream = idat_stream(png);
  Bytes raw(expected_size);
  uLongf raw_size = static_cast<uLongf>(raw.size());
  if (uncompress(raw.data(), &raw_size, stream.data(), static_cast<uLong>(stream.size())) != Z_OK) return {};
  raw.resize(raw_size);
  return raw;
}

}  // namespace flythrough::test
