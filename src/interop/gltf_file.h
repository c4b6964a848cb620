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
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace flythrough {

struct GltfFile {
  std::string name;              // as given, for messages
  std::filesystem::path folder;  // relative URIs resolve against it ("." for a bare name; empty: none do)
  bool glb = false;
  bool has_bin = false;  // a GLB with a BIN chunk
  GltfJson doc;
  std::vector<uint8_t> bin;  // the BIN chunk
  // Follow symbolic links in the scene's folder that lead out of it (render's --allow-outside-links);
  // absolute and ../ URIs stay refused either way (base/file_uri.h).
  bool allow_outside_links = false;
};

// Files larger than this are refused (a scene of gigabytes is not edited in memory).
inline constexpr std::uintmax_t kMaxGltfFileBytes = std::uintmax_t{2} << 30;

// The JSON is held to the scene loader's limits (base/json_limits.h): nesting, values per byte budget.
Result<GltfFile> read_gltf_file(const std::string& file);

// The same from bytes in memory: `name` labels errors, `folder` is where buffer URIs resolve (empty:
// every external URI is an error, as for the scene loader's load_scene_from_memory).
Result<GltfFile> parse_gltf_file(std::span<const uint8_t> bytes, const std::string& name,
                                 const std::filesystem::path& folder);

// JSON text parsed like GltfJson::parse under the scene loader's limits (base/json_limits.h): nesting
// past kGltfMaxJsonDepth, or more values than kMaxGltfFileBytes less `file_bytes` holds at
// kJsonDomBytesPerValue each, throw read_detail::Failure at "JSON" from a SAX count that runs before
// any DOM is built; a syntax error throws nlohmann's parse_error. Every JSON reader of src/interop
// uses it.
GltfJson parse_json_limited(std::string_view text, std::size_t file_bytes);

// A whole (JSON) file as text, refused beyond kMaxGltfFileBytes; errors "FILE: file: WHAT".
Result<std::string> read_text_file(const std::string& file);

// The bytes of buffers[index]: the GLB BIN chunk, a base64 data: URI, or a file inside the glTF's
// folder under the scene loader's URI rule (base/file_uri.h); errors name "/buffers/N/uri".
Result<std::vector<uint8_t>> buffer_bytes(const GltfFile& file, int index);

// A GLB: the JSON chunk (padded with spaces) and, when bin is not empty, a BIN chunk (zero-padded).
std::vector<uint8_t> glb_bytes(const GltfJson& doc, const std::vector<uint8_t>& bin);

}  // namespace flythrough
