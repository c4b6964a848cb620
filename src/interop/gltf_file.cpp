#include "interop/gltf_file.h"

#include "base/file_uri.h"
#include "base/json_limits.h"
#include "base/read_failure.h"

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

uint32_t read_u32(std::span<const uint8_t> bytes, size_t at) {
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

Status parse_glb(std::span<const uint8_t> bytes, GltfFile& out) {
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
        out.doc = parse_json_limited(std::string_view(reinterpret_cast<const char*>(bytes.data() + at + 8), chunk),
                                     bytes.size());
      } catch (const read_detail::Failure& e) {
        return fail(out.name, e.where, e.what);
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

// Counts a document's nesting and values without building it (nlohmann SAX), the scene loader's
// pre-pass (scene/detail/json_scan) in small: it stops at the first limit it passes.
struct JsonShape : nlohmann::json_sax<GltfJson> {
  explicit JsonShape(std::size_t most_values) : most(most_values) {}
  std::size_t most, values = 0;
  int depth = 0;
  std::string refusal;  // "depth" or "values" when a limit stopped the count; a number overflow's text

  bool value() {
    if (++values <= most) return true;
    refusal = "values";
    return false;
  }
  bool open() {
    if (depth >= kGltfMaxJsonDepth) {
      refusal = "depth";
      return false;
    }
    ++depth;
    return value();
  }
  bool close() {
    --depth;
    return true;
  }
  bool null() override { return value(); }
  bool boolean(bool) override { return value(); }
  bool number_integer(number_integer_t) override { return value(); }
  bool number_unsigned(number_unsigned_t) override { return value(); }
  bool number_float(number_float_t, const string_t&) override { return value(); }
  bool string(string_t&) override { return value(); }
  bool binary(binary_t&) override { return value(); }
  bool start_object(std::size_t) override { return open(); }
  bool key(string_t&) override { return true; }
  bool end_object() override { return close(); }
  bool start_array(std::size_t) override { return open(); }
  bool end_array() override { return close(); }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception& e) override {
    // A number past double's range (1e400) is no syntax error to nlohmann's DOM parser, which throws
    // out_of_range: it is refused here in our words (its text without the exception's id).
    if (e.id == 406) {
      const std::string_view what = e.what();
      refusal = std::string(what.substr(std::min(what.size(), what.find("] ") + 2)));
    }
    return false;
  }
};

}  // namespace

GltfJson parse_json_limited(std::string_view text, std::size_t file_bytes) {
  JsonShape shape(std::min(kMaxGltfFileBytes, kMaxGltfFileBytes - std::min(kMaxGltfFileBytes, file_bytes)) /
                  kJsonDomBytesPerValue);
  // A syntax error stops the count too; the DOM parse below reports it in nlohmann's words.
  if (!GltfJson::sax_parse(text, &shape) && !shape.refusal.empty()) {
    if (shape.refusal == "depth") read_detail::fail_at("JSON", json_too_deep(kGltfMaxJsonDepth));
    if (shape.refusal != "values") read_detail::fail_at("JSON", one_line(shape.refusal));
    read_detail::fail_at("JSON", "the parsed document (over " + std::to_string(shape.most) +
                                     " values) needs more than " + std::to_string(shape.most * kJsonDomBytesPerValue) +
                                     " bytes, which exceeds the " + std::to_string(kMaxGltfFileBytes) +
                                     "-byte load limit (" + std::to_string(file_bytes) + " already used)");
  }
  return GltfJson::parse(text);
}

Result<GltfFile> parse_gltf_file(std::span<const uint8_t> bytes, const std::string& name,
                                 const std::filesystem::path& folder) {
  GltfFile out;
  out.name = name;
  out.folder = folder;
  out.glb = bytes.size() >= 4 && read_u32(bytes, 0) == kGlbMagic;
  if (out.glb) {
    if (Status ok = parse_glb(bytes, out); !ok) return fail(ok.error());
  } else {
    try {
      out.doc =
          parse_json_limited(std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()), bytes.size());
    } catch (const read_detail::Failure& e) {
      return fail(name, e.where, e.what);
    } catch (const std::exception& e) {
      return fail(name, "JSON", std::string("not a glTF file (neither GLB nor JSON): ") + e.what());
    }
  }
  if (!out.doc.is_object() || !out.doc.contains("asset"))
    return fail(name, "(root)", "not a glTF document (no \"asset\")");
  return out;
}

Result<GltfFile> read_gltf_file(const std::string& file) {
  auto bytes = read_bytes(file, file);
  if (!bytes) return fail(bytes.error());
  const std::filesystem::path folder = std::filesystem::path(file).parent_path();
  return parse_gltf_file(*bytes, file, folder.empty() ? std::filesystem::path(".") : folder);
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
  const std::string& uri = buffer["uri"].get_ref<const std::string&>();
  if (is_data_uri(uri)) {
    const size_t comma = uri.find(";base64,");
    auto decoded = comma == std::string::npos ? std::nullopt : base64_decode(std::string_view(uri).substr(comma + 8));
    if (!decoded) return fail(file.name, where + "/uri", "a data: URI that is not base64");
    return *decoded;
  }
  // The scene loader's rule (base/file_uri.h): inside the scene's folder, links too, regular files only;
  // no folder (a document held in memory): no external files.
  const std::filesystem::path& folder = file.folder;
  const Result<std::filesystem::path> path = resolve_file_uri(uri, folder, false);
  if (!path) return fail(file.name, where + "/uri", path.error().what);
  if (!file.allow_outside_links) {
    if (Status inside = check_inside_folder(*path, folder); !inside)
      return fail(file.name, where + "/uri", inside.error().what);
  }
  if (Status kind = check_regular_file(*path); !kind) return fail(file.name, where + "/uri", kind.error().what);
  auto bytes = read_bytes(*path, file.name);
  if (!bytes) return fail(file.name, where + "/uri", "'" + one_line(path->string()) + "': " + bytes.error().what);
  return bytes;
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
