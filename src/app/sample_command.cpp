// `flythrough sample PATH.json [--steps N | --fps F] [--format csv|json] [--arc-length SPEC]`: prints
// the camera at the render frame grid or at N + 1 evenly spaced times, one row per time.
// `--compare-methods` prints instead the arc-length methods measured on this path
// (motion/method_comparison.h), the path's own method among them.
#include "app/arc_length_option.h"
#include "app/command.h"
#include "app/exit_codes.h"
#include "app/input_kind.h"
#include "app/option_checks.h"
#include "app/path_loading.h"
#include "app/render_inputs.h"
#include "app/sample_output.h"

#include "motion/arc_length_spec.h"
#include "motion/camera_path.h"
#include "motion/method_comparison.h"
#include "motion/method_comparison_format.h"

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <optional>

namespace flythrough {

namespace {

struct SampleOptions {
  std::string path_file;
  std::optional<int> steps;
  std::optional<double> fps;
  std::string format = "csv";
  std::string arc_length;
  bool compare_methods = false;
};

// The notes' list, with the path's own method added where it is not one of them.
int run_comparison(const PathSpec& spec, bool json) {
  std::vector<ArcLengthSettings> methods = default_comparison_methods();
  const std::string own = describe(spec.arc_length);
  if (std::none_of(methods.begin(), methods.end(), [&](const auto& m) { return describe(m) == own; }))
    methods.push_back(spec.arc_length);
  const Result<MethodComparison> table = compare_methods(spec, methods);
  if (!table) {  // unreachable: spec is that of a path that built
    std::cerr << "flythrough: " << table.error().message() << "\n";
    return kExitBadInput;
  }
  const std::string text = json ? comparison_json(*table) : comparison_text(*table);
  if (std::fputs(text.c_str(), stdout) < 0 || std::fflush(stdout) != 0) {
    std::cerr << "flythrough: sample: cannot write to standard output\n";
    return kExitRuntime;
  }
  return kExitOk;
}

int run_sample(const SampleOptions& options) {
  if (Status kind = expect_input(options.path_file, probe_input(options.path_file), kExpectPath); !kind) {
    std::cerr << "flythrough: " << kind.error().message() << "\n";
    return kExitBadInput;
  }
  const auto arc_length = parse_arc_length_option(options.arc_length);
  if (!arc_length) {
    std::cerr << "flythrough: " << arc_length.error().message() << "\n";
    return kExitBadInput;
  }
  auto path = load_camera_path(options.path_file, *arc_length);
  if (!path) {
    std::cerr << "flythrough: " << path.error().message() << "\n";
    return kExitBadInput;
  }
  if (options.compare_methods) return run_comparison(path->spec(), options.format == "json");
  SampleTimes times;
  if (options.steps) {
    times = step_sample_times(path->duration(), *options.steps);
  } else {
    const double fps = options.fps.value_or(path->fps());
    // The render grid's limit (kMaxFrames) holds here too: a clear exit 2, not an allocation failure.
    if (const Result<int> count = checked_frame_count(*path, fps, options.path_file); !count) {
      std::cerr << "flythrough: " << count.error().message() << "\n";
      return kExitBadInput;
    }
    times = grid_sample_times(path->duration(), fps, path->closed());
  }
  const SampleFormat format = options.format == "json" ? SampleFormat::Json : SampleFormat::Csv;
  if (Status written = write_samples(*path, times, format, stdout); !written) {
    std::cerr << "flythrough: " << written.error().message() << "\n";
    return kExitRuntime;
  }
  return kExitOk;
}

}  // namespace

void add_sample_command(CLI::App& app, Command& command) {
  auto options = std::make_shared<SampleOptions>();
  CLI::App* sub =
      app.add_subcommand("sample", "Print the camera (time, arc length, position, frame, fov) along a path");
  sub->formatter(std::make_shared<UsageLine>("flythrough sample PATH [--steps N | --fps F] [--format csv|json]"));
  sub->add_option("path", options->path_file, "Camera path file (format v1)")->required();
  auto* steps =
      sub->add_option("--steps", options->steps, "N + 1 rows at t = duration * k / N")->check(integer_in(1, 1 << 30));
  auto* fps = sub->add_option("--fps", options->fps, "Frame rate of the render frame grid (default: the path's fps)")
                  ->check(fps_number());
  steps->excludes(fps);
  sub->add_option("--format", options->format, "Output format")->check(CLI::IsMember({"csv", "json"}));
  sub->add_option("--arc-length", options->arc_length, kArcLengthOptionHelp);
  auto* compare = sub->add_flag("--compare-methods", options->compare_methods,
                                "Instead of samples, measure every arc-length method on this path and its frame grid "
                                "(table or --format json)");
  compare->excludes(steps);
  compare->excludes(fps);
  add_examples(sub, {{"flythrough sample my.json --steps 10", "11 rows of CSV: t, s, position, frame, fov"},
                     {"flythrough sample my.json --fps 30 --format json", "one row per frame of the render grid"},
                     {"flythrough sample my.json --compare-methods", "every arc-length method's error and cost"}});
  sub->callback([&command, options] { command.run = [options] { return run_sample(*options); }; });
}

}  // namespace flythrough
