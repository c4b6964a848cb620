// A MethodComparison (method_comparison.h) as text for `flythrough sample --compare-methods`: a
// markdown table like bench/arc_length_accuracy's, or JSON (numbers shortest round-trip, a missing
// measurement as null). Kept apart from the measuring so the app layer can take this file over.
//
//   std::fputs(comparison_text(compare_methods(spec)).c_str(), stdout);
//   std::fputs(comparison_json(compare_methods(spec)).c_str(), stdout);   // --format json
#pragma once

#include "motion/method_comparison.h"

#include <string>

namespace flythrough {

// Two lines on the reference and the frame grid, a blank line, then the table; ends with "\n".
std::string comparison_text(const MethodComparison& comparison);

// One JSON object, ends with "\n":
// {"reference": {"segments", "order", "pieces", "length", "check": {"order", "pieces",
//   "length_difference", "max_s_difference"} or null},
//  "frames": {"count", "fps", "duration"},
//  "methods": [{"spec", "arc_length": {path-file fields}, "default", "entries", "length_error",
//               "max_inverse_error", "max_frame_speed_error" (null: knot-times), "build_ms",
//               "lookup_ns"}, ...]}
std::string comparison_json(const MethodComparison& comparison);

}  // namespace flythrough
