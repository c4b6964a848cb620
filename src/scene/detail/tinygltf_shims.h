// Every place where src/scene depends on how tinygltf 2.7.0 (Debian's libtinygltf-dev) behaves inside,
// rather than on its documented API (internal to src/scene). Each shim has a test in
// tests/scene/tinygltf_shims_test.cpp named after the tinygltf behaviour it mirrors, so an upgrade that
// changes one fails a named test instead of breaking loads silently.
//
//   ServedFiles served;
//   serve(served, "tex%20a.png", bytes);           // keyed by the name tinygltf will ask for
//   loader.SetFsCallbacks(served_file_callbacks(served));
//   if (!ok) return ctx.fail("", "glTF: " + tinygltf_first_error_line(err));
//   for (const std::string& w : tinygltf_warnings_to_keep(warn)) ctx.warn("glTF", w);
#pragma once

#include "scene/detail/glb.h"
#include "scene/detail/tinygltf_config.h"

#include <cstddef>
#include <cstdint>
#include <map>
#include <span>
#include <string>
#include <vector>

namespace flythrough::detail {

// tinygltf's URI decoding (its copy of dlib::urldecode): '+' becomes a space and an invalid escape
// becomes a zero nibble, unlike RFC 3986 percent_decode. Our served-file keys must match it.
std::string tinygltf_uri_decode(const std::string& uri);

// Files read ahead of tinygltf, handed to it through its file-system callbacks so that it never
// touches the disk itself. Keyed by the name tinygltf will ask for: the URI as its own decoder
// turns it into a path, joined to an empty base folder.
struct ServedFiles {
  struct Entry {
    std::vector<unsigned char> bytes;
    int uses = 0;  // readers still to come: the last one takes the bytes without a copy
  };
  std::map<std::string, Entry> files;
};

// Adds the bytes of `uri` (counting one more reader when it is already there).
void serve(ServedFiles& served, const std::string& uri, std::vector<unsigned char> bytes);

// File-system callbacks that answer only from `served` (which must outlive the load) and never write.
tinygltf::FsCallbacks served_file_callbacks(ServedFiles& served);

// True for the data: prefixes tinygltf decodes; any other data: URI would be mistaken for a file name.
bool is_tinygltf_data_uri(const std::string& uri);

// Bytes a base64 data URI decodes to (ignoring '=' padding), as tinygltf's decoder counts them.
std::size_t data_uri_decoded_size(const std::string& uri);

// The JSON with "indices" removed from every primitive that has KHR_draco_mesh_compression: tinygltf
// (built without its own Draco support) insists that indices accessors have buffer views, which
// Draco-compressed primitives lack. The JSON must already have passed scan_gltf_json.
std::string without_draco_indices(std::span<const std::uint8_t> json_text);

// tinygltf reads a GLB only as exactly header, JSON chunk, BIN chunk, each 4-byte aligned, with the
// header's length equal to their sum. Empty when `glb` (whose JSON is replaced by `json` when
// `json_rewritten`) is already so; otherwise the same content rebuilt in that shape.
std::vector<std::uint8_t> glb_for_tinygltf(const GlbLayout& glb, std::span<const std::uint8_t> json,
                                           bool json_rewritten);

// The first line of tinygltf's error text, which may hold several.
std::string tinygltf_first_error_line(const std::string& text);

// tinygltf's warning lines minus those about missing image files ("File not found..." and
// "...for image[N]..."), which our own pre-pass reports already, with the resolved path.
std::vector<std::string> tinygltf_warnings_to_keep(const std::string& text);

}  // namespace flythrough::detail
