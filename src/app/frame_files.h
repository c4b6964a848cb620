// The files `render` writes into OUTDIR, as one set of shapes that --skip-existing, --clean and the
// stale-frame warning share: frame_NNNNN plus one of the suffixes of output_spec.h (.png, .jpg,
// .exr, .depth.exr, .depth.png, .normal.exr, .normal.png, .mask.png, .id.png) with the digit count
// of the current frame grid (frame_file_name), nothing else. Files of other shapes, or frames of
// another digit count, are never counted, reported or removed.
//
//   std::vector<int> stale = frames_past_the_grid(out_dir, total);   // frames >= total
//   if (!stale.empty()) warn(out_dir + ": frames " + frame_ranges(stale) + " are left from an earlier render");
#pragma once

#include "app/frame_spec.h"
#include "base/error.h"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace flythrough {

// The frame index of `name` when it has the shape frame_file_name(k, frame_count, suffix) writes
// for one of the suffixes (that digit count, leading zeros), else nullopt.
std::optional<long long> frame_index(std::string_view name, int frame_count);

// The indices >= frame_count of the frame files of those shapes in `dir`, sorted, each once: left
// by an earlier render of a longer path. Empty if the folder cannot be read.
std::vector<long long> frames_past_the_grid(const std::string& dir, int frame_count);

// "30-59", "3, 7-9": sorted indices as ranges, for messages.
std::string frame_ranges(const std::vector<long long>& frames);
// The same of a FrameSet, the first kMaxRangesListed ranges and then ", ..." (a message stays short).
inline constexpr int kMaxRangesListed = 20;
std::string frame_ranges(const FrameSet& frames);

// The frame files in `dir` when no sequence.json says which there should be (`encode`): every
// frame_NNNNN.png of one digit count (five or more), as indices, sorted, with a grid size whose
// frame_file_name gives those names back. Error (where "frames"): two digit counts, or a folder that
// cannot be read.
struct FolderFrames {
  std::vector<int> frames;
  int grid_frames = 1;  // frame_file_name(k, grid_frames) is the file of frame k
};
Result<FolderFrames> frames_in_folder(const std::string& dir);

// Removes the files of those stale frames (--clean): only regular files of our shapes; returns how
// many frames had files removed.
int remove_frames_past_the_grid(const std::string& dir, int frame_count);

}  // namespace flythrough
