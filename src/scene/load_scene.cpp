#include "scene/load_scene.h"

#include "scene/detail/convert.h"
#include "scene/detail/glb.h"
#include "scene/detail/gpu_footprint.h"
#include "scene/detail/image_decoding.h"
#include "scene/detail/json_scan.h"
#include "scene/detail/load_context.h"
#include "scene/detail/prepare.h"
#include "scene/detail/tinygltf_config.h"
#include "scene/detail/tinygltf_shims.h"

#include <chrono>
#include <iterator>
#include <limits>
#include <new>

namespace flythrough {
namespace {

using detail::LoadContext;

// The JSON of `bytes` (a .gltf, or the JSON chunk of a .glb, whose layout goes to `glb`), scanned
// into `scan` and charged to the budget. An error when it is unusable.
Status scan_json(LoadContext& ctx, std::span<const std::uint8_t> bytes, bool binary, GlbLayout& glb,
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
  // tinygltf holds the whole document as a DOM while it converts it (base/json_limits.h: 128 bytes
  // per value), counted so that a file of millions of tiny values cannot exhaust memory under the
  // limit. Values inside extras and extensions are copied once more into tinygltf::Value trees (152
  // bytes each, plus a map node for an object member): measured 203 bytes per array element and 336
  // per object member in all (docs/robustness.md, "What a JSON value costs"), so they count 256 bytes
  // more. Strings longer than the small-string buffer are copied into the DOM and into tinygltf's
  // fields: twice the text.
  constexpr std::size_t kTreeBytesPerFreeValue = 256, kStringCopies = 2;
  const std::size_t parsed =
      scan.values * kJsonDomBytesPerValue + scan.free_values * kTreeBytesPerFreeValue + kStringCopies * json.size();
  return ctx.charge(parsed, "JSON", "the parsed document (" + std::to_string(scan.values) + " values)");
}

// Runs tinygltf over `json` (the whole .gltf, or the JSON of `glb` with its BIN chunk), reading files
// only from `served` and handing images to `decoding`.
Status run_tinygltf(LoadContext& ctx, std::span<const std::uint8_t> bytes, bool binary, const GlbLayout& glb,
                    std::span<const std::uint8_t> json, bool json_rewritten, detail::ServedFiles& served,
                    detail::ImageDecoding& decoding, tinygltf::Model& model) {
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(&detail::queue_image, &decoding);
  loader.SetFsCallbacks(detail::served_file_callbacks(served));
  std::string err, warn;
  bool ok = false;
  if (binary) {
    const std::vector<std::uint8_t> rebuilt = detail::glb_for_tinygltf(glb, json, json_rewritten);
    const std::span<const std::uint8_t> input =
        rebuilt.empty() ? bytes.first(glb.length) : std::span<const std::uint8_t>(rebuilt);
    ok = loader.LoadBinaryFromMemory(&model, &err, &warn, input.data(), static_cast<unsigned int>(input.size()), "");
  } else {
    ok = loader.LoadASCIIFromString(&model, &err, &warn, reinterpret_cast<const char*>(json.data()),
                                    static_cast<unsigned int>(json.size()), "");
  }
  if (decoding.error) return fail(*decoding.error);  // our own callback failed first (memory limit)
  for (const std::string& line : detail::tinygltf_warnings_to_keep(warn)) ctx.warn("glTF", line);
  if (!ok) return ctx.fail("", "glTF: " + detail::tinygltf_first_error_line(err));
  return {};
}

Status load_bytes(LoadContext& ctx, std::span<const std::uint8_t> bytes, const std::filesystem::path& base_dir,
                  Scene& scene) {
  const bool binary = is_glb(bytes);
  GlbLayout glb;
  std::span<const std::uint8_t> json;
  detail::JsonScan scan;
  if (Status s = scan_json(ctx, bytes, binary, glb, json, scan); !s) return s;
  detail::ServedFiles served;
  std::vector<bool> image_warned;
  if (Status s = detail::prepare(ctx, scan, binary, glb.bin.size(), base_dir, served, image_warned); !s) return s;
  std::string rewritten;
  if (scan.mentions_draco) {
    rewritten = detail::without_draco_indices(json);
    json = std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(rewritten.data()), rewritten.size());
  }
  detail::ImageDecoding decoding{&ctx, &image_warned, ctx.options.load_images, {}, {}};
  tinygltf::Model model;
  if (Status s = run_tinygltf(ctx, bytes, binary, glb, json, scan.mentions_draco, served, decoding, model); !s) {
    return s;
  }
  detail::decode_images(ctx, decoding, model, image_warned);
  if (Status s = detail::convert_model(ctx, model, image_warned, scene); !s) return s;
  return detail::charge_gpu_upload(ctx, scene);
}

// Runs `body` so that no exception leaves the API, and hands the warnings so far (up to an error
// too) to `warnings`.
template <typename Body>
Result<Scene> guarded(LoadContext& ctx, std::vector<Warning>* warnings, Body&& body) {
  const auto start = std::chrono::steady_clock::now();
  Scene scene;
  scene.source = ctx.file;
  Status status;
  try {
    status = body(scene);
  } catch (const std::bad_alloc&) {
    status = ctx.fail("", "out of memory while loading");
  } catch (const std::exception& e) {
    status = ctx.fail("", std::string("internal error: ") + e.what());
  } catch (...) {
    status = ctx.fail("", "internal error");
  }
  if (warnings != nullptr) {
    warnings->insert(warnings->end(), std::make_move_iterator(ctx.warnings.begin()),
                     std::make_move_iterator(ctx.warnings.end()));
  }
  if (!status) return fail(std::move(status.error()));
  scene.stats.load_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return scene;
}

}  // namespace

Result<Scene> load_scene(const std::filesystem::path& path, const SceneLoadOptions& options,
                         std::vector<Warning>* warnings) {
  LoadContext ctx(options, path.string());
  return guarded(ctx, warnings, [&](Scene& scene) -> Status {
    const Result<std::vector<unsigned char>> bytes = detail::read_file(ctx, path, "", "scene file", std::nullopt);
    if (!bytes) return fail(bytes.error());
    std::filesystem::path base = path.parent_path();
    if (base.empty()) base = ".";
    return load_bytes(ctx, *bytes, base, scene);
  });
}

Result<Scene> load_scene_from_memory(std::span<const std::uint8_t> bytes, const std::filesystem::path& base_dir,
                                     const std::string& name, const SceneLoadOptions& options,
                                     std::vector<Warning>* warnings) {
  LoadContext ctx(options, name);
  return guarded(ctx, warnings, [&](Scene& scene) -> Status {
    if (Status s = ctx.charge(bytes.size(), "", "scene data"); !s) return s;
    return load_bytes(ctx, bytes, base_dir, scene);
  });
}

}  // namespace flythrough
