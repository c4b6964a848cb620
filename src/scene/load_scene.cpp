#include "scene/load_scene.h"

#include "scene/convert.h"
#include "scene/glb.h"
#include "scene/json_scan.h"
#include "scene/load_context.h"
#include "scene/tinygltf_config.h"
#include "scene/uri.h"

#include <nlohmann/json.hpp>
#include <stb/stb_image.h>

#include <atomic>
#include <chrono>
#include <fstream>
#include <limits>
#include <map>
#include <new>
#include <thread>

namespace flythrough {
namespace {

using detail::indexed;
using detail::LoadContext;

// Files read ahead of tinygltf, handed to it through its file-system callbacks so that it never
// touches the disk itself. Keyed by the name tinygltf will ask for: the URI as its own decoder
// (dlib::urldecode) turns it into a path, joined to an empty base folder.
struct ServedFiles {
  struct Entry {
    std::vector<unsigned char> bytes;
    int uses = 0;  // readers still to come: the last one takes the bytes without a copy
  };
  std::map<std::string, Entry> files;
};

// tinygltf's URI decoding, reproduced so that our keys match the names it asks for ('+' becomes a
// space there; an invalid escape becomes a zero nibble).
std::string tinygltf_decoded(const std::string& s) {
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

bool fs_exists(const std::string& name, void* user) {
  return static_cast<ServedFiles*>(user)->files.count(name) != 0;
}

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

// An image tinygltf handed over, waiting to be decoded (in parallel, after parsing).
struct PendingImage {
  int index = 0;
  std::vector<unsigned char> encoded;
  std::vector<unsigned char> rgba;  // filled by decode_pending
  int width = 0, height = 0;
  std::string failure;              // why stb_image could not decode it
};

struct ImageDecoding {
  LoadContext* ctx = nullptr;
  std::vector<bool>* warned = nullptr;
  bool decode = true;
  std::vector<PendingImage> pending;
};

std::string image_label(const tinygltf::Image& image, const std::string& where) {
  return "'" + (!image.name.empty() ? image.name : !image.uri.empty() && image.uri.rfind("data:", 0) != 0 ? image.uri : where) + "'";
}

// tinygltf's image hook: reads the header, charges the decoded size to the budget and queues the
// encoded bytes. An undecodable image is a warning (the converter substitutes the fallback); only
// exceeding the memory budget fails the load.
bool queue_image(tinygltf::Image* image, const int index, std::string* err, std::string*, int, int,
                 const unsigned char* bytes, int size, void* user) {
  ImageDecoding& d = *static_cast<ImageDecoding*>(user);
  const bool known = index >= 0 && static_cast<std::size_t>(index) < d.warned->size();
  if (!d.decode) {
    if (known) (*d.warned)[static_cast<std::size_t>(index)] = true;  // skipped on request: no warning
    return true;
  }
  const std::string where = indexed("images", static_cast<std::size_t>(std::max(index, 0)));
  auto undecodable = [&](const char* why) {
    d.ctx->warn(where, image_label(*image, where) + " cannot be decoded (" + std::string(why ? why : "unknown format") +
                           "); using the fallback checker");
    if (known) (*d.warned)[static_cast<std::size_t>(index)] = true;
    return true;
  };
  int w = 0, h = 0, comp = 0;
  if (bytes == nullptr || size <= 0 || !stbi_info_from_memory(bytes, size, &w, &h, &comp)) {
    return undecodable(stbi_failure_reason());
  }
  if (w <= 0 || h <= 0) return undecodable("zero size");
  const std::uint64_t pixels = std::uint64_t(w) * std::uint64_t(h);
  if (pixels > std::numeric_limits<std::size_t>::max() / 8) return undecodable("absurd size");
  if (!d.ctx->charge(static_cast<std::size_t>(pixels) * 4, where,
                     "decoded image " + std::to_string(w) + "x" + std::to_string(h))) {
    if (err) *err += d.ctx->error->what;
    return false;
  }
  PendingImage p;
  p.index = index;
  p.encoded.assign(bytes, bytes + size);
  d.pending.push_back(std::move(p));
  return true;
}

// Decodes the queued images on up to `threads` threads (stb_image keeps no shared state we use).
void decode_pending(std::vector<PendingImage>& pending, unsigned threads) {
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    stbi_set_flip_vertically_on_load_thread(0);  // rows top to bottom, whatever others set globally
    for (std::size_t i = next++; i < pending.size(); i = next++) {
      PendingImage& p = pending[i];
      int comp = 0;
      stbi_uc* px = stbi_load_from_memory(p.encoded.data(), static_cast<int>(p.encoded.size()), &p.width,
                                          &p.height, &comp, 4);
      if (px == nullptr) {
        const char* why = stbi_failure_reason();
        p.failure = why ? why : "unknown error";
        continue;
      }
      p.rgba.assign(px, px + std::size_t(p.width) * std::size_t(p.height) * 4);
      stbi_image_free(px);
      std::vector<unsigned char>().swap(p.encoded);
    }
  };
  const unsigned n = std::max(1u, std::min<unsigned>(threads, static_cast<unsigned>(pending.size())));
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < n; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
}

// The data: prefixes tinygltf decodes; any other data: URI would be mistaken for a file name.
bool tinygltf_data_uri(const std::string& uri) {
  static const char* const prefixes[] = {
      "data:application/octet-stream;base64,", "data:image/jpeg;base64,", "data:image/png;base64,",
      "data:image/bmp;base64,",                "data:image/gif;base64,",  "data:text/plain;base64,",
      "data:application/gltf-buffer;base64,",
  };
  for (const char* p : prefixes)
    if (uri.rfind(p, 0) == 0) return true;
  return false;
}

// Bytes a base64 data URI decodes to (ignoring '=' padding), as tinygltf's decoder counts them.
std::size_t data_uri_decoded_size(const std::string& uri) {
  const std::size_t comma = uri.find(',');
  if (comma == std::string::npos) return 0;
  std::size_t chars = uri.size() - comma - 1;
  for (std::size_t k = 0; k < 2 && chars > 0 && uri[comma + chars] == '='; ++k) --chars;
  return chars / 4 * 3 + (chars % 4 == 0 ? 0 : chars % 4 - 1);
}

std::string shortened(const std::string& s) {
  constexpr std::size_t kShown = 80;  // data URIs can be megabytes long
  return s.size() <= kShown ? s : s.substr(0, kShown) + "...";
}

// Reads `path` whole, or only its first `limit` bytes when given; size-checked before allocating.
bool read_file(LoadContext& ctx, const std::filesystem::path& path, const std::string& where,
               const std::string& purpose, std::optional<std::size_t> limit,
               std::vector<unsigned char>& out) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status)) {
    return ctx.fail(where, "cannot open '" + path.string() + "': " +
                               (ec ? ec.message() : std::string("no such file")));
  }
  if (!std::filesystem::is_regular_file(status)) {
    return ctx.fail(where, "'" + path.string() + "' is not a regular file");
  }
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) return ctx.fail(where, "cannot read the size of '" + path.string() + "': " + ec.message());
  if (limit && size < *limit) {
    return ctx.fail(where, "'" + path.string() + "' has " + std::to_string(size) + " bytes but byteLength is " +
                               std::to_string(*limit) + " (truncated file?)");
  }
  const std::uintmax_t wanted = limit ? *limit : size;
  if (wanted > std::numeric_limits<std::size_t>::max()) return ctx.fail(where, "file too large");
  if (!ctx.charge(static_cast<std::size_t>(wanted), where, purpose)) return false;
  std::ifstream in(path, std::ios::binary);
  if (!in) return ctx.fail(where, "cannot open '" + path.string() + "'");
  out.resize(static_cast<std::size_t>(wanted));
  in.read(reinterpret_cast<char*>(out.data()), static_cast<std::streamsize>(wanted));
  if (static_cast<std::uintmax_t>(in.gcount()) != wanted) {
    return ctx.fail(where, "could only read " + std::to_string(in.gcount()) + " of " + std::to_string(wanted) +
                               " bytes from '" + path.string() + "'");
  }
  return true;
}

void serve(ServedFiles& served, const std::string& uri, std::vector<unsigned char> bytes) {
  ServedFiles::Entry& e = served.files[tinygltf_decoded(uri)];
  if (e.uses == 0) e.bytes = std::move(bytes);
  ++e.uses;
}

// Checks buffers, buffer views and images as declared in the JSON, before tinygltf allocates or
// reads anything, and reads the external files the policy allows.
bool prepare(LoadContext& ctx, const detail::JsonScan& scan, bool binary, std::size_t bin_size,
             const std::filesystem::path& base_dir, ServedFiles& served, std::vector<bool>& image_warned) {
  const SceneLoadOptions& opt = ctx.options;
  for (std::size_t i = 0; i < scan.buffers.size(); ++i) {
    const detail::ScannedBuffer& b = scan.buffers[i];
    const std::string where = indexed("buffers", i);
    if (!b.byte_length.present) return ctx.fail(where, "byteLength is missing");
    if (!b.byte_length.valid || b.byte_length.value == 0) {
      return ctx.fail(where, "byteLength must be a positive integer");
    }
    if (b.byte_length.value > opt.max_bytes) {
      return ctx.fail(where, "byteLength " + std::to_string(b.byte_length.value) + " exceeds the " +
                                 std::to_string(opt.max_bytes) + "-byte load limit");
    }
    const std::size_t length = static_cast<std::size_t>(b.byte_length.value);
    if (!b.uri) {
      if (binary && i == 0) {
        if (length > bin_size) {
          return ctx.fail(where, "byteLength " + std::to_string(length) + " exceeds the GLB BIN chunk (" +
                                     std::to_string(bin_size) + " bytes)");
        }
        if (!ctx.charge(length, where, "buffer")) return false;
        continue;
      }
      return ctx.fail(where, "has no uri (only the first buffer of a .glb may use the BIN chunk)");
    }
    const std::string& uri = *b.uri;
    if (is_data_uri(uri)) {
      if (!tinygltf_data_uri(uri)) {
        return ctx.fail(where, "data URI '" + shortened(uri) + "' is not base64 application/octet-stream or gltf-buffer");
      }
      const std::size_t decoded = data_uri_decoded_size(uri);
      if (decoded > opt.max_data_uri_bytes) {
        return ctx.fail(where, "data URI decodes to " + std::to_string(decoded) + " bytes, over the " +
                                   std::to_string(opt.max_data_uri_bytes) + "-byte data URI limit");
      }
      if (decoded != length) {
        return ctx.fail(where, "data URI decodes to " + std::to_string(decoded) + " bytes but byteLength is " +
                                   std::to_string(length));
      }
      if (!ctx.charge(length, where, "buffer")) return false;
      continue;
    }
    const UriResolution r = resolve_file_uri(uri, base_dir, opt.allow_outside_uris);
    if (!r.path) return ctx.fail(where, r.error);
    std::vector<unsigned char> bytes;
    if (!read_file(ctx, *r.path, where, "buffer", length, bytes)) return false;
    serve(served, uri, std::move(bytes));
  }

  for (std::size_t i = 0; i < scan.views.size(); ++i) {
    const detail::ScannedView& v = scan.views[i];
    const std::string where = indexed("bufferViews", i);
    if (!v.buffer.present || !v.buffer.valid) return ctx.fail(where, "buffer must be a non-negative integer");
    if (v.buffer.value >= scan.buffers.size()) {
      return ctx.fail(where, "buffer " + std::to_string(v.buffer.value) + " does not exist (" +
                                 std::to_string(scan.buffers.size()) + " buffers)");
    }
    if (!v.byte_length.present || !v.byte_length.valid || v.byte_length.value == 0) {
      return ctx.fail(where, "byteLength must be a positive integer");
    }
    if (v.byte_offset.present && !v.byte_offset.valid) return ctx.fail(where, "byteOffset must be a non-negative integer");
    const std::uint64_t buffer_length = scan.buffers[v.buffer.value].byte_length.value;
    const std::uint64_t offset = v.byte_offset.value, length = v.byte_length.value;
    if (offset > buffer_length || length > buffer_length - offset) {
      return ctx.fail(where, "byteOffset " + std::to_string(offset) + " + byteLength " + std::to_string(length) +
                                 " is past the end of buffers[" + std::to_string(v.buffer.value) + "] (" +
                                 std::to_string(buffer_length) + " bytes)");
    }
  }

  image_warned.assign(scan.images.size(), false);
  for (std::size_t i = 0; i < scan.images.size(); ++i) {
    const detail::ScannedImage& im = scan.images[i];
    const std::string where = indexed("images", i);
    if (im.buffer_view.present) {
      if (!im.buffer_view.valid || im.buffer_view.value >= scan.views.size()) {
        return ctx.fail(where, "bufferView " + std::to_string(im.buffer_view.value) + " does not exist (" +
                                   std::to_string(scan.views.size()) + " buffer views)");
      }
      continue;
    }
    if (!im.uri) continue;  // tinygltf reports an image with neither uri nor bufferView
    const std::string& uri = *im.uri;
    if (is_data_uri(uri)) {
      const std::size_t decoded = data_uri_decoded_size(uri);
      if (decoded > opt.max_data_uri_bytes) {
        return ctx.fail(where, "data URI decodes to " + std::to_string(decoded) + " bytes, over the " +
                                   std::to_string(opt.max_data_uri_bytes) + "-byte data URI limit");
      }
      if (!tinygltf_data_uri(uri)) {
        ctx.warn(where, "data URI '" + shortened(uri) + "' is not a supported image type; using the fallback checker");
        image_warned[i] = true;
      }
      continue;
    }
    const UriResolution r = resolve_file_uri(uri, base_dir, opt.allow_outside_uris);
    if (!r.path) return ctx.fail(where, r.error);
    if (!opt.load_images) {
      image_warned[i] = true;
      continue;
    }
    std::error_code ec;
    if (!std::filesystem::is_regular_file(*r.path, ec)) {
      ctx.warn(where, "image file '" + r.path->string() + "' not found; using the fallback checker");
      image_warned[i] = true;
      continue;
    }
    std::vector<unsigned char> bytes;
    if (!read_file(ctx, *r.path, where, "image file", std::nullopt, bytes)) return false;
    serve(served, uri, std::move(bytes));
  }
  return true;
}

// The JSON with "indices" removed from every primitive that has KHR_draco_mesh_compression. The
// JSON already passed the scan, so parsing cannot fail here.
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

// First line of tinygltf's error text, which may hold several.
std::string first_line(const std::string& text) {
  std::size_t start = text.find_first_not_of(" \n\r\t");
  if (start == std::string::npos) return "tinygltf could not parse the file";
  const std::size_t end = text.find_first_of("\n\r", start);
  return text.substr(start, end == std::string::npos ? std::string::npos : end - start);
}

void forward_tinygltf_warnings(LoadContext& ctx, const std::string& text) {
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    const std::string line = text.substr(pos, end - pos);
    pos = end + 1;
    // Missing images were reported by prepare() already, with the resolved path.
    if (line.empty() || line.rfind("File not found", 0) == 0 || line.find("for image[") != std::string::npos) continue;
    ctx.warn("glTF", line);
  }
}

void load_bytes(LoadContext& ctx, std::span<const std::uint8_t> bytes, const std::filesystem::path& base_dir,
                Scene& scene) {
  const bool binary = is_glb(bytes);
  std::span<const std::uint8_t> json = bytes;
  GlbLayout glb;
  if (binary) {
    glb = parse_glb(bytes);
    if (!glb.error.empty()) {
      ctx.fail("", glb.error);
      return;
    }
    if (!glb.warning.empty()) ctx.warn("GLB", glb.warning);
    json = glb.json;
  }
  if (json.size() > std::numeric_limits<unsigned int>::max()) {
    ctx.fail("", "JSON is larger than 4 GiB");
    return;
  }
  const detail::JsonScan scan = detail::scan_gltf_json(json, ctx.options.max_json_depth);
  if (!scan.error.empty()) {
    ctx.fail("JSON", scan.error);
    return;
  }
  // tinygltf holds the whole document as a DOM while it converts it: about 128 bytes per JSON value
  // (a 16-byte nlohmann node plus its share of object-member map nodes and key strings), counted so
  // that a file of millions of tiny values cannot exhaust memory under the limit.
  constexpr std::size_t kDomBytesPerValue = 128;
  if (!ctx.charge(scan.values * kDomBytesPerValue, "JSON", "the parsed document (" + std::to_string(scan.values) + " values)")) {
    return;
  }
  ServedFiles served;
  std::vector<bool> image_warned;
  if (!prepare(ctx, scan, binary, glb.bin.size(), base_dir, served, image_warned)) return;
  // tinygltf (built without its own Draco support) insists that indices accessors have buffer
  // views, which Draco-compressed primitives lack; their indices come from the Draco data anyway.
  std::string rewritten;
  if (scan.mentions_draco) {
    rewritten = without_draco_indices(json);
    json = std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(rewritten.data()), rewritten.size());
  }

  tinygltf::TinyGLTF loader;
  ImageDecoding decoding{&ctx, &image_warned, ctx.options.load_images, {}};
  loader.SetImageLoader(&queue_image, &decoding);
  loader.SetFsCallbacks(tinygltf::FsCallbacks{&fs_exists, &fs_expand, &fs_read, &fs_write, &served});
  tinygltf::Model model;
  std::string err, warn;
  bool ok = false;
  if (binary) {
    // tinygltf expects exactly header, JSON, BIN, each 4-byte aligned; rebuild anything else.
    const std::size_t exact = 20 + glb.json.size() + (glb.bin.empty() ? 0 : 8 + glb.bin.size());
    const bool as_is = rewritten.empty() && glb.length == exact && glb.json.size() % 4 == 0 && glb.bin.size() % 4 == 0;
    std::vector<std::uint8_t> rebuilt;
    if (!as_is) rebuilt = write_glb(std::string_view(reinterpret_cast<const char*>(json.data()), json.size()), glb.bin);
    const std::span<const std::uint8_t> input = as_is ? bytes.first(glb.length) : std::span<const std::uint8_t>(rebuilt);
    ok = loader.LoadBinaryFromMemory(&model, &err, &warn, input.data(), static_cast<unsigned int>(input.size()), "");
  } else {
    ok = loader.LoadASCIIFromString(&model, &err, &warn, reinterpret_cast<const char*>(json.data()),
                                    static_cast<unsigned int>(json.size()), "");
  }
  if (ctx.error) return;  // our own callbacks failed first (memory limit)
  forward_tinygltf_warnings(ctx, warn);
  if (!ok) {
    ctx.fail("", "glTF: " + first_line(err));
    return;
  }
  const unsigned threads = ctx.options.image_threads > 0 ? static_cast<unsigned>(ctx.options.image_threads)
                                                         : std::max(1u, std::thread::hardware_concurrency());
  decode_pending(decoding.pending, threads);
  for (PendingImage& p : decoding.pending) {
    tinygltf::Image& image = model.images[static_cast<std::size_t>(p.index)];
    const std::string where = indexed("images", static_cast<std::size_t>(p.index));
    if (!p.failure.empty()) {
      ctx.warn(where, image_label(image, where) + " cannot be decoded (" + p.failure + "); using the fallback checker");
      image_warned[static_cast<std::size_t>(p.index)] = true;
      continue;
    }
    image.image = std::move(p.rgba);
    image.width = p.width;
    image.height = p.height;
    image.component = 4;
    image.bits = 8;
    image.pixel_type = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
  }
  decoding.pending.clear();
  detail::convert_model(ctx, model, image_warned, scene);
}

// Runs `body` so that no exception leaves the API, and packages the result.
template <typename Body>
SceneLoadResult guarded(LoadContext& ctx, Body&& body) {
  const auto start = std::chrono::steady_clock::now();
  Scene scene;
  scene.source = ctx.file;
  try {
    body(scene);
  } catch (const std::bad_alloc&) {
    ctx.fail("", "out of memory while loading");
  } catch (const std::exception& e) {
    ctx.fail("", std::string("internal error: ") + e.what());
  } catch (...) {
    ctx.fail("", "internal error");
  }
  SceneLoadResult result;
  result.warnings = std::move(ctx.warnings);
  if (ctx.error) {
    result.error = std::move(ctx.error);
  } else {
    scene.stats.load_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    result.scene = std::move(scene);
  }
  return result;
}

}  // namespace

SceneLoadResult load_scene(const std::filesystem::path& path, const SceneLoadOptions& options) {
  LoadContext ctx(options, path.string());
  return guarded(ctx, [&](Scene& scene) {
    std::vector<unsigned char> bytes;
    if (!read_file(ctx, path, "", "scene file", std::nullopt, bytes)) return;
    std::filesystem::path base = path.parent_path();
    if (base.empty()) base = ".";
    load_bytes(ctx, bytes, base, scene);
  });
}

SceneLoadResult load_scene_from_memory(std::span<const std::uint8_t> bytes, const std::filesystem::path& base_dir,
                                       const std::string& name, const SceneLoadOptions& options) {
  LoadContext ctx(options, name);
  return guarded(ctx, [&](Scene& scene) {
    if (!ctx.charge(bytes.size(), "", "scene data")) return;
    load_bytes(ctx, bytes, base_dir, scene);
  });
}

}  // namespace flythrough
