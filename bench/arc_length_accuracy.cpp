// Accuracy and cost of every arc-length method (motion/arc_length.h) on five paths, printed as the
// markdown tables of docs/arc-length.md. Not a test: it measures, against a brute-force reference
// arc length computed independently of the code under test (motion/reference_arc_length.h: its own
// Gauss-Legendre nodes and its own Hermite derivative), and prints what it finds. The inverse and
// frame speed measures are motion/method_comparison.h's, shared with `sample --compare-methods`. Runs in under a
// minute (Release: ~35 s
// on two shared cores).
//
//   build/bench/arc_length_accuracy                       # the tables, markdown on stdout
//   build/bench/arc_length_accuracy --write-path p.json   # only write path (d) as a v1 path file
#include "motion/arc_length.h"
#include "motion/curve.h"
#include "motion/method_comparison.h"
#include "motion/path_spec.h"
#include "motion/reference_arc_length.h"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fstream>
#include <functional>
#include <optional>
#include <random>
#include <string>
#include <vector>

namespace {

using namespace flythrough;

// ---------------------------------------------------------------------------------------------
// The paths.

struct TestPath {
  std::string name;
  std::string description;
  MotionCurve curve;
  std::optional<double> closed_length;     // exact length, when known
  std::function<double(double)> closed_s;  // exact s(param), when known
};

// (a) A straight line with explicit end tangents 0.2 and 3 times the chord: the speed varies by a
// factor 19 along the segment, yet the path is a line, so s(u) = |P(u) - P0| = L (1.2u^3 - 0.4u^2 + 0.2u).
TestPath straight_path() {
  const dvec3 p0{1, 2, 3}, chord{30, 40, 120};  // |chord| = 130
  std::vector<KnotSpec> knots{{p0, {}, 0.2 * chord}, {p0 + chord, 3.0 * chord, {}}};
  const double L = 130;
  return {"(a) straight", "2 knots, a line of length 130 with end tangents 0.2 and 3 times the chord",
          MotionCurve::from_knots(knots, TangentRule::CatmullRom, false).value(), L, [L](double u) {
            u = std::clamp(u, 0.0, 1.0);
            return L * (1.2 * u * u * u - 0.4 * u * u + 0.2 * u);
          }};
}

// (e) The same line with both end tangents 3 times the chord: P(u) = P0 + (4 (u - 1/2)^3 + 1/2) chord,
// the camera stops dead at u = 1/2 (speed 0, a cusp of s(u)), where plain Newton has no slope.
TestPath stop_path() {
  const dvec3 p0{1, 2, 3}, chord{30, 40, 120};
  std::vector<KnotSpec> knots{{p0, {}, 3.0 * chord}, {p0 + chord, 3.0 * chord, {}}};
  const double L = 130;
  return {"(e) stop", "2 knots, a line of length 130 with both end tangents 3 times the chord: speed 0 at u = 1/2",
          MotionCurve::from_knots(knots, TangentRule::CatmullRom, false).value(), L, [L](double u) {
            u = std::clamp(u, 0.0, 1.0);
            return L * (4 * (u - 0.5) * (u - 0.5) * (u - 0.5) + 0.5);
          }};
}

// (b) Knots on a helix of radius 10 and pitch 2, 8 knots per turn, 10 turns, uniform Catmull-Rom.
TestPath helix_path() {
  std::vector<KnotSpec> knots;
  const double pi = 3.141592653589793;
  for (int i = 0; i <= 80; ++i) {
    const double angle = 2 * pi * i / 8;
    knots.push_back({{10 * std::cos(angle), 2.0 * i / 8, 10 * std::sin(angle)}, {}, {}});
  }
  return {"(b) helix",
          "81 knots on a helix (radius 10, pitch 2, 8 knots a turn, 10 turns), uniform Catmull-Rom",
          MotionCurve::from_knots(knots, TangentRule::CatmullRom, false).value(),
          std::nullopt,
          {}};
}

// (c) Centripetal, knots 0.1, 10, 0.3, 25, 1, 40 apart, turning 90-120 degrees at every knot.
TestPath uneven_path() {
  const double spacing[] = {0.1, 10, 0.3, 25, 1, 40};
  const dvec3 direction[] = {{1, 0, 0}, {0, 1, 0}, {-0.6, 0, 0.8}, {0.6, 0.8, 0}, {0, -0.6, 0.8}, {1, 0, 0}};
  std::vector<KnotSpec> knots{{{0, 0, 0}, {}, {}}};
  for (int i = 0; i < 6; ++i) knots.push_back({knots.back().p + spacing[i] * direction[i], {}, {}});
  return {"(c) uneven",
          "7 knots spaced 0.1, 10, 0.3, 25, 1, 40 apart, turning 90-120 degrees at each, centripetal",
          MotionCurve::from_knots(knots, TangentRule::Centripetal, false).value(),
          std::nullopt,
          {}};
}

// (d) The 1000-knot wandering path of bench_motion.cpp (same generator and seed).
std::vector<KnotSpec> random_knots(int count) {
  std::vector<KnotSpec> knots;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> jitter(-3, 3);
  for (int i = 0; i < count; ++i)
    knots.push_back(KnotSpec{
        {10 * std::cos(i * 0.1) + jitter(rng), 0.5 * i + jitter(rng), 10 * std::sin(i * 0.1) + jitter(rng)}, {}, {}});
  return knots;
}

TestPath random_path() {
  return {"(d) random",
          "1000 knots wandering around a spiral with +-3 jitter (bench_motion's path), centripetal",
          MotionCurve::from_knots(random_knots(1000), TangentRule::Centripetal, false).value(),
          std::nullopt,
          {}};
}

// ---------------------------------------------------------------------------------------------
// The settings under test.

struct Config {
  std::string method, setting;
  ArcLengthSettings settings;
};

std::vector<Config> configs() {
  std::vector<Config> list;
  for (int n : {200, 1000, 10000})
    for (TableLookup lookup : {TableLookup::Round, TableLookup::Linear}) {
      ArcLengthSettings s;
      s.method = ArcLengthMethod::ChordTable;
      s.chord_samples = n;
      s.lookup = lookup;
      list.push_back({"chord-table", std::to_string(n) + (lookup == TableLookup::Round ? ", round" : ", linear"), s});
    }
  for (double tol : {1e-4, 1e-6, 1e-8}) {
    ArcLengthSettings s;
    s.method = ArcLengthMethod::AdaptiveChord;
    s.chord_tolerance = tol;
    char text[32];
    std::snprintf(text, sizeof text, "tol %.0e", tol);
    list.push_back({"adaptive-chord", text, s});
  }
  for (int order : {4, 8, 16})
    for (int intervals : {1, 4}) {
      ArcLengthSettings s;
      s.method = ArcLengthMethod::Gauss;
      s.gauss_order = order;
      s.gauss_intervals = intervals;
      list.push_back({"gauss", "order " + std::to_string(order) + " x " + std::to_string(intervals), s});
    }
  for (double tol : {1e-8, 1e-10}) {
    ArcLengthSettings s;
    s.tolerance = tol;
    char text[48];
    std::snprintf(text, sizeof text, "tol %.0e, newton-bisection", tol);
    list.push_back({"adaptive-gauss", text, s});
  }
  for (int order : {4, 16}) {
    ArcLengthSettings s;
    s.gauss_order = order;
    list.push_back({"adaptive-gauss", "tol 1e-13, order " + std::to_string(order) + ", newton-bisection", s});
  }
  for (RootFinder finder :
       {RootFinder::Bisection, RootFinder::Newton, RootFinder::Secant, RootFinder::NewtonBisection}) {
    ArcLengthSettings s;  // the default tolerance 1e-13, order 8
    s.root_finder = finder;
    const bool is_default = finder == RootFinder::NewtonBisection;
    list.push_back({"adaptive-gauss", "tol 1e-13, " + to_string(finder) + (is_default ? " **(default)**" : ""), s});
  }
  return list;
}

// ---------------------------------------------------------------------------------------------
// Measurements.

constexpr int kSGrid = 20000;  // 20,001 evenly spaced s (and params) in [0, L]
constexpr int kFrames = 600;   // 20 s at 30 fps
// Reference resolution: kReferenceOrder x kReferencePieces, checked against kCheckOrder x
// kCheckPieces (reference_arc_length.h says why those).

// A camera at constant speed for 20 s at 30 fps: s_k = L k / 600 with the method's own L, as
// CameraPath does, and every frame should travel L_ref / 600.
FrameTargets constant_speed_frames(double L, double L_ref) {
  FrameTargets frames;
  for (int k = 0; k <= kFrames; ++k) frames.s.push_back(k == kFrames ? L : L * k / kFrames);
  frames.intended.assign(kFrames, L_ref / kFrames);
  frames.mean_step = L_ref / kFrames;
  return frames;
}

struct Measurement {
  size_t table_size = 0;
  double length_error = 0;                 // (length() - L_ref) / L_ref, signed
  double inverse_error = 0;                // max |s_ref(param_at(s)) - s| / L_ref
  double forward_error = 0;                // max |s_at(param) - s_ref(param)| / L_ref
  double speed_error = 0;                  // max |travelled - L_ref/600| / (L_ref/600)
  double build_ms = 0, build_wall_ms = 0;  // CPU time; wall clock
  double query_ns = 0, query_wall_ns = 0;  // param_at
};

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Seconds per call of `work`, by the wall clock (std::chrono) and by this process's CPU time
// (std::clock, which leaves out time other jobs on a shared machine hold the core).
struct Timing {
  double wall = HUGE_VAL, cpu = HUGE_VAL;
};

// Fastest of 7 rounds, each repeating `work` until at least `round_s` wall seconds have passed:
// the minimum, because other jobs on a shared machine only ever add time.
template <class F>
Timing time_per_call(F&& work, double round_s) {
  Timing best;
  for (int r = 0; r < 7; ++r) {
    long calls = 0;
    const auto start = std::chrono::steady_clock::now();
    const std::clock_t cpu_start = std::clock();
    double elapsed = 0;
    do {
      work();
      ++calls;
      elapsed = seconds_since(start);
    } while (elapsed < round_s);
    const double cpu = double(std::clock() - cpu_start) / CLOCKS_PER_SEC;
    best.wall = std::min(best.wall, elapsed / double(calls));
    best.cpu = std::min(best.cpu, cpu / double(calls));
  }
  return best;
}

volatile double g_sink = 0;  // keeps timed results observable so the optimizer cannot drop them

Measurement measure(const TestPath& path, const ReferenceArcLength& ref, const ArcLengthSettings& settings) {
  Measurement r;
  const auto arc = make_arc_length(path.curve, settings);
  const double L_ref = ref.length(), L = arc->length();
  r.table_size = arc->table_size();
  r.length_error = (L - L_ref) / L_ref;
  r.inverse_error = worst_inverse_error(*arc, ref, kSGrid);
  for (int k = 0; k <= kSGrid; ++k) {
    const double param = k == kSGrid ? path.curve.param_end() : path.curve.param_end() * k / kSGrid;
    r.forward_error = std::max(r.forward_error, std::abs(arc->s_at(param) - ref.s_at(param)) / L_ref);
  }
  r.speed_error = worst_frame_speed_error(*arc, ref, constant_speed_frames(L, L_ref));
  const Timing build =
      time_per_call([&] { g_sink = g_sink + double(make_arc_length(path.curve, settings)->table_size()); }, 0.01);
  r.build_ms = 1e3 * build.cpu;
  r.build_wall_ms = 1e3 * build.wall;
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> uniform(0, L);
  std::vector<double> queries(4096);
  for (double& q : queries) q = uniform(rng);
  const Timing per_batch = time_per_call(
      [&] {
        double sum = 0;
        for (double q : queries) sum += arc->param_at(q);
        g_sink = g_sink + sum;
      },
      0.005);
  r.query_ns = 1e9 * per_batch.cpu / double(queries.size());
  r.query_wall_ns = 1e9 * per_batch.wall / double(queries.size());
  return r;
}

std::string sci(double x) {
  if (x == 0) return "0";
  char text[32];
  std::snprintf(text, sizeof text, "%.1e", x);
  return text;
}

std::string fixed_3(double x) {
  char text[32];
  std::snprintf(text, sizeof text, x >= 100 ? "%.0f" : x >= 10 ? "%.1f" : x >= 1 ? "%.2f" : "%.3f", x);
  return text;
}

std::string percent(double fraction) {
  const double p = 100 * fraction;
  if (p == 0) return "0";
  char text[32];
  if (p >= 0.1) std::snprintf(text, sizeof text, "%.3g", p);
  else std::snprintf(text, sizeof text, "%.1e", p);
  return text;
}

// Reference sanity: closed form where there is one, and two resolutions against each other.
void print_reference_check(const TestPath& path, const ReferenceArcLength& ref) {
  const ReferenceArcLength fine(path.curve, kCheckOrder, kCheckPieces);
  double diff = 0, closed = 0;
  for (int k = 0; k <= kSGrid; ++k) {
    const double param = path.curve.param_end() * k / kSGrid;
    diff = std::max(diff, std::abs(ref.s_at(param) - fine.s_at(param)));
    if (path.closed_s) closed = std::max(closed, std::abs(ref.s_at(param) - path.closed_s(param)));
  }
  std::printf("| %s | %d | %.10g | %s | %s | %s |\n", path.name.c_str(), path.curve.segment_count(), ref.length(),
              sci(std::abs(fine.length() - ref.length()) / ref.length()).c_str(), sci(diff / ref.length()).c_str(),
              path.closed_length ? (sci(std::abs(ref.length() - *path.closed_length) / *path.closed_length) +
                                    ", s(u): " + sci(closed / ref.length()))
                                       .c_str()
                                 : "-");
}

// The spacing pattern of (c) repeated `repeats` times with random turn directions: how much the
// measured speed error of a 200-entry chord table depends on the exact geometry.
MotionCurve random_uneven_curve(std::mt19937& rng, int repeats) {
  const double spacing[] = {0.1, 10, 0.3, 25, 1, 40};
  std::normal_distribution<double> normal;
  std::vector<KnotSpec> knots{{{0, 0, 0}, {}, {}}};
  for (int r = 0; r < repeats; ++r)
    for (double d : spacing) {
      dvec3 direction{normal(rng), normal(rng), normal(rng)};
      direction /= std::sqrt(direction.x * direction.x + direction.y * direction.y + direction.z * direction.z);
      knots.push_back({knots.back().p + d * direction, {}, {}});
    }
  return MotionCurve::from_knots(knots, TangentRule::Centripetal, false).value();
}

double frame_speed_error(const MotionCurve& curve, const ReferenceArcLength& ref, const ArcLengthSettings& settings) {
  const auto arc = make_arc_length(curve, settings);
  return worst_frame_speed_error(*arc, ref, constant_speed_frames(arc->length(), ref.length()));
}

void print_sensitivity() {
  constexpr int kTrials = 100;
  ArcLengthSettings table200, table10000;
  table200.method = table10000.method = ArcLengthMethod::ChordTable;
  table200.chord_samples = 200;
  table10000.chord_samples = 10000;
  const ArcLengthSettings defaults;
  std::printf("### Sensitivity: the spacing pattern of (c) with random turns\n\n");
  std::printf(
      "%d random paths per row: the knot spacings 0.1, 10, 0.3, 25, 1, 40 repeated, each step in a random "
      "direction (seed 3), centripetal. Max per-frame speed error (600 frames), median / 90th percentile / "
      "worst over the paths; last column: the default's worst max \\|s(u(s)) - s\\| / L over 2,001 s per path.\n\n",
      kTrials);
  std::printf(
      "| pattern repeats | segments | chord-table 200, linear | chord-table 10000, linear | adaptive-gauss default "
      "| default s error |\n");
  std::printf("|---:|---:|---|---|---|---:|\n");
  std::mt19937 rng(3);
  for (int repeats : {1, 2, 4}) {
    std::vector<double> coarse, fine, exact;
    double s_error = 0;
    for (int trial = 0; trial < kTrials; ++trial) {
      const MotionCurve curve = random_uneven_curve(rng, repeats);
      const ReferenceArcLength ref(curve, kReferenceOrder, 256);
      coarse.push_back(frame_speed_error(curve, ref, table200));
      fine.push_back(frame_speed_error(curve, ref, table10000));
      exact.push_back(frame_speed_error(curve, ref, defaults));
      const auto arc = make_arc_length(curve, defaults);
      for (int k = 0; k <= 2000; ++k) {
        const double s = arc->length() * k / 2000;
        s_error = std::max(s_error, std::abs(ref.s_at(arc->param_at(s)) - s) / ref.length());
      }
    }
    auto summary = [](std::vector<double> v) {
      std::sort(v.begin(), v.end());
      return percent(v[v.size() / 2]) + " / " + percent(v[v.size() * 9 / 10]) + " / " + percent(v.back()) + " %";
    };
    std::printf("| %d | %d | %s | %s | %s | %s |\n", repeats, 6 * repeats, summary(coarse).c_str(),
                summary(fine).c_str(), summary(exact).c_str(), sci(s_error).c_str());
  }
  std::printf("\n");
}

void write_path_file(const char* file_name) {
  std::FILE* out = std::fopen(file_name, "w");
  if (!out) {
    std::fprintf(stderr, "arc_length_accuracy: %s: cannot open for writing: %s\n", file_name, std::strerror(errno));
    std::exit(2);
  }
  std::fprintf(out, "{\"duration\": 100, \"curve\": {\"type\": \"centripetal\", \"points\": [");
  const auto knots = random_knots(1000);
  for (size_t i = 0; i < knots.size(); ++i)
    std::fprintf(out, "%s[%.17g, %.17g, %.17g]", i ? ",\n  " : "\n  ", knots[i].p.x, knots[i].p.y, knots[i].p.z);
  std::fprintf(out, "\n]}}\n");
  if (std::fclose(out) != 0) {
    std::fprintf(stderr, "arc_length_accuracy: %s: write failed\n", file_name);
    std::exit(1);
  }
}

// The 1, 5 and 15 minute load averages, to record how busy the shared machine was.
std::string load_average() {
  std::ifstream in("/proc/loadavg");
  std::string one, five, fifteen;
  if (!(in >> one >> five >> fifteen)) return "unknown";
  return one + ", " + five + ", " + fifteen;
}

}  // namespace

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--write-path") == 0 && i + 1 < argc) {
      write_path_file(argv[++i]);
      return 0;
    } else {
      std::fprintf(stderr,
                   "arc_length_accuracy: unknown argument '%s' (usage: arc_length_accuracy [--write-path FILE])\n",
                   argv[i]);
      return 2;
    }
  }
  const auto start = std::chrono::steady_clock::now();
  const std::string load_at_start = load_average();
  std::vector<double> wall_over_cpu;
  const std::vector<TestPath> paths{straight_path(), helix_path(), uneven_path(), random_path(), stop_path()};
  std::vector<ReferenceArcLength> refs;
  for (const auto& path : paths) refs.emplace_back(path.curve, kReferenceOrder, kReferencePieces);

  std::printf("### Paths and reference\n\n");
  std::printf(
      "Reference: composite Gauss-Legendre, %d points on %d equal pieces per segment (own nodes and "
      "Hermite derivative). Checked against %d points on %d pieces, and against the closed form on (a) and (e).\n\n",
      kReferenceOrder, kReferencePieces, kCheckOrder, kCheckPieces);
  std::printf("| path | segments | L_ref | length vs check | max \\|s_ref - s_fine\\| / L | vs closed form |\n");
  std::printf("|---|---:|---:|---:|---:|---|\n");
  for (size_t p = 0; p < paths.size(); ++p) print_reference_check(paths[p], refs[p]);
  std::printf("\n");
  for (const auto& path : paths) std::printf("- %s: %s.\n", path.name.c_str(), path.description.c_str());
  std::printf("\n");

  const auto list = configs();
  for (size_t p = 0; p < paths.size(); ++p) {
    std::printf("### %s\n\n", paths[p].name.c_str());
    std::printf(
        "| method | setting | entries | length err | max \\|s(u(s)) - s\\| / L | max \\|s_at - s\\| / L | "
        "max frame speed err %% | build ms | param_at ns |\n");
    std::printf("|---|---|---:|---:|---:|---:|---:|---:|---:|\n");
    for (const auto& config : list) {
      const Measurement r = measure(paths[p], refs[p], config.settings);
      std::printf("| %s | %s | %zu | %s | %s | %s | %s | %s | %.0f |\n", config.method.c_str(), config.setting.c_str(),
                  r.table_size, sci(r.length_error).c_str(), sci(r.inverse_error).c_str(), sci(r.forward_error).c_str(),
                  percent(r.speed_error).c_str(), fixed_3(r.build_ms).c_str(), r.query_ns);
      std::fflush(stdout);
      if (r.query_ns > 0) wall_over_cpu.push_back(r.query_wall_ns / r.query_ns);
      if (r.build_ms > 0) wall_over_cpu.push_back(r.build_wall_ms / r.build_ms);
    }
    std::printf("\n");
  }
  print_sensitivity();
  std::sort(wall_over_cpu.begin(), wall_over_cpu.end());
  std::printf(
      "Timings are process CPU time (std::clock), fastest of 7 rounds; the wall clock (std::chrono) "
      "of the same rounds was %.2f times that in the median (%.2f to %.2f). Load average at start: %s; "
      "at end: %s. Total run time: %.1f s.\n",
      wall_over_cpu[wall_over_cpu.size() / 2], wall_over_cpu.front(), wall_over_cpu.back(), load_at_start.c_str(),
      load_average().c_str(), seconds_since(start));
  return 0;
}
