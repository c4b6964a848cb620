#include "app/frame_spec.h"

#include <algorithm>
#include <charconv>
#include <queue>
#include <utility>

namespace flythrough {

FrameSet::Iterator& FrameSet::Iterator::operator++() {
  if (++offset_ == (*runs_)[run_].count()) {
    ++run_;
    offset_ = 0;
  }
  return *this;
}

FrameSet FrameSet::grid(long long frame_count) {
  FrameSetBuilder all;
  if (frame_count > 0) all.add_run({0, frame_count - 1, 1});
  return all.take();
}

FrameSet FrameSet::of(const std::vector<int>& sorted_unique) {
  FrameSetBuilder builder;
  for (const int k : sorted_unique) builder.add(k);
  return builder.take();
}

bool FrameSet::contains(long long frame) const {
  const auto after = std::upper_bound(runs_.begin(), runs_.end(), frame,
                                      [](long long f, const FrameRun& run) { return f < run.first; });
  if (after == runs_.begin()) return false;
  const FrameRun& run = *std::prev(after);
  return frame <= run.last && (frame - run.first) % run.step == 0;
}

bool FrameSet::includes(const FrameSet& other) const {
  for (const FrameRun& run : other.runs_) {
    // A step-1 run of ours over the whole run settles it at once; else frame by frame.
    const auto after = std::upper_bound(runs_.begin(), runs_.end(), run.first,
                                        [](long long f, const FrameRun& r) { return f < r.first; });
    if (after != runs_.begin()) {
      const FrameRun& mine = *std::prev(after);
      if (mine.step == 1 && mine.last >= run.last) continue;
    }
    for (long long f = run.first; f <= run.last; f += run.step)
      if (!contains(f)) return false;
  }
  return true;
}

FrameSet FrameSet::part(long long begin, long long count) const {
  FrameSet out;
  for (const FrameRun& run : runs_) {
    if (count <= 0) break;
    const long long n = run.count();
    if (begin >= n) {
      begin -= n;
      continue;
    }
    const long long take = std::min(count, n - begin);
    out.runs_.push_back(
        {run.first + begin * run.step, run.first + (begin + take - 1) * run.step, take > 1 ? run.step : 1});
    out.size_ += take;
    count -= take;
    begin = 0;
  }
  return out;
}

std::vector<int> FrameSet::to_vector() const {
  std::vector<int> frames;
  frames.reserve(static_cast<size_t>(size_));
  for (const int k : *this) frames.push_back(k);
  return frames;
}

void FrameSetBuilder::add(long long frame) {
  auto& runs = set_.runs_;
  ++set_.size_;
  if (!runs.empty()) {
    FrameRun& last = runs.back();
    if (last.first == last.last) {
      last.step = frame - last.last;
      last.last = frame;
      return;
    }
    if (frame - last.last == last.step) {
      last.last = frame;
      return;
    }
  }
  runs.push_back({frame, frame, 1});
}

void FrameSetBuilder::add_run(const FrameRun& run) {
  // Frame by frame for the first three (they settle the last run's step), then the rest at once.
  const long long n = run.count();
  for (long long i = 0; i < std::min(n, 3LL); ++i) add(run.first + i * run.step);
  if (n <= 3) return;
  set_.runs_.back().last = run.last;
  set_.size_ += n - 3;
}

namespace {

// A non-negative decimal integer filling all of text.
bool parse_int(std::string_view text, long long& value) {
  if (text.empty() || text.size() > 12) return false;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  return ec == std::errc() && ptr == text.data() + text.size() && value >= 0;
}

// One item of the spec as a run clamped to the grid (count 0 when it lies past the end: first > last).
Result<FrameRun> parse_item(std::string_view item, int frame_count) {
  std::string quoted(1, '"');     // built by appends: GCC 12 warns falsely on "\"" + string
  quoted.append(one_line(item));  // a spec read from sequence.json may hold control bytes
  quoted.push_back('"');
  long long a = 0, b = 0, step = 1;
  const size_t dash = item.find('-');
  if (dash == std::string_view::npos) {
    if (!parse_int(item, a)) return fail("", "", quoted + ": expected N, A-B or A-B:STEP with non-negative integers");
    b = a;
  } else {
    const size_t colon = item.find(':', dash);
    const std::string_view end_text =
        item.substr(dash + 1, colon == std::string_view::npos ? std::string_view::npos : colon - dash - 1);
    if (!parse_int(item.substr(0, dash), a) || !parse_int(end_text, b))
      return fail("", "", quoted + ": expected N, A-B or A-B:STEP with non-negative integers");
    if (colon != std::string_view::npos && (!parse_int(item.substr(colon + 1), step) || step < 1))
      return fail("", "", quoted + ": STEP must be an integer >= 1");
    if (a > b) return fail("", "", quoted + ": start is after end");
  }
  // Past the end: clamp away, so huge ranges cost nothing.
  const long long end = std::min<long long>(b, frame_count - 1LL);
  if (a > end) return FrameRun{1, 0, 1};
  return FrameRun{a, a + (end - a) / step * step, step};
}

// Overlapping runs (sorted by first) into the builder, in order, each frame once: a k-way merge.
Status merge_overlapping(const std::vector<FrameRun>& runs, FrameSetBuilder& out) {
  using Next = std::pair<long long, size_t>;  // the run's next frame, the run
  std::priority_queue<Next, std::vector<Next>, std::greater<>> queue;
  for (size_t i = 0; i < runs.size(); ++i) queue.push({runs[i].first, i});
  long long last = -1;
  while (!queue.empty()) {
    const auto [frame, i] = queue.top();
    queue.pop();
    if (frame != last) out.add(frame);
    last = frame;
    if (out.runs() > kMaxFrameRuns)
      return fail("", "", "the overlapping ranges make more than " + std::to_string(kMaxFrameRuns) + " runs of frames");
    if (frame + runs[i].step <= runs[i].last) queue.push({frame + runs[i].step, i});
  }
  return {};
}

// Sorted runs into disjoint ones: a group of runs whose spans overlap is merged (or, when one
// step-1 run spans the group, is that run).
Result<FrameSet> normalize(std::vector<FrameRun> runs) {
  std::sort(runs.begin(), runs.end(), [](const FrameRun& a, const FrameRun& b) { return a.first < b.first; });
  FrameSetBuilder out;
  for (size_t i = 0; i < runs.size();) {
    size_t j = i + 1;
    long long reach = runs[i].last;
    while (j < runs.size() && runs[j].first <= reach) reach = std::max(reach, runs[j++].last);
    const auto spans = std::find_if(runs.begin() + long(i), runs.begin() + long(j), [&](const FrameRun& r) {
      return r.step == 1 && r.first == runs[i].first && r.last == reach;
    });
    if (j == i + 1 || spans != runs.begin() + long(j)) {
      out.add_run(j == i + 1 ? runs[i] : *spans);
    } else if (Status merged = merge_overlapping({runs.begin() + long(i), runs.begin() + long(j)}, out); !merged) {
      return fail(merged.error());
    }
    if (out.runs() > kMaxFrameRuns)
      return fail("", "", "more than " + std::to_string(kMaxFrameRuns) + " runs of frames");
    i = j;
  }
  return out.take();
}

}  // namespace

Result<FrameSet> parse_frame_spec(std::string_view spec, int frame_count) {
  if (spec.empty()) return fail("", "", "empty frame list");
  std::vector<FrameRun> runs;
  size_t start = 0;
  while (start <= spec.size()) {
    const size_t comma = std::min(spec.find(',', start), spec.size());
    auto run = parse_item(spec.substr(start, comma - start), frame_count);
    if (!run) return fail(run.error());
    if (run->first <= run->last) runs.push_back(*run);
    start = comma + 1;
  }
  return normalize(std::move(runs));
}

}  // namespace flythrough

namespace flythrough {

namespace {

// A position in a FrameSet's runs, for walking the greedy spec text a run at a time.
struct Position {
  const std::vector<FrameRun>* runs;
  size_t run = 0;
  long long offset = 0;

  bool at_end() const { return run >= runs->size(); }
  long long value() const { return (*runs)[run].first + offset * (*runs)[run].step; }
  bool last_of_run() const { return offset + 1 == (*runs)[run].count(); }
  void advance() {
    if (last_of_run()) {
      ++run;
      offset = 0;
    } else {
      ++offset;
    }
  }
};

// From `end` (the last frame of a run with difference d so far), the last frame the run reaches and
// how many frames it gained: whole runs of step d are jumped over, so this is O(runs).
long long extend(Position& end, long long d) {
  long long gained = 0;
  for (;;) {
    if (!end.last_of_run()) {
      if ((*end.runs)[end.run].step != d) return gained;
      gained += (*end.runs)[end.run].count() - 1 - end.offset;
      end.offset = (*end.runs)[end.run].count() - 1;
      continue;
    }
    if (end.run + 1 >= end.runs->size() || (*end.runs)[end.run + 1].first - end.value() != d) return gained;
    ++end.run;
    end.offset = 0;
    ++gained;
  }
}

}  // namespace

std::string frame_spec_text(const FrameSet& frames) {
  std::string spec;
  const auto add = [&spec](const std::string& item) {
    if (!spec.empty()) spec += ',';
    spec += item;
  };
  Position at{&frames.runs()};
  while (!at.at_end()) {
    const long long first = at.value();
    Position next = at;
    next.advance();
    if (next.at_end()) {
      add(std::to_string(first));
      break;
    }
    const long long d = next.value() - first;
    Position end = next;
    const long long length = 2 + extend(end, d);
    if (length >= 3 || d == 1) {
      std::string item = std::to_string(first) + "-" + std::to_string(end.value());
      if (d != 1) item.append(":").append(std::to_string(d));
      add(item);
      at = end;
      at.advance();
    } else {
      add(std::to_string(first));
      at = next;
    }
  }
  return spec;
}

}  // namespace flythrough
