// `--frames SPEC` of `flythrough render`: which frames of the frame grid to render.
// SPEC is a comma list of `N`, `A-B` (inclusive) and `A-B:STEP` (STEP >= 1), in any order;
// duplicates are ignored. Frames past the end of the path are dropped (a farm's last chunk may
// overshoot), so the result may be empty.
//
//   auto frames = parse_frame_spec("0-10:5,3", 100);   // {0, 3, 5, 10}
#pragma once

#include "base/error.h"

#include <string_view>
#include <vector>

namespace flythrough {

// Sorted, unique frame numbers below frame_count, or the first problem in the spec (its `what`,
// e.g. `"7-3": start is after end`).
Result<std::vector<int>> parse_frame_spec(std::string_view spec, int frame_count);

}  // namespace flythrough
