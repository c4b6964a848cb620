// A glTF file as its JSON document plus the bytes of its buffers, for code that edits or reads the
// document itself (src/scene converts a glTF into our render types instead). Reads .gltf and .glb
// (the GLB container: a JSON chunk and an optional BIN chunk) and writes GLB.
//
//   Result<GltfFile> file = read_gltf_file("scene.glb");
//   Result<std::vector<uint8_t>> bytes = buffer_bytes(*file, 0);
//   std::vector<uint8_t> glb = glb_bytes(file->doc, file->bin);
#pragma once

#include "base/error.h"
#include "interop/gltf_camera.h"

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace flythrough {

struct GltfFile {
  std::string name;              // as given, for messages
  std::filesystem::path folder;  // relative URIs resolve against it
  bool glb = false;
  bool has_bin = false;  // a GLB with a BIN chunk
  GltfJson doc;
  std::vector<uint8_t> bin;  // the BIN chunk
};

// Files larger than this are refused (a scene of gigabytes is not edited in memory).
inline constexpr std::uintmax_t kMaxGltfFileBytes = std::uintmax_t{2} << 30;

Result<GltfFile> read_gltf_file(const std::string& file);

// A whole (JSON) file as text, refused beyond kMaxGltfFileBytes; errors "FILE: file: WHAT".
Result<std::string> read_text_file(const std::string& file);

// The bytes of buffers[index]: the GLB BIN chunk, a base64 data: URI, or a file beside the glTF.
Result<std::vector<uint8_t>> buffer_bytes(const GltfFile& file, int index);

// A GLB: the JSON chunk (padded with spaces) and, when bin is not empty, a BIN chunk (zero-padded).
std::vector<uint8_t> glb_bytes(const GltfJson& doc, const std::vector<uint8_t>& bin);

}  // namespace flythrough
