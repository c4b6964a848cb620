// The interop importers' fuzzing entry points (fuzz_entry.h): what `path from-gltf`,
// `path from-nerfstudio` and `path from-transforms` read, through the same calls the commands make.
#include "fuzz/fuzz_entry.h"

#include "interop/camera_track.h"
#include "interop/gltf_camera_reader.h"
#include "interop/gltf_file.h"
#include "interop/pose_formats.h"

#include <glm/geometric.hpp>

#include <cmath>
#include <exception>
#include <string_view>

namespace flythrough::fuzz {
namespace {

constexpr const char* kInteropName = "fuzz-input";

// The first problem with an importer's error, or "": names the input, one line, our own words.
std::string check_error(const Error& e) {
  const std::string m = e.message();
  if (e.file != kInteropName || e.what.empty()) return "malformed error: '" + m + "'";
  if (m.find_first_of("\r\n") != std::string::npos) return "error is not one line: '" + m + "'";
  // A syntax error quotes nlohmann's parse error after "JSON: syntax error: " (the message since the
  // importers began); any other nlohmann text means a read that was not checked.
  const std::string ours = without_quoted(m);
  const std::size_t library = ours.find("[json.exception.");
  if (library != std::string::npos && ours.compare(library, 28, "[json.exception.parse_error.") != 0)
    return "error carries nlohmann's text: '" + m + "'";
  return "";
}

// What the commands do with a track: path_from_track, then the path checks on what it made.
Verdict check_track(const Result<CameraTrack>& track) {
  Verdict verdict;
  if (!track) {
    verdict.problem = check_error(track.error());
    return verdict;
  }
  verdict.accepted = true;
  for (const CameraKey& key : track->keys) {
    if (!std::isfinite(key.t) || !std::isfinite(glm::length(key.position)) || !std::isfinite(key.fov_deg))
      return {true, "a key read is not finite"};
  }
  const Result<PathSpec> spec = path_from_track(*track, kInteropName);
  if (!spec) return {true, check_error(spec.error())};
  verdict.problem = check_path_spec(*spec);
  return verdict;
}

std::string_view text_of(std::span<const std::uint8_t> bytes) {
  return {reinterpret_cast<const char*>(bytes.data()), bytes.size()};
}

}  // namespace

std::string without_quoted(const std::string& m) {
  std::string ours;
  for (std::size_t i = 0; i < m.size(); ++i) {
    if (m[i] != '"') {
      ours += m[i];
      continue;
    }
    for (++i; i < m.size() && m[i] != '"'; ++i) i += m[i] == '\\';
  }
  return ours;
}

Verdict check_gltf_camera_input(std::span<const std::uint8_t> bytes) {
  return guarded([&] {
    const Result<GltfFile> file = parse_gltf_file(bytes, kInteropName, {});
    if (!file) return Verdict{false, check_error(file.error())};
    return check_track(read_gltf_camera(*file, ""));
  });
}

Verdict check_nerfstudio_input(std::span<const std::uint8_t> bytes) {
  return guarded([&] {
    const Verdict keyframes = check_track(read_nerfstudio(text_of(bytes), kInteropName, true));
    if (!keyframes.ok()) return keyframes;
    const Verdict baked = check_track(read_nerfstudio(text_of(bytes), kInteropName, false));
    return Verdict{keyframes.accepted || baked.accepted, baked.problem};
  });
}

Verdict check_transforms_input(std::span<const std::uint8_t> bytes) {
  return guarded([&] { return check_track(read_transforms(text_of(bytes), kInteropName)); });
}

}  // namespace flythrough::fuzz
