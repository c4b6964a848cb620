// The binary glTF container (GLB): a 12-byte header, a JSON chunk, and an optional BIN chunk.
// Validates the layout of untrusted bytes and returns views into them.
//
//   if (flythrough::is_glb(bytes)) {
//     flythrough::Result<flythrough::GlbLayout> glb = flythrough::parse_glb(bytes);
//     if (!glb) fail(glb.error().what);
//     parse_json(glb->json);  // glb->bin is empty when the file has no BIN chunk
//   }
#pragma once

#include "base/error.h"

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace flythrough {

// True when the bytes start with the GLB magic "glTF".
bool is_glb(std::span<const std::uint8_t> bytes);

struct GlbLayout {
  std::span<const std::uint8_t> json;  // chunk 0 payload
  std::span<const std::uint8_t> bin;   // the BIN chunk payload; empty when absent
  std::size_t length = 0;              // total length from the header (<= bytes.size())
  bool bin_follows_json = false;       // BIN is chunk 1 (the only place tinygltf looks for it)
  std::string warning;                 // e.g. trailing bytes after the declared length
};

// The layout, or an Error whose `what` says (in one line) why it is not a valid GLB.
Result<GlbLayout> parse_glb(std::span<const std::uint8_t> bytes);

// Builds a GLB from JSON text and a BIN payload (no BIN chunk when `bin` is empty), padding the JSON
// with spaces and the BIN with zeros to 4-byte boundaries as the spec requires.
std::vector<std::uint8_t> write_glb(std::string_view json, std::span<const std::uint8_t> bin);

}  // namespace flythrough
