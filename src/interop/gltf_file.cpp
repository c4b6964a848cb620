#include "interop/gltf_file.h"

#include <charconv>
#include <cstring>
#include <optional>
#include <fstream>
#include <iterator>
#include <system_error>

namespace flythrough {
namespace {

constexpr uint32_t kGlbMagic = 0x46546C67;  // "glTF"
constexpr uint32_t kJsonChunk = 0x4E4F534A;
constexpr uint32_t kBinChunk = 0x004E4942;

uint32_t read_u32(const std::vector<uint8_t>& bytes, size_t at) {
  uint32_t v;
  std::memcpy(&v, bytes.data() + at, 4);
  return v;
}

void put_u32(std::vector<uint8_t>& out, uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(uint8_t(v >> (8 * i)));
}

Result<std::vector<uint8_t>> read_bytes(const std::filesystem::path& path, const std::string& name) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return fail(name, "file", "cannot open: not a regular file");
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) return fail(name, "file", "cannot read: " + ec.message());
  if (size > kMaxGltfFileBytes) return fail(name, "file", "too large (" + std::to_string(size) + " bytes)");
  std::ifstream in(path, std::ios::binary);
  std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (!in.good() && !in.eof()) return fail(name, "file", "cannot read");
  return bytes;
}

Status parse_glb(const std::vector<uint8_t>& bytes, GltfFile& out) {
  if (bytes.size() < 20 || read_u32(bytes, 4) != 2) return fail(out.name, "GLB header", "not a GLB version 2 file");
  const size_t length = std::min<size_t>(read_u32(bytes, 8), bytes.size());
  size_t at = 12;
  bool have_json = false;
  while (at + 8 <= length) {
    const size_t chunk = read_u32(bytes, at), type = read_u32(bytes, at + 4);
    if (chunk > length - at - 8)
      return fail(out.name, "GLB chunk at byte " + std::to_string(at), "runs past the end of the file");
    const auto begin = bytes.begin() + long(at + 8);
    if (type == kJsonChunk && !have_json) {
      try {
        out.doc = GltfJson::parse(begin, begin + long(chunk));
      } catch (const std::exception& e) {
        return fail(out.name, "GLB JSON chunk", std::string("not JSON: ") + e.what());
      }
      have_json = true;
    } else if (type == kBinChunk && !out.has_bin) {
      out.bin.assign(begin, begin + long(chunk));
      out.has_bin = true;
    }
    at += 8 + chunk;
  }
  if (!have_json) return fail(out.name, "GLB", "no JSON chunk");
  return {};
}

int base64_value(char c) {
  if (c >= 'A' && c <= 'Z') return c - 'A';
  if (c >= 'a' && c <= 'z') return c - 'a' + 26;
  if (c >= '0' && c <= '9') return c - '0' + 52;
  if (c == '+') return 62;
  if (c == '/') return 63;
  return -1;
}

std::optional<std::vector<uint8_t>> base64_decode(std::string_view text) {
  std::vector<uint8_t> out;
  uint32_t bits = 0;
  int count = 0;
  for (const char c : text) {
    if (c == '=') break;
    const int v = base64_value(c);
    if (v < 0) return std::nullopt;
    bits = bits << 6 | uint32_t(v);
    if ((count += 6) >= 8) {
      count -= 8;
      out.push_back(uint8_t(bits >> count));
    }
  }
  return out;
}

}  // namespace

Result<GltfFile> read_gltf_file(const std::string& file) {
  GltfFile out;
  out.name = file;
  out.folder = std::filesystem::path(file).parent_path();
  auto bytes = read_bytes(file, file);
  if (!bytes) return fail(bytes.error());
  out.glb = bytes->size() >= 4 && read_u32(*bytes, 0) == kGlbMagic;
  if (out.glb) {
    if (Status ok = parse_glb(*bytes, out); !ok) return fail(ok.error());
  } else {
    try {
      out.doc = GltfJson::parse(bytes->begin(), bytes->end());
    } catch (const std::exception& e) {
      return fail(file, "JSON", std::string("not a glTF file (neither GLB nor JSON): ") + e.what());
    }
  }
  if (!out.doc.is_object() || !out.doc.contains("asset"))
    return fail(file, "(root)", "not a glTF document (no \"asset\")");
  return out;
}

Result<std::string> read_text_file(const std::string& file) {
  auto bytes = read_bytes(file, file);
  if (!bytes) return fail(bytes.error());
  return std::string(bytes->begin(), bytes->end());
}

Result<std::vector<uint8_t>> buffer_bytes(const GltfFile& file, int index) {
  const std::string where = "/buffers/" + std::to_string(index);
  const GltfJson* buffers = file.doc.contains("buffers") ? &file.doc["buffers"] : nullptr;
  if (!buffers || !buffers->is_array() || index < 0 || size_t(index) >= buffers->size())
    return fail(file.name, where, "no such buffer");
  const GltfJson& buffer = (*buffers)[size_t(index)];
  if (!buffer.is_object()) return fail(file.name, where, "expected an object");
  if (!buffer.contains("uri")) {
    if (file.glb && index == 0 && file.has_bin) return file.bin;
    return fail(file.name, where, "has no uri and is not a GLB's BIN chunk");
  }
  if (!buffer["uri"].is_string()) return fail(file.name, where + "/uri", "expected a string");
  const std::string uri = buffer["uri"].get<std::string>();
  if (uri.rfind("data:", 0) == 0) {
    const size_t comma = uri.find(";base64,");
    auto decoded = comma == std::string::npos ? std::nullopt : base64_decode(std::string_view(uri).substr(comma + 8));
    if (!decoded) return fail(file.name, where + "/uri", "a data: URI that is not base64");
    return *decoded;
  }
  // A relative reference; percent-escapes for the common case of spaces.
  std::string path;
  for (size_t i = 0; i < uri.size(); ++i) {
    unsigned value = 0;
    if (uri[i] == '%' && i + 2 < uri.size() &&
        std::from_chars(uri.data() + i + 1, uri.data() + i + 3, value, 16).ptr == uri.data() + i + 3) {
      path += char(value);
      i += 2;
    } else {
      path += uri[i];
    }
  }
  return read_bytes(file.folder / path, file.name + ": " + where.substr(1) + " " + quoted(uri));
}

std::vector<uint8_t> glb_bytes(const GltfJson& doc, const std::vector<uint8_t>& bin) {
  std::string json = doc.dump();
  while (json.size() % 4) json += ' ';
  std::vector<uint8_t> padded = bin;
  while (padded.size() % 4) padded.push_back(0);
  std::vector<uint8_t> out;
  const size_t total = 12 + 8 + json.size() + (padded.empty() ? 0 : 8 + padded.size());
  put_u32(out, kGlbMagic);
  put_u32(out, 2);
  put_u32(out, uint32_t(total));
  put_u32(out, uint32_t(json.size()));
  put_u32(out, kJsonChunk);
  out.insert(out.end(), json.begin(), json.end());
  if (!padded.empty()) {
    put_u32(out, uint32_t(padded.size()));
    put_u32(out, kBinChunk);
    out.insert(out.end(), padded.begin(), padded.end());
  }
  return out;
}

}  // namespace flythrough
