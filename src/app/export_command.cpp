// `flythrough export PATH.json --to gltf|nerfstudio|colmap|transforms|opencv -o FILE [--size WxH] [--fps F]
// [--with-scene SCENE]`: the camera move, one pose per frame of the render grid, in another tool's
// format (src/interop, docs/interop.md). Nothing is rendered.
#include "app/camera_options.h"
#include "app/cameras_json.h"
#include "app/command.h"
#include "app/exit_codes.h"
#include "app/input_kind.h"
#include "app/option_checks.h"
#include "app/path_loading.h"
#include "app/render_inputs.h"

#include "image/atomic_file.h"
#include "interop/camera_track.h"
#include "interop/gltf_camera.h"
#include "interop/gltf_file.h"
#include "interop/pose_formats.h"

#include <glm/geometric.hpp>

#include <array>
#include <filesystem>
#include <iostream>
#include <numeric>
#include <optional>

namespace flythrough {
namespace {

namespace fs = std::filesystem;

struct ExportOptions {
  std::string path_file, to, output, size = default_size_text(), with_scene;
  std::optional<double> fps;
  bool quiet = false;
};

// Poses per export: the baked track and the file's JSON document are held whole while it is built
// (about 3 KB a pose for transforms.json with its OpenCV cameras: 540 MB for 180,000 poses, measured:
// docs/robustness.md), so 10^6 poses (9 hours at 30 fps) stay near 3 GB; past that it refuses before baking.
constexpr int kMaxExportPoses = 1'000'000;

bool ends_with(const std::string& text, std::string_view suffix) {
  return text.size() >= suffix.size() && text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// Near plane of the exported camera: a thousandth of the move's extent (glTF needs one; no far plane).
double znear_for(const CameraTrack& track) {
  dvec3 lo = track.keys[0].position, hi = lo;
  for (const CameraKey& key : track.keys) {
    lo = glm::min(lo, key.position);
    hi = glm::max(hi, key.position);
  }
  const double extent = glm::length(hi - lo);
  return extent > 0 && std::isfinite(extent) ? extent * 1e-3 : 0.01;
}

// Relative buffer and image URIs of a .gltf scene, made relative to the folder it is written to.
void rebase_uris(GltfJson& doc, const fs::path& from, const fs::path& to) {
  const fs::path base = fs::absolute(to.empty() ? "." : to).lexically_normal();
  for (const char* array : {"buffers", "images"}) {
    if (!doc.contains(array) || !doc[array].is_array()) continue;
    for (GltfJson& item : doc[array]) {
      if (!item.is_object() || !item.contains("uri") || !item["uri"].is_string()) continue;
      const std::string uri = item["uri"].get<std::string>();
      if (uri.find(':') != std::string::npos || uri.empty() || uri[0] == '/') continue;  // data:, http:, absolute
      const fs::path target = (fs::absolute(from.empty() ? "." : from) / uri).lexically_normal();
      item["uri"] = target.lexically_relative(base).generic_string();
    }
  }
}

Result<std::vector<uint8_t>> gltf_bytes(const ExportOptions& o, const CameraTrack& track, double aspect) {
  const bool glb = ends_with(o.output, ".glb");
  GltfJson doc = new_gltf_document();
  std::vector<uint8_t> bin;
  int buffer = 0;
  if (!o.with_scene.empty()) {
    auto scene = read_gltf_file(o.with_scene);
    if (!scene) return fail(scene.error());
    if (scene->glb != glb)
      return fail(o.output, "-o",
                  std::string("a ") + (scene->glb ? ".glb" : ".gltf") + " scene is written as " +
                      (scene->glb ? ".glb" : ".gltf"));
    doc = std::move(scene->doc);
    const size_t buffers = doc.contains("buffers") && doc["buffers"].is_array() ? doc["buffers"].size() : 0;
    buffer = int(buffers);
    if (glb && scene->has_bin && buffers > 0 && !doc["buffers"][0].contains("uri")) {
      bin = std::move(scene->bin);  // the old BIN chunk, ours after it
      buffer = 0;
    } else if (!glb) {
      rebase_uris(doc, scene->folder, fs::path(o.output).parent_path());
    }
  }
  // Only a GLB's buffer 0 can be its BIN chunk; any other new buffer carries its bytes as a data: URI.
  const bool data_uri = !(glb && buffer == 0);
  append_camera_animation(doc, bin, buffer, track, {aspect, znear_for(track), "flythrough camera"});
  finish_buffer(doc, buffer, bin, data_uri);
  if (glb) return glb_bytes(doc, data_uri ? std::vector<uint8_t>{} : bin);
  const std::string text = doc.dump(2) + "\n";
  return std::vector<uint8_t>(text.begin(), text.end());
}

const std::array<const char*, 3> kColmapFiles{"cameras.txt", "images.txt", "points3D.txt"};

// The output rule (check_output_file) before anything is written: -o for a file, or COLMAP's folder
// (made here, as render makes OUTDIR) and the three files in it. A failure is bad input (exit 2).
Status check_export_output(const ExportOptions& o) {
  if (o.to != "colmap") return check_output_file(o.output);
  std::error_code ec;
  fs::create_directories(o.output, ec);
  if (ec || !fs::is_directory(o.output))
    return fail(o.output, "file", "cannot create the folder: " + (ec ? ec.message() : "not a directory"));
  for (const char* name : kColmapFiles)
    if (Status ok = check_output_file((fs::path(o.output) / name).string()); !ok) return ok;
  return {};
}

// The three files appear together or not at all (write_files_atomically).
Status write_colmap(const std::string& folder, const CameraTrack& track, ImageSize size) {
  const ColmapModel model = colmap_model(track, size.width, size.height);
  const std::array<const std::string*, 3> texts{&model.cameras, &model.images, &model.points3D};
  std::vector<FileContent> files;
  for (size_t i = 0; i < kColmapFiles.size(); ++i)
    files.push_back({(fs::path(folder) / kColmapFiles[i]).string(), *texts[i]});
  return write_files_atomically(files);
}

Status export_to(const ExportOptions& o, const CameraPath& path, double fps, ImageSize size, const CameraTrack& track) {
  const double aspect = double(size.width) / size.height;
  if (o.to == "gltf") {
    auto bytes = gltf_bytes(o, track, aspect);
    if (!bytes) return fail(bytes.error());
    return write_file_atomically(o.output, *bytes);
  }
  if (o.to == "nerfstudio")
    return write_file_atomically(o.output, nerfstudio_camera_path(path, track, size.width, size.height));
  if (o.to == "colmap") return write_colmap(o.output, track, size);
  const FrameSet frames = FrameSet::grid(static_cast<long long>(track.keys.size()));
  if (o.to == "opencv")
    return write_file_atomically(o.output,
                                 opencv_cameras_json(path, fps, size.width, size.height, frames, int(frames.size())));
  return write_file_atomically(o.output, cameras_json(path, fps, size.width, size.height, frames, int(frames.size())));
}

int run_export(const ExportOptions& o) {
  auto bad = [](const Error& error) {
    std::cerr << "flythrough: " << error.message() << "\n";
    return kExitBadInput;
  };
  if (Status kind = expect_input(o.path_file, probe_input(o.path_file), kExpectPath); !kind) return bad(kind.error());
  const std::optional<ImageSize> size = parse_size(o.size);
  if (!size) return bad({"", "--size", "expected WIDTHxHEIGHT with 1..16384 each, got " + quoted(o.size)});
  if (o.to == "gltf" && !ends_with(o.output, ".gltf") && !ends_with(o.output, ".glb"))
    return bad({o.output, "-o", "a glTF export is named .gltf or .glb"});
  if (!o.with_scene.empty() && o.to != "gltf") return bad({"", "--with-scene", "only with --to gltf"});
  auto path = load_camera_path(o.path_file);
  if (!path) return bad(path.error());
  const double fps = o.fps.value_or(path->fps());
  const Result<int> count = checked_frame_count(*path, fps, o.path_file);
  if (!count) return bad(count.error());
  if (*count > kMaxExportPoses)
    return bad({o.path_file, "frames",
                std::to_string(*count) + " poses at " + number_text(fps) + " fps; export holds every pose while it " +
                    "builds the file, at most " + std::to_string(kMaxExportPoses) + " (lower --fps)"});
  if (Status output = check_export_output(o); !output) return bad(output.error());
  const CameraTrack track = bake_track(*path, fps);
  if (Status written = export_to(o, *path, fps, *size, track); !written) {
    std::cerr << "flythrough: " << written.error().message() << "\n";
    // Writing may fail for reasons a retry fixes; anything else is the input's fault.
    const bool io =
        written.error().what.rfind("cannot write", 0) == 0 || written.error().what.rfind("cannot create", 0) == 0;
    return io ? kExitRuntime : kExitBadInput;
  }
  // A command that writes a file says so (render and encode end with their summary line too).
  if (!o.quiet)
    std::cerr << "flythrough: wrote " << one_line(o.output) << ": " << track.keys.size() << " poses at "
              << number_text(fps) << " fps as " << o.to
              << (o.to == "colmap" ? " (cameras.txt, images.txt, points3D.txt)" : "") << "\n";
  return kExitOk;
}

}  // namespace

void add_export_command(CLI::App& app, Command& command) {
  auto o = std::make_shared<ExportOptions>();
  CLI::App* sub = app.add_subcommand(
      "export", "Write the camera move (one pose per frame) as glTF, nerfstudio, COLMAP, transforms or OpenCV");
  sub->formatter(std::make_shared<UsageLine>(
      "flythrough export PATH --to gltf|nerfstudio|colmap|transforms|opencv -o FILE [--size WxH] [--fps F] "
      "[--with-scene SCENE]"));
  sub->add_option("path", o->path_file, "Camera path file (format v1)")->required();
  sub->add_option("--to", o->to, "Format")
      ->required()
      ->check(CLI::IsMember({"gltf", "nerfstudio", "colmap", "transforms", "opencv"}));
  sub->add_option("-o,--output", o->output,
                  "Output file (.gltf/.glb, camera_path.json, transforms.json, opencv JSON) or folder (colmap)")
      ->required()
      ->check(non_empty("-o names the output"));
  sub->add_option("--size", o->size, "Image size WIDTHxHEIGHT (aspect and intrinsics)")->capture_default_str();
  sub->add_option("--fps", o->fps, "Frame rate of the pose grid (default: the path's fps)")->check(fps_number());
  sub->add_option("--with-scene", o->with_scene, "gltf: write this scene (.gltf or .glb) with the camera added");
  sub->add_flag("--quiet", o->quiet, "No line saying what was written");
  add_examples(sub, {{"flythrough export my.json --to gltf --with-scene model.glb -o shot.glb", "Blender, three.js"},
                     {"flythrough export my.json --to nerfstudio --size 1920x1080 -o camera_path.json", "ns-render"},
                     {"flythrough export my.json --to colmap -o sparse/0", "cameras.txt, images.txt, points3D.txt"},
                     {"flythrough export my.json --to opencv --size 640x480 -o opencv.json", "K, R, t per frame"}});
  sub->callback([&command, o] { command.run = [o] { return run_export(*o); }; });
}

}  // namespace flythrough
