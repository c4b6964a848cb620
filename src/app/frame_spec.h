// `--frames SPEC`: which frames of the frame grid a command works on, as a lazy FrameSet that every
// command walks (render, frames, export, verify, encode): sorted arithmetic runs, never a list of
// every frame number, so a job of 10^9 frames costs a few bytes. SPEC is a comma list of `N`, `A-B`
// (inclusive) and `A-B:STEP` (STEP >= 1), in any order; duplicates are ignored. Frames past the end
// of the path are dropped (a farm's last chunk may overshoot), so the result may be empty.
//
//   auto frames = parse_frame_spec("0-10:5,3", 100);   // {0, 3, 5, 10}: runs 0, 3, 5-10:5
//   for (int k : *frames) draw(k);                     // in order, each once
//   std::string spec = frame_spec_text(*frames);       // "0,3,5-10:5"
#pragma once

#include "base/error.h"

#include <cstddef>
#include <iterator>
#include <string>
#include <string_view>
#include <vector>

namespace flythrough {

// first, first + step, ..., last: first <= last, (last - first) a multiple of step >= 1.
struct FrameRun {
  long long first = 0, last = 0, step = 1;
  long long count() const { return (last - first) / step + 1; }
  bool operator==(const FrameRun&) const = default;
};

// Sorted, unique frame numbers as runs whose spans do not overlap (runs()[i].last < runs()[i+1].first).
class FrameSet {
 public:
  FrameSet() = default;
  static FrameSet grid(long long frame_count);                // 0 .. frame_count - 1
  static FrameSet of(const std::vector<int>& sorted_unique);  // tests and render's frame list

  long long size() const { return size_; }
  bool empty() const { return size_ == 0; }
  int front() const { return int(runs_.front().first); }  // not empty
  int back() const { return int(runs_.back().last); }     // not empty
  const std::vector<FrameRun>& runs() const { return runs_; }
  bool contains(long long frame) const;
  bool includes(const FrameSet& other) const;  // every frame of other is here
  // The frames at positions begin .. begin + count - 1 in order (clamped to the set).
  FrameSet part(long long begin, long long count) const;
  std::vector<int> to_vector() const;  // only for a list the caller holds anyway (render's frames)
  bool operator==(const FrameSet& other) const { return runs_ == other.runs_; }

  class Iterator {
   public:
    using iterator_category = std::forward_iterator_tag;
    using value_type = int;
    using difference_type = std::ptrdiff_t;
    using pointer = const int*;
    using reference = int;
    Iterator() = default;
    Iterator(const std::vector<FrameRun>* runs, size_t run) : runs_(runs), run_(run) {}
    int operator*() const { return int((*runs_)[run_].first + offset_ * (*runs_)[run_].step); }
    Iterator& operator++();
    Iterator operator++(int) {
      Iterator old = *this;
      ++*this;
      return old;
    }
    bool operator==(const Iterator& o) const { return run_ == o.run_ && offset_ == o.offset_; }

   private:
    const std::vector<FrameRun>* runs_ = nullptr;
    size_t run_ = 0;
    long long offset_ = 0;
  };
  Iterator begin() const { return Iterator(&runs_, 0); }
  Iterator end() const { return Iterator(&runs_, runs_.size()); }

 private:
  friend class FrameSetBuilder;
  std::vector<FrameRun> runs_;
  long long size_ = 0;
};

// Collects frames given in increasing order into runs (a frame extends the last run when it keeps
// its step), so a list of missing or kept frames costs its runs, not its frames.
class FrameSetBuilder {
 public:
  void add(long long frame);          // > every frame added before
  void add_run(const FrameRun& run);  // as adding its frames one by one, in O(1)
  size_t runs() const { return set_.runs_.size(); }
  const FrameSet& set() const { return set_; }
  FrameSet take() { return std::move(set_); }

 private:
  FrameSet set_;
};

// Overlapping items (e.g. "0-100:2,1-100:3") are merged by walking them; their union may be
// irregular, so more runs than this are refused rather than held (24 bytes each: 24 MB).
inline constexpr size_t kMaxFrameRuns = 1'000'000;

// The frames below frame_count that `spec` names, or the first problem in the spec (its `what`,
// e.g. `"7-3": start is after end`). An empty spec is an error ("empty frame list").
Result<FrameSet> parse_frame_spec(std::string_view spec, int frame_count);

// A compact --frames spec: arithmetic runs of three or more frames become "A-B" (step 1) or
// "A-B:STEP", pairs of consecutive frames "A-B", others single numbers, taken greedily from the
// first frame; "" when empty. parse_frame_spec(frame_spec_text(f), big) == f. Costs O(runs).
std::string frame_spec_text(const FrameSet& frames);

}  // namespace flythrough
