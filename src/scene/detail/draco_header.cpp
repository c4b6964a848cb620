#include "scene/detail/draco_header.h"

#include <algorithm>
#include <string>

namespace flythrough::detail {
namespace {

// Reads the stream front to back; any read past the end sets `truncated` and returns 0.
struct Reader {
  std::span<const std::uint8_t> bytes;
  std::size_t at = 0;
  bool truncated = false;

  std::uint64_t u8() {
    if (at >= bytes.size()) return truncated = true, 0;
    return bytes[at++];
  }
  std::uint64_t u16() { return u8() | (u8() << 8); }
  std::uint64_t u32() { return u16() | (u16() << 16); }
  // LEB128 as Draco writes it: at most 5 bytes for a 32-bit value.
  std::uint64_t varint() {
    std::uint64_t value = 0;
    for (int shift = 0; shift < 35; shift += 7) {
      const std::uint64_t byte = u8();
      value |= (byte & 0x7f) << shift;
      if (!(byte & 0x80) || truncated) return value;
    }
    return truncated = true, 0;
  }
  void skip(std::uint64_t n) {
    if (n > bytes.size() - at) truncated = true, at = bytes.size();
    else at += n;
  }
};

constexpr int kMaxMetadataDepth = 32;  // deeper nesting is not something an encoder writes

// One metadata element and its sub-elements; false when nested deeper than kMaxMetadataDepth.
bool skip_metadata_element(Reader& r, int depth) {
  if (depth > kMaxMetadataDepth) return false;
  const std::uint64_t entries = r.varint();
  for (std::uint64_t i = 0; i < entries && !r.truncated; ++i) {
    r.skip(r.u8());  // key
    r.skip(r.u8());  // value
  }
  const std::uint64_t children = r.varint();
  for (std::uint64_t i = 0; i < children && !r.truncated; ++i) {
    r.skip(r.u8());  // child key
    if (!skip_metadata_element(r, depth + 1)) return false;
  }
  return true;
}

bool skip_metadata(Reader& r) {
  const std::uint64_t attribute_metadata = r.varint();
  for (std::uint64_t i = 0; i < attribute_metadata && !r.truncated; ++i) {
    r.varint();  // attribute id
    if (!skip_metadata_element(r, 0)) return false;
  }
  return skip_metadata_element(r, 0);
}

}  // namespace

Result<DracoCounts> read_draco_counts(std::span<const std::uint8_t> bytes) {
  constexpr std::uint8_t kMagic[] = {'D', 'R', 'A', 'C', 'O'};
  if (bytes.size() < 11 || !std::equal(std::begin(kMagic), std::end(kMagic), bytes.begin())) {
    return fail("", "", "not a Draco stream (no DRACO header)");
  }
  Reader r{bytes, 5};
  const std::uint64_t major = r.u8(), minor = r.u8();
  const std::uint64_t version = major * 10 + minor;  // 22 = bitstream 2.2, as Draco compares them
  const std::uint64_t encoder_type = r.u8(), method = r.u8(), flags = r.u16();
  if (major < 1 || major > 2 || minor > 9) {
    return fail("", "",
                "Draco bitstream version " + std::to_string(major) + "." + std::to_string(minor) + " is not supported");
  }
  if (encoder_type != 1)
    return fail("", "", "Draco stream is not a triangle mesh (encoder type " + std::to_string(encoder_type) + ")");
  if (method > 1) return fail("", "", "unknown Draco encoding method " + std::to_string(method));
  if ((flags & 0x8000) && !skip_metadata(r)) return fail("", "", "Draco metadata is nested too deeply");

  DracoCounts counts;
  counts.edgebreaker = method == 1;
  if (!counts.edgebreaker) {
    counts.faces = version < 22 ? r.u32() : r.varint();
    counts.vertices = version < 22 ? r.u32() : r.varint();
  } else {
    // Counts are 32-bit words before bitstream 2.0, varints from 2.0 on.
    auto count = [&] { return version < 20 ? r.u32() : r.varint(); };
    r.u8();                     // traversal decoder type
    if (version < 22) count();  // new vertices, no longer written from 2.2 on
    counts.vertices = count();
    counts.faces = count();
    r.u8();  // attribute data count
    const std::uint64_t symbols = count();
    const std::uint64_t split_symbols = count();
    if (!r.truncated && (symbols > counts.faces || split_symbols > symbols)) {
      return fail("", "",
                  "Draco connectivity declares " + std::to_string(symbols) + " symbols and " +
                      std::to_string(split_symbols) + " split symbols for " + std::to_string(counts.faces) + " faces");
    }
    counts.vertices += split_symbols;
  }
  if (r.truncated) return fail("", "", "Draco stream ends inside its header");
  return counts;
}

}  // namespace flythrough::detail
