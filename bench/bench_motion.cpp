// Cost of the motion core: arc-length table build and one query per method, and one camera
// sample of a long path. Run: build/bench/bench_motion (see docs/arc-length.md for results).
#include "motion/arc_length.h"
#include "motion/camera_path.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

namespace {

using namespace flythrough;

// A 1000-knot wandering path: the size the sample benchmark in the issue names.
PathSpec long_path(int knots) {
  PathSpec spec;
  spec.duration = 100;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> jitter(-3, 3);
  for (int i = 0; i < knots; ++i)
    spec.curve.points.push_back(KnotSpec{
        {10 * std::cos(i * 0.1) + jitter(rng), 0.5 * i + jitter(rng), 10 * std::sin(i * 0.1) + jitter(rng)}, {}, {}});
  spec.curve.type = TangentRule::Centripetal;
  return spec;
}

ArcLengthSettings method_settings(int index) {
  ArcLengthSettings s;
  switch (index) {
    case 0:
      s.method = ArcLengthMethod::ChordTable;
      s.chord_samples = 200;
      break;
    case 1:
      s.method = ArcLengthMethod::ChordTable;
      s.chord_samples = 100000;
      break;
    case 2:
      s.method = ArcLengthMethod::AdaptiveChord;
      s.chord_tolerance = 1e-8;
      break;
    case 3:
      s.method = ArcLengthMethod::Gauss;
      s.gauss_order = 8;
      s.gauss_intervals = 4;
      break;
    default: break;  // the default: adaptive Gauss with newton-bisection
  }
  return s;
}

const char* kMethodNames[] = {"chord-table/200", "chord-table/100000", "adaptive-chord/1e-8", "gauss/8x4",
                              "adaptive-gauss(default)"};

void BM_TableBuild(benchmark::State& state) {
  const auto curve = MotionCurve::from_knots(long_path(1000).curve.points, TangentRule::Centripetal, false).value();
  const auto settings = method_settings(int(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(make_arc_length(curve, settings));
  state.SetLabel(kMethodNames[state.range(0)]);
}
BENCHMARK(BM_TableBuild)->DenseRange(0, 4)->Unit(benchmark::kMillisecond);

void BM_InverseQuery(benchmark::State& state) {
  const auto curve = MotionCurve::from_knots(long_path(1000).curve.points, TangentRule::Centripetal, false).value();
  const auto arc = make_arc_length(curve, method_settings(int(state.range(0))));
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> s(0, arc->length());
  for (auto _ : state) benchmark::DoNotOptimize(arc->param_at(s(rng)));
  state.SetLabel(kMethodNames[state.range(0)]);
}
BENCHMARK(BM_InverseQuery)->DenseRange(0, 4);

void BM_ForwardQuery(benchmark::State& state) {
  const auto curve = MotionCurve::from_knots(long_path(1000).curve.points, TangentRule::Centripetal, false).value();
  const auto arc = make_arc_length(curve, method_settings(int(state.range(0))));
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> param(0, curve.param_end());
  for (auto _ : state) benchmark::DoNotOptimize(arc->s_at(param(rng)));
  state.SetLabel(kMethodNames[state.range(0)]);
}
BENCHMARK(BM_ForwardQuery)->DenseRange(0, 4);

void BM_PathBuild(benchmark::State& state) {
  PathSpec spec = long_path(1000);
  spec.orientation.mode = static_cast<OrientationMode>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(CameraPath::build(spec));
}
BENCHMARK(BM_PathBuild)->DenseRange(0, 4)->Unit(benchmark::kMillisecond);

void BM_CameraSample(benchmark::State& state) {
  PathSpec spec = long_path(1000);
  spec.timing.ease.kind = EaseKind::Sine;
  spec.orientation.mode = static_cast<OrientationMode>(state.range(0));
  const CameraPath path = CameraPath::build(spec).value();
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> t(0, spec.duration);
  for (auto _ : state) benchmark::DoNotOptimize(path.at(t(rng)));
}
BENCHMARK(BM_CameraSample)->DenseRange(0, 4);

}  // namespace

BENCHMARK_MAIN();
