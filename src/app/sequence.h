// OUTDIR/sequence.json: the record of one render job, written by every chunk of it with the same
// bytes (nothing run-specific: no times, hosts or chunk numbers), so `flythrough verify` can later
// tell whether the folder holds the whole job and whether it was made from given inputs.
// It holds the frame set the job asked for (--frames before --chunk splits it), the frame grid,
// the image size, format and passes, and a content hash of the scene and path files.
//
//   SequenceRecord record = ...;
//   write_file_atomically(dir + "/sequence.json", sequence_json(record));
//   Result<SequenceRecord> back = read_sequence_json(dir + "/sequence.json");
#pragma once

#include "app/class_table.h"
#include "base/error.h"
#include "motion/path_spec.h"

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace flythrough {

// An input file as the record names it: its file name without folders (chunks on different nodes
// may reach it by different paths) and a hash of its bytes.
struct InputIdentity {
  std::string name;  // "scene.glb", or "(embedded default scene)"
  std::string hash;  // "xxh3-128:<32 hex digits>" of the file's bytes
};

struct SequenceRecord {
  std::string frames;         // the job's frame set as a --frames spec, e.g. "0-900" or "0-900:30"
  long long frame_count = 0;  // frames in that set
  int grid_frames = 0;        // frames of the path at this fps (file names have max(5, digits) digits)
  double fps = kDefaultFps;
  int width = 0, height = 0;
  int channels = 3;  // 3 RGB, 4 RGBA (transparent background)
  std::string format = "png";
  std::vector<std::string> passes{"color"};
  InputIdentity scene, path;
  // --arc-length as canonical text (motion/arc_length_spec.h describe), "" when the path's own
  // method was used: the frames depend on it, so `verify` rebuilds the path with it. Written
  // only when set, so records of jobs without it read as before.
  std::string arc_length;
  // --annotations ("coco") and --classes' table (class ids 1, 2, ... in order): written only when
  // set, like arc_length; the COCO join (coco_annotations.h) takes its categories from them.
  std::vector<std::string> annotations;
  std::vector<SemanticClass> classes;
};

inline constexpr int kSequenceFormatVersion = 1;

// The hash InputIdentity uses: XXH3-128 (Debian libxxhash-dev) of the bytes, as text.
std::string content_hash(std::span<const std::uint8_t> bytes);

// Deterministic JSON text (sorted keys, shortest round-trip numbers, trailing newline).
std::string sequence_json(const SequenceRecord& record);

// Reads a record; errors name the file and the JSON pointer of what is wrong. Every key is checked
// (type and range: sizes 1..16384, fps finite > 0 as --fps, frames a spec of grid_frames holding
// frame_count frames, hashes of xxh3-128 form), so encode and verify can trust what they get.
Result<SequenceRecord> read_sequence_json(const std::string& file);
// The same of the file's text (at most 1 MiB): what the fuzzer and read_sequence_json call.
Result<SequenceRecord> parse_sequence_json(std::string_view text, const std::string& file);

}  // namespace flythrough
