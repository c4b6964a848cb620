// The lecture notes' comparison of arc-length methods, measured on one path: for each method and
// setting, the table's size, its length error, its worst inverse error |s(u(s)) - s| / L, the worst
// per-frame speed error on the path's own frame grid, and what it costs, all against a reference
// computed independently to near machine precision (reference_arc_length.h). The measures are those
// of bench/arc_length_accuracy and docs/arc-length.md, which use the same functions.
//
//   Result<MethodComparison> table = compare_methods(spec);    // default_comparison_methods()
//   for (const MethodRow& row : table->rows) use(row.spec, row.inverse_error);
//   std::string text = comparison_text(*table);                // method_comparison_format.h
#pragma once

#include "base/error.h"
#include "motion/arc_length.h"
#include "motion/curve.h"
#include "motion/path_spec.h"
#include "motion/reference_arc_length.h"

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace flythrough {

// chord-table 200 round, 200 linear (three.js's getPointAt), 1000 linear; adaptive-chord 1e-6;
// gauss order 4 and 8 on 1 and 4 pieces; adaptive-gauss with each inverse; the default last.
std::vector<ArcLengthSettings> default_comparison_methods();

// Where the camera asks for u(s) on each frame, and how far it should travel between frames.
struct FrameTargets {
  std::vector<double> s;         // arc length per frame, in the method's own length() (as CameraPath)
  std::vector<double> intended;  // reference distance to travel in each frame: s.size() - 1 of them
  double mean_step = 0;          // the distance errors are divided by: the mean of `intended`
};

// The camera of a path with arc-length timing: frames at frame_times(duration, fps, closed),
// s_k = length * ease(t_k / duration) and intended_k = L_ref (ease(t_k+1 / D) - ease(t_k / D)).
// For a linear ease every intended step is the mean, as in docs/arc-length.md. An Error when the
// spec's ease cannot be built (Ease::from_spec).
Result<FrameTargets> path_frame_targets(const PathSpec& spec, double length, double reference_length);

// max over k of |s_ref(u(s_k+1)) - s_ref(u(s_k)) - intended_k| / mean_step; 0 with under 2 frames.
double worst_frame_speed_error(const ArcLength& arc, const ReferenceArcLength& ref, const FrameTargets& frames);

// max |s_ref(u(s)) - s| / L_ref over grid + 1 evenly spaced s in [0, length()], the end exactly.
double worst_inverse_error(const ArcLength& arc, const ReferenceArcLength& ref, int grid);

struct ComparisonSettings {
  int s_grid = 20000;  // 20,001 s for the inverse error, as the bench
  int reference_order = kReferenceOrder, reference_pieces = kReferencePieces;
  bool check_reference = true;  // also build the 20 x 2048 reference and report the agreement
  bool timings = true;          // build and lookup times (steady_clock; off in tests: informational)
};

struct ReferenceSummary {
  int segments = 0;
  int order = 0, pieces = 0;              // of the reference
  double length = 0;                      // L_ref
  int check_order = 0, check_pieces = 0;  // 0 when the check was not run
  double check_length = 0;                // |L_check - L_ref| / L_ref
  double check_s = 0;                     // max |s_ref - s_check| / L_ref over s_grid + 1 params
};

struct MethodRow {
  ArcLengthSettings settings;
  std::string spec;  // describe(settings): "chord-table:200:linear"
  bool is_default = false;
  size_t entries = 0;                       // table_size()
  double length_error = 0;                  // (length() - L_ref) / L_ref, signed
  double inverse_error = 0;                 // worst_inverse_error
  std::optional<double> frame_speed_error;  // relative; none in knot-times timing (no u(s) there)
  double build_ms = 0, lookup_ns = 0;       // fastest round by steady_clock; 0 when not timed
};

struct MethodComparison {
  ReferenceSummary reference;
  int frames = 0;  // frames in the path's grid (0: knot-times timing, not measured)
  double duration = 0, fps = 0;
  std::vector<MethodRow> rows;
};

// spec should be valid (the path parser guarantees it); an Error where CameraPath::build would fail.
Result<MethodComparison> compare_methods(const PathSpec& spec, std::span<const ArcLengthSettings> methods,
                                         const ComparisonSettings& settings = {});
Result<MethodComparison> compare_methods(const PathSpec& spec);  // default_comparison_methods()

}  // namespace flythrough
