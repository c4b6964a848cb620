#include "scene/load_scene.h"

#include "scene/detail/convert.h"
#include "scene/detail/glb.h"
#include "scene/detail/image_decoding.h"
#include "scene/detail/json_scan.h"
#include "scene/detail/load_context.h"
#include "scene/detail/prepare.h"
#include "scene/detail/tinygltf_config.h"
#include "scene/detail/tinygltf_shims.h"

#include <chrono>
#include <limits>
#include <new>

namespace flythrough {
namespace {

using detail::LoadContext;

// The JSON of `bytes` (a .gltf, or the JSON chunk of a .glb, whose layout goes to `glb`), scanned
// into `scan` and charged to the budget. False with ctx.error set when it is unusable.
bool scan_json(LoadContext& ctx, std::span<const std::uint8_t> bytes, bool binary, GlbLayout& glb,
               std::span<const std::uint8_t>& json, detail::JsonScan& scan) {
  json = bytes;
  if (binary) {
    Result<GlbLayout> layout = parse_glb(bytes);
    if (!layout) return ctx.fail("", layout.error().what);
    glb = *layout;
    if (!glb.warning.empty()) ctx.warn("GLB", glb.warning);
    json = glb.json;
  }
  if (json.size() > std::numeric_limits<unsigned int>::max()) return ctx.fail("", "JSON is larger than 4 GiB");
  Result<detail::JsonScan> scanned = detail::scan_gltf_json(json, ctx.options.max_json_depth);
  if (!scanned) return ctx.fail("JSON", scanned.error().what);
  scan = std::move(*scanned);
  // tinygltf holds the whole document as a DOM while it converts it: about 128 bytes per JSON value
  // (a 16-byte nlohmann node plus its share of object-member map nodes and key strings), counted so
  // that a file of millions of tiny values cannot exhaust memory under the limit.
  constexpr std::size_t kDomBytesPerValue = 128;
  return ctx.charge(scan.values * kDomBytesPerValue, "JSON",
                    "the parsed document (" + std::to_string(scan.values) + " values)");
}

// Runs tinygltf over `json` (the whole .gltf, or the JSON of `glb` with its BIN chunk), reading files
// only from `served` and handing images to `decoding`. False with ctx.error set on failure.
bool run_tinygltf(LoadContext& ctx, std::span<const std::uint8_t> bytes, bool binary, const GlbLayout& glb,
                  std::span<const std::uint8_t> json, bool json_rewritten, detail::ServedFiles& served,
                  detail::ImageDecoding& decoding, tinygltf::Model& model) {
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(&detail::queue_image, &decoding);
  loader.SetFsCallbacks(detail::served_file_callbacks(served));
  std::string err, warn;
  bool ok = false;
  if (binary) {
    const std::vector<std::uint8_t> rebuilt = detail::glb_for_tinygltf(glb, json, json_rewritten);
    const std::span<const std::uint8_t> input = rebuilt.empty() ? bytes.first(glb.length) : std::span<const std::uint8_t>(rebuilt);
    ok = loader.LoadBinaryFromMemory(&model, &err, &warn, input.data(), static_cast<unsigned int>(input.size()), "");
  } else {
    ok = loader.LoadASCIIFromString(&model, &err, &warn, reinterpret_cast<const char*>(json.data()),
                                    static_cast<unsigned int>(json.size()), "");
  }
  if (ctx.error) return false;  // our own callbacks failed first (memory limit)
  for (const std::string& line : detail::tinygltf_warnings_to_keep(warn)) ctx.warn("glTF", line);
  if (!ok) return ctx.fail("", "glTF: " + detail::tinygltf_first_error_line(err));
  return true;
}

template <typename T>
std::size_t bytes_of(const std::vector<T>& v) { return v.size() * sizeof(T); }

// The renderer copies every vertex array and image to the GPU (with llvmpipe, to more host memory),
// images with a mip chain of 1/3 more: counted now, before anything is uploaded.
bool charge_gpu_upload(LoadContext& ctx, const Scene& scene) {
  std::size_t vertices = 0, images = 0;
  for (const Primitive& p : scene.primitives) {
    vertices += bytes_of(p.positions) + bytes_of(p.normals) + bytes_of(p.tangents) + bytes_of(p.texcoords0) +
                bytes_of(p.texcoords1) + bytes_of(p.colors0) + bytes_of(p.indices);
  }
  for (const SceneImage& image : scene.images) images += bytes_of(image.rgba8) / 3 * 4;
  return ctx.charge(vertices, "", "the GPU copy of the meshes") && ctx.charge(images, "", "the GPU copy of the images");
}

void load_bytes(LoadContext& ctx, std::span<const std::uint8_t> bytes, const std::filesystem::path& base_dir,
                Scene& scene) {
  const bool binary = is_glb(bytes);
  GlbLayout glb;
  std::span<const std::uint8_t> json;
  detail::JsonScan scan;
  if (!scan_json(ctx, bytes, binary, glb, json, scan)) return;
  detail::ServedFiles served;
  std::vector<bool> image_warned;
  if (!detail::prepare(ctx, scan, binary, glb.bin.size(), base_dir, served, image_warned)) return;
  std::string rewritten;
  if (scan.mentions_draco) {
    rewritten = detail::without_draco_indices(json);
    json = std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(rewritten.data()), rewritten.size());
  }
  detail::ImageDecoding decoding{&ctx, &image_warned, ctx.options.load_images, {}};
  tinygltf::Model model;
  if (!run_tinygltf(ctx, bytes, binary, glb, json, scan.mentions_draco, served, decoding, model)) return;
  detail::decode_images(ctx, decoding, model, image_warned);
  if (detail::convert_model(ctx, model, image_warned, scene)) charge_gpu_upload(ctx, scene);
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
    result.scene = tl::unexpected<Error>(std::move(*ctx.error));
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
    if (!detail::read_file(ctx, path, "", "scene file", std::nullopt, bytes)) return;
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
