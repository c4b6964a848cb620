#include "app/frame_spec.h"

#include <algorithm>
#include <charconv>
#include <limits>

namespace flythrough {

namespace {

// A non-negative decimal integer filling all of text.
bool parse_int(std::string_view text, long long& value) {
  if (text.empty() || text.size() > 12) return false;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  return ec == std::errc() && ptr == text.data() + text.size() && value >= 0;
}

}  // namespace

Result<std::vector<int>> parse_frame_spec(std::string_view spec, int frame_count) {
  std::vector<int> frames;
  if (spec.empty()) return fail("", "", "empty frame list");
  size_t start = 0;
  while (start <= spec.size()) {
    const size_t comma = std::min(spec.find(',', start), spec.size());
    const std::string_view item = spec.substr(start, comma - start);
    std::string quoted(1, '"');  // built by appends: GCC 12 warns falsely on "\"" + string
    quoted.append(item);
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
    for (long long f = a; f <= std::min<long long>(b, frame_count - 1LL); f += step) frames.push_back(int(f));
    start = comma + 1;
  }
  std::sort(frames.begin(), frames.end());
  frames.erase(std::unique(frames.begin(), frames.end()), frames.end());
  return frames;
}

}  // namespace flythrough
