#include "app/frame_files.h"

#include "app/cameras_json.h"
#include "app/output_spec.h"

#include <algorithm>
#include <climits>
#include <filesystem>

namespace flythrough {

namespace fs = std::filesystem;

std::optional<long long> frame_index(std::string_view name, int frame_count) {
  // The shape is taken from frame_file_name itself, so the two cannot drift apart.
  const std::size_t length = frame_file_name(0, frame_count, "").size();
  if (name.size() <= length || name.substr(0, 6) != "frame_") return std::nullopt;
  const std::string_view suffix = name.substr(length);
  const auto& known = all_frame_suffixes();
  if (std::find(known.begin(), known.end(), suffix) == known.end()) return std::nullopt;
  long long index = 0;
  for (const char c : name.substr(6, length - 6)) {
    if (c < '0' || c > '9') return std::nullopt;
    index = index * 10 + (c - '0');
  }
  return index;
}

std::vector<long long> frames_past_the_grid(const std::string& dir, int frame_count) {
  std::vector<long long> frames;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const auto index = frame_index(it->path().filename().string(), frame_count);
    if (index && *index >= frame_count && *index <= INT_MAX && it->is_regular_file(ec)) frames.push_back(*index);
  }
  std::sort(frames.begin(), frames.end());
  frames.erase(std::unique(frames.begin(), frames.end()), frames.end());
  return frames;
}

std::string frame_ranges(const std::vector<long long>& frames) {
  std::string text;
  for (size_t i = 0; i < frames.size();) {
    size_t j = i;
    while (j + 1 < frames.size() && frames[j + 1] == frames[j] + 1) ++j;
    if (!text.empty()) text += ", ";
    text += std::to_string(frames[i]);
    if (j > i) text.append("-").append(std::to_string(frames[j]));
    i = j + 1;
  }
  return text;
}

std::string frame_ranges(const FrameSet& frames) {
  std::string text;
  int listed = 0;
  const auto add = [&](long long first, long long last) {
    if (!text.empty()) text += ", ";
    text += std::to_string(first);
    if (last > first) text.append("-").append(std::to_string(last));
    ++listed;
  };
  long long first = -1, last = -1;
  for (const int k : frames) {
    if (k == last + 1 && first >= 0) {
      last = k;
      continue;
    }
    if (first >= 0) add(first, last);
    if (listed == kMaxRangesListed) return text + ", ...";
    first = last = k;
  }
  if (first >= 0) add(first, last);
  return text;
}

namespace {

// The digit count of a frame_<digits>.png name (0 when it is not one), at least five as written.
size_t frame_name_digits(const std::string& name) {
  if (name.size() < 15 || name.rfind("frame_", 0) != 0 || name.substr(name.size() - 4) != ".png") return 0;
  const std::string digits = name.substr(6, name.size() - 10);
  if (digits.find_first_not_of("0123456789") != std::string::npos) return 0;
  return digits.size();
}

}  // namespace

Result<FolderFrames> frames_in_folder(const std::string& dir) {
  std::error_code ec;
  std::vector<std::string> names;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
    if (frame_name_digits(it->path().filename().string()) > 0) names.push_back(it->path().filename().string());
  if (ec) return fail(dir, "frames", "cannot read the folder: " + ec.message());
  FolderFrames found;
  if (names.empty()) return found;
  const size_t digits = frame_name_digits(names.front());
  if (digits > 9)
    return fail(dir, "frames", "frame numbers of " + std::to_string(digits) + " digits are past the largest grid");
  // The smallest grid whose names have `digits` digits: 10^(digits-1) + 1 frames.
  int grid = 1;
  for (size_t d = 1; d < digits; ++d) grid *= 10;
  found.grid_frames = grid + 1;
  for (const auto& name : names) {
    if (frame_name_digits(name) != digits)
      return fail(dir, "frames",
                  "frame files of two digit counts (" + names.front() + ", " + name + "); move one set away");
    if (const auto index = frame_index(name, found.grid_frames)) found.frames.push_back(int(*index));
  }
  std::sort(found.frames.begin(), found.frames.end());
  return found;
}

int remove_frames_past_the_grid(const std::string& dir, int frame_count) {
  int removed = 0;
  for (const long long k : frames_past_the_grid(dir, frame_count)) {
    bool any = false;
    // Rebuilt from the index and a known suffix, so only a name of our shape is passed to remove().
    for (const std::string& suffix : all_frame_suffixes()) {
      std::error_code ec;
      const fs::path file = fs::path(dir) / frame_file_name(int(k), frame_count, suffix);
      if (fs::is_regular_file(fs::symlink_status(file, ec)) && fs::remove(file, ec)) any = true;
    }
    if (any) ++removed;
  }
  return removed;
}

}  // namespace flythrough
