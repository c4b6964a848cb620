// `flythrough path from-gltf SCENE [--camera gltf:N|NAME]`, `path from-nerfstudio camera_path.json
// [--keyframes]` and `path from-transforms transforms.json`: a camera move of another tool becomes
// a path file (format v1) through every key: knot-times timing at the key times, keyed orientation,
// fov keys (src/interop, docs/interop.md). Printed, or written to -o FILE.
#include "app/command.h"
#include "app/exit_codes.h"

#include "image/atomic_file.h"
#include "interop/camera_track.h"
#include "interop/gltf_camera_reader.h"
#include "interop/gltf_file.h"
#include "interop/pose_formats.h"
#include "pathfile/path_file.h"

#include <functional>
#include <iostream>

namespace flythrough {
namespace {

struct ImportOptions {
  std::string input, output, camera;
  bool keyframes = false;
  bool allow_outside_links = false;  // from-gltf: as render's --allow-outside-links
};

using TrackReader = std::function<Result<CameraTrack>(const ImportOptions&)>;

// A reader of a JSON pose file: the file's text, then `parse` on it.
template <class Parse>
TrackReader text_reader(Parse parse) {
  return [parse](const ImportOptions& o) -> Result<CameraTrack> {
    auto text = read_text_file(o.input);
    if (!text) return tl::unexpected(text.error());
    return parse(*text, o);
  };
}

int run_import(const ImportOptions& o, const TrackReader& read) {
  auto track = read(o);
  Result<PathSpec> spec = track ? path_from_track(*track, o.input) : Result<PathSpec>(tl::unexpected(track.error()));
  if (!spec) {
    std::cerr << "flythrough: " << spec.error().message() << "\n";
    return kExitBadInput;
  }
  const std::string text = write_path_json(*spec);
  // The output rule before writing: a link, FIFO, device or folder at -o is bad input.
  if (Status output = o.output.empty() ? Status{} : check_output_file(o.output); !output) {
    std::cerr << "flythrough: " << output.error().message() << "\n";
    return kExitBadInput;
  }
  if (o.output.empty()) {
    std::cout << text;
    return std::cout.flush() ? kExitOk : kExitRuntime;
  }
  if (Status ok = write_file_atomically(o.output, text); !ok) {
    std::cerr << "flythrough: " << ok.error().message() << "\n";
    return kExitRuntime;
  }
  return kExitOk;
}

CLI::App* add_import(CLI::App& path, Command& command, const char* name, const char* help, const char* usage,
                     const char* input_help, TrackReader read, const std::shared_ptr<ImportOptions>& o) {
  CLI::App* sub = path.add_subcommand(name, help);
  sub->formatter(std::make_shared<UsageLine>(usage));
  sub->add_option("input", o->input, input_help)->required();
  sub->add_option("-o,--output", o->output, "Write the path file here instead of printing it");
  sub->callback([&command, o, read] { command.run = [o, read] { return run_import(*o, read); }; });
  return sub;
}

}  // namespace

void add_path_import_commands(CLI::App& path, Command& command) {
  auto gltf = std::make_shared<ImportOptions>();
  CLI::App* from_gltf = add_import(
      path, command, "from-gltf", "Print a glTF scene's (animated) camera as a path through every key",
      "flythrough path from-gltf SCENE [--camera gltf:N|gltf:NAME] [-o FILE]", "Scene file (.gltf or .glb)",
      [](const ImportOptions& o) -> Result<CameraTrack> {
        auto file = read_gltf_file(o.input);
        if (!file) return tl::unexpected(file.error());
        file->allow_outside_links = o.allow_outside_links;
        // gltf:N and gltf:NAME as on render and view; the bare N or NAME of earlier versions too.
        const bool prefixed = o.camera.rfind("gltf:", 0) == 0;
        return read_gltf_camera(*file, prefixed ? o.camera.substr(5) : o.camera);
      },
      gltf);
  from_gltf->add_option(
      "--camera", gltf->camera,
      "gltf:N or gltf:NAME: camera index or node/camera name, as on render (default: the first animated camera)");
  from_gltf->add_flag("--allow-outside-links", gltf->allow_outside_links,
                      "Follow symbolic links in the scene folder that lead out of it");

  auto nerfstudio = std::make_shared<ImportOptions>();
  CLI::App* from_ns = add_import(path, command, "from-nerfstudio",
                                 "Print a nerfstudio camera_path.json as a path (its baked poses, or --keyframes)",
                                 "flythrough path from-nerfstudio camera_path.json [--keyframes] [-o FILE]",
                                 "nerfstudio camera path (camera_path.json)",
                                 text_reader([](const std::string& text, const ImportOptions& o) {
                                   return read_nerfstudio(text, o.input, o.keyframes);
                                 }),
                                 nerfstudio);
  from_ns->add_flag("--keyframes", nerfstudio->keyframes,
                    "Use the keyframes (transitions become knot times) instead of the baked camera_path");

  auto transforms = std::make_shared<ImportOptions>();
  add_import(
      path, command, "from-transforms",
      "Print the poses of a transforms.json (cameras.json) as a path through them, in order",
      "flythrough path from-transforms transforms.json [-o FILE]", "NeRF transforms.json or a render's cameras.json",
      text_reader([](const std::string& text, const ImportOptions& o) { return read_transforms(text, o.input); }),
      transforms);
}

}  // namespace flythrough
