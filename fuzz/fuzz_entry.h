// The fuzzing entry points: one function per untrusted-input reader that runs a byte string through
// it and checks what users rely on (no exception, one-line errors naming the input, finite camera
// motion, scene indices in range). Shared by the libFuzzer targets (fuzz/*_fuzzer.cpp), which trap
// on a problem, and by the replay test (tests/fuzzregress), which fails on one, so every crash
// input replays through exactly the same code in the normal build.
//
//   const flythrough::fuzz::Verdict v = flythrough::fuzz::check_path_input(bytes);
//   if (!v.ok()) { std::fprintf(stderr, "%s\n", v.problem.c_str()); __builtin_trap(); }
#pragma once

#include "image/hdr_image.h"
#include "motion/path_spec.h"
#include "scene/load_scene.h"

#include <cstddef>
#include <exception>
#include <cstdint>
#include <span>
#include <string>

namespace flythrough::fuzz {

// The outcome of one input. A rejected input (a clean error) is fine; a problem is a bug.
struct Verdict {
  bool accepted = false;  // the path parsed / the scene loaded
  std::string problem;    // empty, or the first broken invariant in one line

  bool ok() const { return problem.empty(); }
};

// `check()`'s verdict, or an exception as the problem: no reader may throw out of its entry point.
template <class Check>
Verdict guarded(Check check) {
  try {
    return check();
  } catch (const std::exception& e) {
    return {false, std::string("exception: ") + e.what()};
  } catch (...) {
    return {false, "exception of unknown type"};
  }
}

struct PathCheckSettings {
  // CameraPath::at is sampled at this many evenly spaced times over [0, duration] (both ends), plus
  // one time before 0 and one after the end (they must clamp). More samples cost build-free time
  // only; the arc-length and frame tables are built once per input either way.
  int samples = 9;
  // Frames are documented orthonormal to 1e-12 (frames.h); 1e-9 leaves rounding headroom on paths
  // with coordinates up to the format's 1e100 while any real failure (a zero or skewed axis) is O(1).
  double orthonormal_tolerance = 1e-9;
};

// parse_path(text, "fuzz-input.json"); if it parses: write_path_json round trip, CameraPath::build
// and sampling, every output number finite, frames orthonormal, fov in (0, 180).
Verdict check_path_input(std::span<const std::uint8_t> bytes, const PathCheckSettings& settings = {});

// The checks of check_path_input on a spec that parsed (round trip, build, sampling); "" or the
// first problem. The interop checks run it on the paths their imports make.
std::string check_path_spec(const PathSpec& spec, const PathCheckSettings& settings = {});

// The importers of `flythrough path from-gltf / from-nerfstudio / from-transforms` on the bytes
// (fuzz_entry_interop.cpp): the glTF held in memory with no folder (external buffers are errors),
// nerfstudio read both baked and as keyframes. If a track is read: path_from_track, and when that
// makes a path, check_path_spec on it. A problem: an exception, an error that spans lines, does not
// name the input or carries nlohmann's own text (a "[json.exception.type_error..."; syntax errors
// quote its parse error), a non-finite key.
Verdict check_gltf_camera_input(std::span<const std::uint8_t> bytes);

// A message without the double-quoted parts (quoted() escapes \" and \\ inside them): the input's
// own strings, echoed in an error, are not the library's text.
std::string without_quoted(const std::string& message);
Verdict check_nerfstudio_input(std::span<const std::uint8_t> bytes);
Verdict check_transforms_input(std::span<const std::uint8_t> bytes);

// The options the scene fuzzer loads with: no external files, caps small enough for a fuzzer's
// 2 GiB RSS limit (64 MiB of decoded data, 16 MiB per data: URI), one image thread.
SceneLoadOptions fuzz_scene_options();

// load_scene_from_memory(bytes, no base dir, "fuzz-input", options) (.gltf or .glb by content); if
// it loads: every index the renderer follows is in range, attribute arrays match, geometry and
// transforms are finite; errors and warnings are one line.
Verdict check_scene_input(std::span<const std::uint8_t> bytes, const SceneLoadOptions& options = fuzz_scene_options());

// The environment fuzzers' limits: a 64 x 32 kept map (the downsampling runs on most inputs)
// and files up to 16384 a side, so one input stays far under the 2 GiB RSS limit.
HdrReadLimits fuzz_environment_limits();

// decode_hdr_image(bytes, "fuzz-input.hdr" or ".exr"); if it decodes: the map is within the kept
// size, non-empty, every texel finite, non-negative and at most kMaxEnvironmentRadiance; errors
// and warnings are one line naming the input.
Verdict check_environment_input(std::span<const std::uint8_t> bytes, bool exr,
                                const HdrReadLimits& limits = fuzz_environment_limits());

// parse_sequence_json(bytes, "fuzz-input/sequence.json") (app/sequence.h); if it reads: sizes,
// fps, counts and passes within sequence.h's rules, and the record round-trips through
// sequence_json; errors are one line naming the file.
Verdict check_sequence_input(std::span<const std::uint8_t> bytes);

// parse_image_header(bytes) (image/image_header.h): the PNG, JPEG or EXR header of a planted frame;
// if it reads: a size and channels; errors are one line.
Verdict check_frame_header_input(std::span<const std::uint8_t> bytes);

}  // namespace flythrough::fuzz
