// `flythrough check [SCENE] [PATH]`: is the move good? Per frame of the render grid the motion (speed,
// acceleration, jerk, angular velocity and acceleration, fov rate, from the path's analytic derivatives),
// the clearance and the coverage; per inner knot and ease point the acceleration jump; and the findings
// (collision, near-clip, empty-view, and the --max-* limits). The inputs are render's (camera_options.h,
// render_inputs.h). Exit 0: no findings, 1: findings (or a runtime failure), 2: bad input. docs/check.md.
#include "app/camera_options.h"
#include "app/check_report.h"
#include "app/command.h"
#include "app/default_assets.h"
#include "app/exit_codes.h"
#include "app/frame_loop.h"
#include "app/option_checks.h"
#include "app/render_inputs.h"

#include "image/atomic_file.h"

#include <cstdio>
#include <iostream>

namespace flythrough {

namespace {

struct CheckOptions {
  CameraArguments camera;
  std::string frames;
  std::string format = "text";
  std::string csv;
  CheckLimits limits;
};

int bad_input(const Error& error) {
  std::cerr << "flythrough: " << error.message() << "\n";
  return kExitBadInput;
}

int write_out(const std::string& text) {
  if (std::fputs(text.c_str(), stdout) < 0 || std::fflush(stdout) != 0) {
    std::cerr << "flythrough: check: cannot write to standard output\n";
    return kExitRuntime;
  }
  return kExitOk;
}

int run_check(const CheckOptions& o) {
  auto arguments = check_camera_arguments(o.camera, CameraOptionsFor::Render);
  if (!arguments) return bad_input(arguments.error());
  if (!o.csv.empty())
    if (Status out = check_output_file(o.csv); !out) return bad_input(out.error());
  auto inputs = load_inputs(arguments->files, load_options(o.camera, *arguments));
  if (!inputs) return bad_input(inputs.error());
  auto frames = select_frames(o.frames, inputs->frame_count);
  if (!frames) return bad_input(frames.error());
  const double aspect = double(arguments->size.width) / arguments->size.height;
  auto check = check_inputs(*inputs, frames->to_vector(), aspect, /*full=*/true);
  if (!check) {
    std::cerr << "flythrough: check: " << check.error().message() << "\n";
    return kExitRuntime;
  }
  const CheckReport report = make_check_report(std::move(*check), inputs->path, inputs->fps, o.limits);
  const std::string& scene = inputs->files.scene_file;
  const CheckNames names{scene.empty() ? kDefaultSceneName : scene, inputs->path_name};
  if (!o.csv.empty())
    if (Status written = write_file_atomically(o.csv, check_csv(report)); !written) {
      std::cerr << "flythrough: " << written.error().message() << "\n";
      return kExitRuntime;
    }
  const int code = write_out(o.format == "json" ? check_json(report, names) : check_summary(report, names));
  if (code != kExitOk) return code;
  return report.findings.empty() ? kExitOk : kExitRuntime;  // 1: findings, as compare and verify say it
}

}  // namespace

void add_check_limit_options(CLI::App* sub, CheckLimits& l) {
  sub->add_option("--max-acceleration-jump", l.max_acceleration_jump,
                  "seam: an acceleration jump at a knot or ease point above this, units/s^2 (default: not checked)")
      ->check(positive_number());
  sub->add_option("--max-jerk", l.max_jerk, "jerk: |p'''| above this, units/s^3 (default: not checked)")
      ->check(positive_number());
  sub->add_option("--max-angular-velocity", l.max_angular_velocity,
                  "angular-velocity: the camera frame turning faster than this, deg/s (default: not checked)")
      ->check(positive_number());
  sub->add_option("--max-angular-acceleration", l.max_angular_acceleration,
                  "angular-acceleration: above this, deg/s^2 (default: not checked)")
      ->check(positive_number());
  sub->add_option("--min-coverage", l.min_coverage,
                  "empty-view: a frame whose share of pixels showing geometry is below this, 0..1")
      ->check(number_in(0, 1))
      ->capture_default_str();
}

void add_check_command(CLI::App& app, Command& command) {
  auto o = std::make_shared<CheckOptions>();
  CLI::App* sub = app.add_subcommand(
      "check", "Check the move before rendering: motion, clearance, collisions, near clip and coverage per frame");
  sub->formatter(std::make_shared<UsageLine>("flythrough check [SCENE] [PATH] [--format text|json] [--csv FILE]"));
  add_camera_options(sub, o->camera, CameraOptionsFor::Render);
  in_option_group(sub, "Report (docs/check.md)", [&] {
    sub->add_option("--frames", o->frames, "Frames to check: N, A-B, A-B:STEP, comma lists (default: all)")
        ->check(non_empty("leave --frames out to check every frame"));
    sub->add_option("--format", o->format, "Standard output: the summary (text) or the whole document (json)")
        ->check(CLI::IsMember({"text", "json"}))
        ->capture_default_str();
    sub->add_option("--csv", o->csv, "Also write the per-frame table to FILE")
        ->check(non_empty("leave --csv out for no table"));
    add_check_limit_options(sub, o->limits);
  });
  add_examples(sub, {{"flythrough check", "the embedded default fly-through: summary and findings"},
                     {"flythrough check model.glb my.json --format json", "the whole report, docs/check.md's schema"},
                     {"flythrough check model.glb my.json --max-angular-velocity 90 --csv frames.csv",
                      "also flag fast turns; the per-frame table in frames.csv"}});
  sub->callback([&command, o] { command.run = [o] { return run_check(*o); }; });
}

}  // namespace flythrough
