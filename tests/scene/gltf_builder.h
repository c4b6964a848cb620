// GltfBuilder: small glTF 2.0 files for tests, built in memory (nlohmann JSON plus one binary
// buffer), written out as embedded .gltf (base64 data URI), .glb, or .gltf + .bin in a TempDir.
//
//   GltfBuilder b;
//   int pos = b.floats({0,0,0, 1,0,0, 0,1,0}, "VEC3");
//   b.scene({b.node({{"mesh", b.mesh({{"POSITION", pos}})}})});
//   Loaded r = load(b);  // embedded .gltf through load_scene_from_memory
#pragma once

#include "scene/detail/glb.h"
#include "scene/load_scene.h"
#include "scene_loaded.h"

#include <nlohmann/json.hpp>
#include <stb/stb_image_write.h>

#include <atomic>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>
#include <vector>

namespace flythrough::test {

using nlohmann::json;

constexpr int kByte = 5120, kUByte = 5121, kShort = 5122, kUShort = 5123, kUInt = 5125, kFloat = 5126;

inline std::string base64(const std::uint8_t* data, std::size_t n) {
  static const char* const table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((n + 2) / 3 * 4);
  for (std::size_t i = 0; i < n; i += 3) {
    const std::uint32_t b0 = data[i], b1 = i + 1 < n ? data[i + 1] : 0, b2 = i + 2 < n ? data[i + 2] : 0;
    const std::uint32_t v = (b0 << 16) | (b1 << 8) | b2;
    out += table[(v >> 18) & 63];
    out += table[(v >> 12) & 63];
    out += i + 1 < n ? table[(v >> 6) & 63] : '=';
    out += i + 2 < n ? table[v & 63] : '=';
  }
  return out;
}

inline std::vector<std::uint8_t> bytes_of(const std::string& s) { return {s.begin(), s.end()}; }

// A PNG of w x h RGBA8 pixels, encoded by libstb's stb_image_write.
inline std::vector<std::uint8_t> png_rgba(int w, int h, const std::vector<std::uint8_t>& rgba) {
  std::vector<std::uint8_t> out;
  stbi_write_png_to_func(
      [](void* ctx, void* data, int size) {
        auto* o = static_cast<std::vector<std::uint8_t>*>(ctx);
        const auto* p = static_cast<const std::uint8_t*>(data);
        o->insert(o->end(), p, p + size);
      },
      &out, w, h, 4, rgba.data(), w * 4);
  return out;
}

class GltfBuilder {
 public:
  json doc;
  std::vector<std::uint8_t> bin;

  GltfBuilder() { doc["asset"] = {{"version", "2.0"}}; }

  int add(const char* array, json object) {
    json& a = doc[array];
    a.push_back(std::move(object));
    return static_cast<int>(a.size()) - 1;
  }

  // Appends bytes (4-aligned) to the binary buffer as a new buffer view.
  int view(const void* data, std::size_t size, int stride = 0) {
    while (bin.size() % 4) bin.push_back(0);
    const std::size_t offset = bin.size();
    bin.resize(offset + size);
    std::memcpy(bin.data() + offset, data, size);
    json v = {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", size}};
    if (stride) v["byteStride"] = stride;
    return add("bufferViews", v);
  }
  template <typename T>
  int view(const std::vector<T>& values, int stride = 0) {
    return view(values.data(), values.size() * sizeof(T), stride);
  }

  int accessor(int view_index, int ctype, std::size_t count, const std::string& type, bool normalized = false,
               std::size_t offset = 0) {
    json a = {{"componentType", ctype}, {"count", count}, {"type", type}};
    if (view_index >= 0) a["bufferView"] = view_index;
    if (offset) a["byteOffset"] = offset;
    if (normalized) a["normalized"] = true;
    return add("accessors", a);
  }

  static int components(const std::string& type) {
    return type == "SCALAR" ? 1 : type == "VEC2" ? 2 : type == "VEC3" ? 3 : 4;
  }

  // A tightly packed accessor over `values` of component type T.
  template <typename T>
  int data(const std::vector<T>& values, int ctype, const std::string& type, bool normalized = false) {
    return accessor(view(values), ctype, values.size() / static_cast<std::size_t>(components(type)), type, normalized);
  }
  int floats(const std::vector<float>& v, const std::string& type) { return data(v, kFloat, type); }
  int indices(const std::vector<std::uint32_t>& v) { return data(v, kUInt, "SCALAR"); }

  int mesh(json attributes, int indices_accessor = -1, int mode = 4, int material = -1) {
    json p = {{"attributes", std::move(attributes)}};
    if (indices_accessor >= 0) p["indices"] = indices_accessor;
    if (mode != 4) p["mode"] = mode;
    if (material >= 0) p["material"] = material;
    return add("meshes", {{"primitives", json::array({p})}});
  }
  int node(json n) { return add("nodes", n.is_null() ? json::object() : std::move(n)); }
  int scene(std::vector<int> nodes) {
    const int s = add("scenes", {{"nodes", nodes}});
    if (!doc.contains("scene")) doc["scene"] = s;
    return s;
  }

  // The JSON with buffer 0 given `uri` (or none, for a GLB's BIN chunk).
  std::string json_text(const std::string& uri, bool with_uri = true) const {
    json d = doc;
    if (!bin.empty()) {
      json b = {{"byteLength", bin.size()}};
      if (with_uri) b["uri"] = uri;
      d["buffers"] = json::array({b});
    }
    return d.dump();
  }
  std::string gltf_embedded() const {
    return json_text("data:application/octet-stream;base64," + base64(bin.data(), bin.size()));
  }
  std::vector<std::uint8_t> glb() const { return write_glb(json_text("", false), bin); }
};

// A fresh folder under the system temp folder, removed with everything in it on destruction.
class TempDir {
 public:
  TempDir() {
    static std::atomic<int> counter{0};
    path_ = std::filesystem::temp_directory_path() /
            ("flythrough-scene-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path write(const std::string& name, const std::vector<std::uint8_t>& bytes) const {
    const std::filesystem::path p = path_ / name;
    std::filesystem::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary)
        .write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    return p;
  }
  std::filesystem::path write(const std::string& name, const std::string& text) const {
    return write(name, bytes_of(text));
  }

 private:
  std::filesystem::path path_;
};

inline Loaded load_text(const std::string& gltf, const SceneLoadOptions& options = {},
                        const std::filesystem::path& base = {}) {
  const std::vector<std::uint8_t> b = bytes_of(gltf);
  return loaded_scene_from_memory(b, base, "test.gltf", options);
}

inline Loaded load(const GltfBuilder& b, const SceneLoadOptions& options = {}) {
  return load_text(b.gltf_embedded(), options);
}

inline std::string warnings_text(const Loaded& r) {
  std::string s;
  // "WHERE: WHAT" per line, without the file every warning of one load shares.
  for (const Warning& w : r.warnings) s += Error{"", w.where, w.what}.message() + "\n";
  return s;
}

inline std::string error_text(const Loaded& r) { return r.scene ? "(no error)" : r.scene.error().message(); }

}  // namespace flythrough::test
