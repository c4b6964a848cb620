// `flythrough sample PATH.json [--steps N | --fps F] [--format csv|json]`: prints the camera at the
// render frame grid or at N + 1 evenly spaced times, one row per time.
#include "app/command.h"
#include "app/exit_codes.h"
#include "app/input_kind.h"
#include "app/option_checks.h"
#include "app/path_loading.h"
#include "app/sample_output.h"

#include "motion/camera_path.h"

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
};

int run_sample(const SampleOptions& options) {
  if (Status kind = expect_input(options.path_file, probe_input(options.path_file), kExpectPath); !kind) {
    std::cerr << "flythrough: " << kind.error().message() << "\n";
    return kExitBadInput;
  }
  auto path = load_camera_path(options.path_file);
  if (!path) {
    std::cerr << "flythrough: " << path.error().message() << "\n";
    return kExitBadInput;
  }
  std::vector<double> times;
  if (options.steps) {
    times = step_times(path->duration(), *options.steps);
  } else {
    const double fps = options.fps.value_or(path->fps());
    times = frame_times(path->duration(), fps, path->closed());
  }
  const SampleFormat format = options.format == "json" ? SampleFormat::Json : SampleFormat::Csv;
  if (!write_samples(*path, times, format, stdout)) {
    std::cerr << "flythrough: sample: cannot write to standard output\n";
    return kExitRuntime;
  }
  return kExitOk;
}

}  // namespace

void add_sample_command(CLI::App& app, Command& command) {
  auto options = std::make_shared<SampleOptions>();
  CLI::App* sub = app.add_subcommand("sample", "Print the camera (time, arc length, position, frame, fov) along a path");
  sub->formatter(std::make_shared<UsageLine>("flythrough sample PATH [--steps N | --fps F] [--format csv|json]"));
  sub->add_option("path", options->path_file, "Camera path file (format v1)")->required();
  auto* steps = sub->add_option("--steps", options->steps, "N + 1 rows at t = duration * k / N")
                    ->check(integer_in(1, 1 << 30));
  auto* fps = sub->add_option("--fps", options->fps, "Frame rate of the render frame grid (default: the path's fps)")
                  ->check(positive_number());
  steps->excludes(fps);
  sub->add_option("--format", options->format, "Output format")
      ->check(CLI::IsMember({"csv", "json"}));
  sub->callback([&command, options] { command.run = [options] { return run_sample(*options); }; });
}

}  // namespace flythrough
