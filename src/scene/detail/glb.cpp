#include "scene/detail/glb.h"

#include <cstring>

namespace flythrough {
namespace {

constexpr std::uint32_t kMagic = 0x46546C67;      // "glTF"
constexpr std::uint32_t kChunkJson = 0x4E4F534A;  // "JSON"
constexpr std::uint32_t kChunkBin = 0x004E4942;   // "BIN\0"

std::uint32_t read_u32(const std::uint8_t* p) {
  // GLB is little-endian, as is every platform we build for.
  std::uint32_t v;
  std::memcpy(&v, p, 4);
  return v;
}

}  // namespace

bool is_glb(std::span<const std::uint8_t> bytes) { return bytes.size() >= 4 && read_u32(bytes.data()) == kMagic; }

Result<GlbLayout> parse_glb(std::span<const std::uint8_t> bytes) {
  GlbLayout g;
  const std::size_t size = bytes.size();
  if (size < 12) {
    return fail("", "", "GLB truncated: " + std::to_string(size) + " bytes, the header alone needs 12");
  }
  if (read_u32(bytes.data()) != kMagic) {
    return fail("", "", "not a GLB file (bad magic)");
  }
  const std::uint32_t version = read_u32(bytes.data() + 4);
  if (version != 2) {
    return fail("", "", "GLB version " + std::to_string(version) + " is not supported (only 2)");
  }
  const std::uint32_t length = read_u32(bytes.data() + 8);
  if (length > size) {
    return fail(
        "", "",
        "GLB truncated: header declares " + std::to_string(length) + " bytes, file has " + std::to_string(size));
  }
  if (length < size) {
    g.warning = "GLB has " + std::to_string(size - length) + " bytes after its declared length; ignored";
  }
  g.length = length;
  std::size_t pos = 12;
  int chunk = 0;
  while (pos < length) {
    if (length - pos < 8) {
      return fail("", "",
                  "GLB truncated: chunk " + std::to_string(chunk) + " header at byte " + std::to_string(pos) +
                      " needs 8 bytes, " + std::to_string(length - pos) + " left");
    }
    const std::uint32_t chunk_length = read_u32(bytes.data() + pos);
    const std::uint32_t chunk_type = read_u32(bytes.data() + pos + 4);
    pos += 8;
    if (chunk_length > length - pos) {
      return fail("", "",
                  "GLB truncated: chunk " + std::to_string(chunk) + " declares " + std::to_string(chunk_length) +
                      " bytes, " + std::to_string(length - pos) + " left");
    }
    const std::span<const std::uint8_t> payload = bytes.subspan(pos, chunk_length);
    if (chunk == 0) {
      if (chunk_type != kChunkJson) {
        return fail("", "", "GLB chunk 0 is not JSON");
      }
      if (chunk_length == 0) {
        return fail("", "", "GLB JSON chunk is empty");
      }
      g.json = payload;
    } else if (chunk_type == kChunkBin) {
      if (chunk != 1) {
        return fail("", "",
                    "GLB BIN chunk must directly follow the JSON chunk (found as chunk " + std::to_string(chunk) + ")");
      }
      g.bin = payload;
      g.bin_follows_json = true;
    }
    // Other chunk types are reserved for extensions and skipped, as the spec requires.
    pos += chunk_length;
    // Chunks are 4-byte aligned; a last chunk without padding is tolerated.
    pos = (pos + 3) & ~std::size_t(3);
    ++chunk;
  }
  if (chunk == 0) {
    return fail("", "", "GLB has no JSON chunk");
  }
  return g;
}

std::vector<std::uint8_t> write_glb(std::string_view json, std::span<const std::uint8_t> bin) {
  const std::size_t json_padded = (json.size() + 3) & ~std::size_t(3);
  const std::size_t bin_padded = (bin.size() + 3) & ~std::size_t(3);
  const std::size_t total = 12 + 8 + json_padded + (bin.empty() ? 0 : 8 + bin_padded);
  std::vector<std::uint8_t> out(total, 0);
  auto put_u32 = [&out](std::size_t at, std::uint32_t v) { std::memcpy(out.data() + at, &v, 4); };
  put_u32(0, kMagic);
  put_u32(4, 2);
  put_u32(8, static_cast<std::uint32_t>(total));
  put_u32(12, static_cast<std::uint32_t>(json_padded));
  put_u32(16, kChunkJson);
  std::memcpy(out.data() + 20, json.data(), json.size());
  std::memset(out.data() + 20 + json.size(), ' ', json_padded - json.size());
  if (!bin.empty()) {
    const std::size_t at = 20 + json_padded;
    put_u32(at, static_cast<std::uint32_t>(bin_padded));
    put_u32(at + 4, kChunkBin);
    std::memcpy(out.data() + at + 8, bin.data(), bin.size());
  }
  return out;
}

}  // namespace flythrough
