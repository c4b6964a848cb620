#include "motion/method_comparison.h"

#include "motion/arc_length_spec.h"
#include "motion/camera_path.h"
#include "motion/ease.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>

namespace flythrough {

std::vector<ArcLengthSettings> default_comparison_methods() {
  std::vector<ArcLengthSettings> list;
  ArcLengthSettings s;
  s.method = ArcLengthMethod::ChordTable;
  for (const auto& [samples, lookup] : {std::pair{200, TableLookup::Round}, std::pair{200, TableLookup::Linear},
                                        std::pair{1000, TableLookup::Linear}}) {
    s.chord_samples = samples;
    s.lookup = lookup;
    list.push_back(s);
  }
  s = {};
  s.method = ArcLengthMethod::AdaptiveChord;
  s.chord_tolerance = 1e-6;
  list.push_back(s);
  for (int order : {4, 8})
    for (int pieces : {1, 4}) {
      s = {};
      s.method = ArcLengthMethod::Gauss;
      s.gauss_order = order;
      s.gauss_intervals = pieces;
      list.push_back(s);
    }
  for (RootFinder finder : {RootFinder::Bisection, RootFinder::Newton, RootFinder::Secant}) {
    s = {};
    s.root_finder = finder;
    list.push_back(s);
  }
  list.push_back({});  // the default: adaptive-gauss 1e-13, order 8, newton-bisection
  return list;
}

Result<FrameTargets> path_frame_targets(const PathSpec& spec, double length, double reference_length) {
  FrameTargets frames;
  const Result<Ease> ease = Ease::from_spec(spec.timing.ease);
  if (!ease) return fail(ease.error());
  std::vector<double> fractions;
  for (const double t : frame_times(spec.duration, spec.fps, spec.curve.closed))
    fractions.push_back((*ease)(std::min(t, spec.duration) / spec.duration));  // CameraPath::at clamps t
  for (size_t k = 0; k < fractions.size(); ++k) {
    frames.s.push_back(length * fractions[k]);
    if (k > 0) frames.intended.push_back(reference_length * (fractions[k] - fractions[k - 1]));
  }
  if (fractions.size() >= 2)
    frames.mean_step = reference_length * (fractions.back() - fractions.front()) / double(fractions.size() - 1);
  return frames;
}

double worst_frame_speed_error(const ArcLength& arc, const ReferenceArcLength& ref, const FrameTargets& frames) {
  if (frames.s.size() < 2 || !(frames.mean_step > 0)) return 0;
  double previous = ref.s_at(arc.param_at(frames.s[0])), worst = 0;
  for (size_t k = 1; k < frames.s.size(); ++k) {
    const double here = ref.s_at(arc.param_at(frames.s[k]));
    worst = std::max(worst, std::abs((here - previous) - frames.intended[k - 1]) / frames.mean_step);
    previous = here;
  }
  return worst;
}

double worst_inverse_error(const ArcLength& arc, const ReferenceArcLength& ref, int grid) {
  const double L = arc.length();
  double worst = 0;
  for (int k = 0; k <= grid; ++k) {
    const double s = k == grid ? L : L * k / grid;
    worst = std::max(worst, std::abs(ref.s_at(arc.param_at(s)) - s) / ref.length());
  }
  return worst;
}

namespace {

using Clock = std::chrono::steady_clock;

volatile double g_sink = 0;  // keeps timed results observable so the optimizer cannot drop them

// Seconds per call of `work`: the fastest of 3 rounds of at least `round_s` each (other jobs on a
// shared machine only ever add time). Informational: nothing asserts on it.
template <class F>
double seconds_per_call(F&& work, double round_s) {
  double best = HUGE_VAL;
  for (int round = 0; round < 3; ++round) {
    long calls = 0;
    const auto start = Clock::now();
    double elapsed = 0;
    do {
      work();
      ++calls;
      elapsed = std::chrono::duration<double>(Clock::now() - start).count();
    } while (elapsed < round_s);
    best = std::min(best, elapsed / double(calls));
  }
  return best;
}

void time_method(const MotionCurve& curve, const ArcLength& arc, MethodRow& row) {
  const auto build = [&] { g_sink = g_sink + double(make_arc_length(curve, row.settings)->table_size()); };
  row.build_ms = 1e3 * seconds_per_call(build, 0.002);
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> uniform(0, arc.length());
  std::vector<double> queries(4096);
  for (double& q : queries) q = uniform(rng);
  const double per_batch = seconds_per_call(
      [&] {
        double sum = 0;
        for (const double q : queries) sum += arc.param_at(q);
        g_sink = g_sink + sum;
      },
      0.002);
  row.lookup_ns = 1e9 * per_batch / double(queries.size());
}

ReferenceSummary summarize(const MotionCurve& curve, const ReferenceArcLength& ref,
                           const ComparisonSettings& settings) {
  ReferenceSummary summary{curve.segment_count(), settings.reference_order, settings.reference_pieces, ref.length()};
  if (!settings.check_reference) return summary;
  const ReferenceArcLength check(curve, kCheckOrder, kCheckPieces);
  summary.check_order = kCheckOrder;
  summary.check_pieces = kCheckPieces;
  summary.check_length = std::abs(check.length() - ref.length()) / ref.length();
  for (int k = 0; k <= settings.s_grid; ++k) {
    const double param = curve.param_end() * k / settings.s_grid;
    summary.check_s = std::max(summary.check_s, std::abs(ref.s_at(param) - check.s_at(param)) / ref.length());
  }
  return summary;
}

}  // namespace

Result<MethodComparison> compare_methods(const PathSpec& spec, std::span<const ArcLengthSettings> methods,
                                         const ComparisonSettings& settings) {
  const Result<MotionCurve> built =
      MotionCurve::from_knots(spec.curve.points, spec.curve.type, spec.curve.closed, spec.curve.continuity);
  if (!built) return fail(built.error());
  const MotionCurve& curve = *built;
  const ReferenceArcLength ref(curve, settings.reference_order, settings.reference_pieces);
  MethodComparison table{summarize(curve, ref, settings), 0, spec.duration, spec.fps, {}};
  const bool arc_length_timing = spec.timing.mode == TimingMode::ArcLength;
  if (arc_length_timing) table.frames = frame_count(spec.duration, spec.fps, spec.curve.closed);
  for (const ArcLengthSettings& method : methods) {
    MethodRow row;
    row.settings = method;
    row.spec = describe(method);
    row.is_default = is_default(method);
    const auto arc = make_arc_length(curve, method);
    row.entries = arc->table_size();
    row.length_error = (arc->length() - ref.length()) / ref.length();
    row.inverse_error = worst_inverse_error(*arc, ref, settings.s_grid);
    if (arc_length_timing) {
      const Result<FrameTargets> frames = path_frame_targets(spec, arc->length(), ref.length());
      if (!frames) return fail(frames.error());
      row.frame_speed_error = worst_frame_speed_error(*arc, ref, *frames);
    }
    if (settings.timings) time_method(curve, *arc, row);
    table.rows.push_back(std::move(row));
  }
  return table;
}

Result<MethodComparison> compare_methods(const PathSpec& spec) {
  const std::vector<ArcLengthSettings> methods = default_comparison_methods();
  return compare_methods(spec, methods);
}

}  // namespace flythrough
