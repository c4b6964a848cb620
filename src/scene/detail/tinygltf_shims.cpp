#include "scene/detail/tinygltf_shims.h"

#include <nlohmann/json.hpp>

#include <string_view>

namespace flythrough::detail {
namespace {

bool fs_exists(const std::string& name, void* user) { return static_cast<ServedFiles*>(user)->files.count(name) != 0; }

std::string fs_expand(const std::string& name, void*) { return name; }

bool fs_read(std::vector<unsigned char>* out, std::string* err, const std::string& name, void* user) {
  auto& files = static_cast<ServedFiles*>(user)->files;
  const auto it = files.find(name);
  if (it == files.end()) {
    if (err) *err += "not provided: " + name;
    return false;
  }
  if (--it->second.uses <= 0) *out = std::move(it->second.bytes);
  else *out = it->second.bytes;
  return true;
}

bool fs_write(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
  if (err) *err += "writing is disabled";
  return false;
}

}  // namespace

std::string tinygltf_uri_decode(const std::string& s) {
  auto hex = [](unsigned char c) -> unsigned char {
    if (c >= '0' && c <= '9') return static_cast<unsigned char>(c - '0');
    if (c >= 'a' && c <= 'f') return static_cast<unsigned char>(c - 'a' + 10);
    if (c >= 'A' && c <= 'F') return static_cast<unsigned char>(c - 'A' + 10);
    return 0;
  };
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '+') {
      out += ' ';
    } else if (s[i] == '%' && s.size() > i + 2) {
      out += static_cast<char>((hex(static_cast<unsigned char>(s[i + 1])) << 4) |
                               hex(static_cast<unsigned char>(s[i + 2])));
      i += 2;
    } else {
      out += s[i];
    }
  }
  return out;
}

void serve(ServedFiles& served, const std::string& uri, std::vector<unsigned char> bytes) {
  ServedFiles::Entry& e = served.files[tinygltf_uri_decode(uri)];
  if (e.uses == 0) e.bytes = std::move(bytes);
  ++e.uses;
}

tinygltf::FsCallbacks served_file_callbacks(ServedFiles& served) {
  return tinygltf::FsCallbacks{&fs_exists, &fs_expand, &fs_read, &fs_write, &served};
}

bool is_tinygltf_data_uri(const std::string& uri) {
  static const char* const prefixes[] = {
      "data:application/octet-stream;base64,",
      "data:image/jpeg;base64,",
      "data:image/png;base64,",
      "data:image/bmp;base64,",
      "data:image/gif;base64,",
      "data:text/plain;base64,",
      "data:application/gltf-buffer;base64,",
  };
  for (const char* p : prefixes)
    if (uri.rfind(p, 0) == 0) return true;
  return false;
}

std::size_t data_uri_decoded_size(const std::string& uri) {
  const std::size_t comma = uri.find(',');
  if (comma == std::string::npos) return 0;
  std::size_t chars = uri.size() - comma - 1;
  for (std::size_t k = 0; k < 2 && chars > 0 && uri[comma + chars] == '='; ++k) --chars;
  return chars / 4 * 3 + (chars % 4 == 0 ? 0 : chars % 4 - 1);
}

std::string without_draco_indices(std::span<const std::uint8_t> text) {
  nlohmann::json doc = nlohmann::json::parse(text.begin(), text.end());
  auto meshes = doc.find("meshes");
  if (meshes == doc.end() || !meshes->is_array()) return doc.dump();
  for (nlohmann::json& mesh : *meshes) {
    if (!mesh.is_object() || !mesh.contains("primitives") || !mesh["primitives"].is_array()) continue;
    for (nlohmann::json& prim : mesh["primitives"]) {
      if (!prim.is_object()) continue;
      const auto ext = prim.find("extensions");
      if (ext != prim.end() && ext->is_object() && ext->contains("KHR_draco_mesh_compression")) prim.erase("indices");
    }
  }
  return doc.dump();
}

std::vector<std::uint8_t> glb_for_tinygltf(const GlbLayout& glb, std::span<const std::uint8_t> json,
                                           bool json_rewritten) {
  const std::size_t exact = 20 + glb.json.size() + (glb.bin.empty() ? 0 : 8 + glb.bin.size());
  const bool as_is = !json_rewritten && glb.length == exact && glb.json.size() % 4 == 0 && glb.bin.size() % 4 == 0;
  if (as_is) return {};
  return write_glb(std::string_view(reinterpret_cast<const char*>(json.data()), json.size()), glb.bin);
}

std::string tinygltf_first_error_line(const std::string& text) {
  std::size_t start = text.find_first_not_of(" \n\r\t");
  if (start == std::string::npos) return "tinygltf could not parse the file";
  const std::size_t end = text.find_first_of("\n\r", start);
  return text.substr(start, end == std::string::npos ? std::string::npos : end - start);
}

std::vector<std::string> tinygltf_warnings_to_keep(const std::string& text) {
  std::vector<std::string> kept;
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(pos, end - pos);
    pos = end + 1;
    if (line.empty() || line.rfind("File not found", 0) == 0 || line.find("for image[") != std::string::npos) continue;
    kept.push_back(std::move(line));
  }
  return kept;
}

}  // namespace flythrough::detail
