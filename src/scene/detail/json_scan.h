// A streaming pre-pass over a glTF's JSON (internal to src/scene) that runs before tinygltf sees the
// file. It measures nesting depth (tinygltf converts extras recursively, so depth must be bounded)
// and collects the fields needed to check URIs, sizes and buffer views before anything is read or
// allocated: buffers[].uri/byteLength, bufferViews[].buffer/byteOffset/byteLength, images[].uri/
// bufferView/name. No DOM is built.
//
//   Result<JsonScan> scan = scan_gltf_json(json_text, 256);
//   if (!scan) fail("JSON", scan.error().what);
#pragma once

#include "base/error.h"

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace flythrough::detail {

// A JSON number that must be a non-negative integer: present/valid distinguish "absent" from "wrong".
struct JsonCount {
  bool present = false;
  bool valid = false;  // a non-negative integer below 2^63
  std::uint64_t value = 0;
};

struct ScannedBuffer {
  std::optional<std::string> uri;
  JsonCount byte_length;
};

struct ScannedView {
  JsonCount buffer, byte_offset, byte_length;
};

struct ScannedImage {
  std::optional<std::string> uri;
  std::optional<std::string> name;
  JsonCount buffer_view;
};

struct JsonScan {
  std::vector<ScannedBuffer> buffers;
  std::vector<ScannedView> views;
  std::vector<ScannedImage> images;
  int max_depth = 0;
  std::size_t values = 0;       // JSON values of any kind (scalars and containers)
  std::size_t free_values = 0;  // of those, the ones inside an "extras" or "extensions" member (any depth)
  bool mentions_draco = false;  // some object has a "KHR_draco_mesh_compression" key
};

// The scan, or an Error whose `what` is the parse error (with line and column) or the depth violation.
Result<JsonScan> scan_gltf_json(std::span<const std::uint8_t> json, int max_depth);

}  // namespace flythrough::detail
