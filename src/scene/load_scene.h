// Loading a glTF 2.0 file (.gltf with external or embedded data, or .glb) into a Scene. The input is
// untrusted: every accessor, buffer view and index is bounds-checked, sizes are capped, URIs are kept
// inside the file's folder (symbolic links that lead out of it are refused too), and any problem
// comes back as an Error (file, where, what), never as a crash, an abort or an exception. Missing or
// undecodable images are warnings (base/error.h's Warning) with a visible fallback texture.
//
//   flythrough::SceneLoadOptions opts;
//   opts.scene_index = 1;  // the file's second scene instead of its default
//   std::vector<flythrough::Warning> warnings;
//   flythrough::Result<flythrough::Scene> scene = flythrough::load_scene("model/model.gltf", opts, &warnings);
//   for (const auto& w : warnings) std::cerr << "warning: " << w.message() << "\n";
//   if (!scene) { std::cerr << scene.error().message() << "\n"; return 1; }
//   std::cout << flythrough::describe(*scene);
#pragma once

#include "base/error.h"
#include "base/json_limits.h"
#include "scene/scene.h"

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace flythrough {

// Fields left at zero mean the documented default (so `{}` and a zeroed struct behave alike).
struct SceneLoadOptions {
  int scene_index = -1;                                     // -1: the file's default scene (0 if none); else that one
  std::size_t max_bytes = std::size_t(2) << 30;             // cap on file, buffer, image and decoded data, summed
  std::size_t max_data_uri_bytes = std::size_t(256) << 20;  // cap on one decoded data: URI
  bool allow_outside_uris = false;                          // true: allow absolute paths and ../ escapes (not schemes)
  bool allow_outside_links = false;        // true: follow symlinks in the scene folder that lead out of it
  bool load_images = true;                 // false: skip decoding, every texture gets the fallback
  bool generate_tangents = true;           // compute tangents for normal-mapped primitives lacking them
  int max_json_depth = kGltfMaxJsonDepth;  // deeper JSON nesting is refused (base/json_limits.h)
  int image_threads = 0;                   // threads decoding images; 0 = one per hardware thread
  std::string variant;                     // KHR_materials_variants name to draw; "" = the default materials
};

// Both loaders return the scene, or where and why the load failed: the Error's `where` names the
// glTF object, e.g. "accessors[3]" or "meshes[0].primitives[1].attributes.POSITION"; empty when the
// whole file is at fault. Warnings (their `file` is the Error's) are appended to `*warnings` when it
// is given, on failure too (those found before the error): a caller prints them either way.

// Loads `path` (.gltf or .glb, chosen by content). External URIs resolve against its folder.
Result<Scene> load_scene(const std::filesystem::path& path, const SceneLoadOptions& options = {},
                         std::vector<Warning>* warnings = nullptr);

// Loads a glTF or GLB held in memory. External URIs resolve against `base_dir` (empty: any external
// URI is an error); `name` is used as the file name in errors and warnings.
Result<Scene> load_scene_from_memory(std::span<const std::uint8_t> bytes, const std::filesystem::path& base_dir,
                                     const std::string& name, const SceneLoadOptions& options = {},
                                     std::vector<Warning>* warnings = nullptr);

// A multi-line human-readable summary: counts, bounds, extensions, load time.
std::string describe(const Scene& scene);

}  // namespace flythrough
