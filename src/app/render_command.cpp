// `flythrough render [SCENE] [PATH] -o OUTDIR ...`: the main job. Renders the fly-through offscreen
// to OUTDIR/frame_NNNNN.png plus OUTDIR/cameras.json: inputs are resolved as `view` resolves them
// (render_inputs.h), then the offscreen frame loop (frame_loop.h) draws and reads back while encoder
// threads compress earlier frames (png_frame_sink.h), fed through a bounded queue. `-o OUT.mp4`
// (.mkv, .mov, .webm) makes a video instead, with OUT.cameras.json beside it (video_frame_sink.h).
// This file registers the options and runs the plan; the checks before GL are render_plan.h's, the
// files beside the frames render_output_folder.h's.
#include "app/cameras_json.h"
#include "app/check_report.h"
#include "app/coco_annotations.h"
#include "app/command.h"
#include "app/dataset_render.h"
#include "app/default_assets.h"
#include "app/exit_codes.h"
#include "app/frame_files.h"
#include "app/frame_loop.h"
#include "app/lighting_options.h"
#include "app/option_checks.h"
#include "app/png_frame_sink.h"
#include "app/progress.h"
#include "app/render_inputs.h"
#include "app/render_job.h"
#include "app/render_output_folder.h"
#include "app/render_plan.h"
#include "app/signals.h"
#include "app/video_frame_sink.h"
#include "app/video_output.h"

#include "image/atomic_file.h"
#include "image/frame_writer.h"
#include "render/frame_view.h"
#include "render/gl_context.h"
#include "render/render_target.h"
#include "render/scene_renderer.h"
#include "scene/lighting_notes.h"

#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>

namespace flythrough {

namespace {

namespace fs = std::filesystem;

// The last line of a successful render; scripts read its first part, `N frames in T s (F fps)`.
void print_summary(const FrameWriter& writer, unsigned long long written, double seconds, size_t frames,
                   const FrameLoopTimes& loop, const PngFrameSink& sink) {
  const auto per_frame = [&](double s) { return frames == 0 ? 0.0 : 1000 * s / double(frames); };
  char line[320];
  std::snprintf(line, sizeof line,
                "flythrough: %llu frames in %.2f s (%.1f fps); GL thread ms/frame: draw %.1f, readback %.1f, "
                "to RGB %.1f, waiting for encoders %.1f (%d encoder threads)\n",
                static_cast<unsigned long long>(written), seconds, seconds > 0 ? double(written) / seconds : 0.0,
                per_frame(loop.draw_seconds), per_frame(loop.readback_seconds), per_frame(sink.convert_seconds()),
                per_frame(sink.queue_seconds()), writer.threads());
  std::cerr << line;
}

// The exit code of a finished loop: a failure first, then a signal.
int finish_code(const Status& outcome, int signal, unsigned long long written) {
  if (!outcome) {
    std::cerr << "flythrough: " << outcome.error().message() << "\n";
    return kExitRuntime;
  }
  if (signal != SIGINT && signal != SIGTERM) return kExitOk;
  std::cerr << "flythrough: " << (signal == SIGINT ? "interrupted" : "terminated") << "; " << written
            << " complete frames kept (resume with --skip-existing)\n";
  return signal == SIGINT ? kExitInterrupted : kExitTerminated;
}

RendererOptions renderer_options_for(const RenderOptions& options, const RenderPlan& plan) {
  RendererOptions result = renderer_options(options.camera, plan.arguments, plan.lighting);
  // EXR color: linear light before tone mapping.
  result.linear_output = plan.dataset.spec.format == ImageFormat::Exr;
  return result;
}

// Once per run, where the frames are about to be drawn: the environment's prefiltering, and why
// metals may come out black without one.
void log_lighting(const RenderPlan& plan) {
  const std::string& scene_file = plan.inputs.files.scene_file;
  if (const auto& env = plan.lighting.environment) {
    char line[160];
    std::snprintf(line, sizeof line, "%d levels from %dx%d prefiltered in %.2f s (%.2f s of CPU)",
                  int(env->levels.size()), env->levels[0].width, env->levels[0].height, env->seconds, env->cpu_seconds);
    std::cerr << "flythrough: environment " << quoted(env->name) << ": " << line << "\n";
    if (env->sun)
      std::cerr << "flythrough: environment " << quoted(env->name) << ": " << describe_sun(*env->sun) << "\n";
  }
  auto note = metal_without_environment_note(plan.inputs.scene);
  if (note && !plan.lighting.environment)
    std::cerr << "flythrough: note: " << (scene_file.empty() ? kDefaultSceneName : scene_file) << ": " << *note << "\n";
}

// Draws `frames` offscreen into OUTDIR; GL failures are runtime (exit 1): another machine or a retry
// may succeed.
int render_offscreen(const RenderOptions& options, const RenderPlan& plan, const std::vector<int>& frames) {
  if (options.deterministic) pin_llvmpipe_cpu();  // llvmpipe reads these once, as the context starts
  OffscreenContextOptions context_options;
  context_options.backend = options.backend;
  auto context = create_offscreen_context(context_options);
  if (!context) {
    std::cerr << "flythrough: " << context.error().message() << "\n";
    return kExitRuntime;
  }
  const bool exr = plan.dataset.spec.format == ImageFormat::Exr;
  auto renderer = SceneRenderer::create(**context, plan.inputs.scene, renderer_options_for(options, plan));
  if (!renderer) {
    std::cerr << "flythrough: " << renderer.error().message() << "\n";
    return kExitRuntime;
  }
  const ImageSize size = plan.arguments.size;
  auto target = RenderTarget::create(**context, frame_target(size.width, size.height, options.camera.samples));
  if (!target) {
    std::cerr << "flythrough: " << target.error().message() << "\n";
    return kExitRuntime;
  }
  const int total = plan.inputs.frame_count;
  if (!options.camera.quiet) {
    std::cerr << "flythrough: " << (*context)->renderer_string() << " via " << (*context)->backend() << ", "
              << size.width << "x" << size.height << ", " << target->samples() << "x MSAA, " << frames.size() << " of "
              << total << " frames to render\n";
    log_lighting(plan);
  }

  if (plan.video)
    return render_to_video(*renderer, *target,
                           {plan.inputs.path, plan.inputs.fps, frames, total, options.out_dir, *plan.video,
                            options.camera.quiet, &plan.inputs.scene, &plan.inputs.animation});
  FrameWriterOptions writer_options;
  writer_options.threads = options.threads;
  FrameWriter writer(writer_options);
  Progress progress(static_cast<int>(frames.size()), options.camera.quiet);
  ImageFrameSink sink(options.out_dir, total, plan.arguments.background.transparent, writer, progress,
                      plan.dataset.spec.format, plan.dataset.spec.quality);
  auto pass_step =
      make_pass_step(**context, *renderer, plan.dataset,
                     {options.out_dir, total, size.width, size.height, options.camera.samples, &plan.inputs, &plan.job},
                     writer, progress);
  if (!pass_step) {
    std::cerr << "flythrough: " << pass_step.error().message() << "\n";
    return kExitRuntime;
  }
  const auto start = std::chrono::steady_clock::now();
  Status outcome;
  FrameLoopTimes loop_times;
  {
    auto times = run_frame_loop(*renderer, *target,
                                {plan.inputs.path, plan.inputs.fps, frames, &received_signal(), *pass_step, !exr,
                                 &plan.inputs.scene, &plan.inputs.animation},
                                sink);
    const Status written = writer.finish();
    if (!times) outcome = fail(times.error());
    else if (!written) outcome = fail(written.error());
    else loop_times = *times;
    progress.finish();
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  // Whole frames: the writer counts files, and a frame is a file per pass.
  const unsigned long long written = writer.counts().written / frame_files(plan.dataset.spec).size();
  const int code = finish_code(outcome, received_signal().load(), written);
  if (!options.camera.quiet && code == kExitOk)
    print_summary(writer, written, seconds, frames.size(), loop_times, sink);
  return code;
}

// A signal that arrived during start-up (loading, cameras.json): the handlers let the step in
// progress finish, so no partial temporary is left, and the render stops before the next one.
std::optional<int> stopped_during_startup() {
  const int signal = received_signal().load();
  if (signal != SIGINT && signal != SIGTERM) return std::nullopt;
  return finish_code({}, signal, 0);
}

int render_video_plan(const RenderOptions& options, const RenderPlan& plan) {
  if (plan.frames.empty()) {
    if (!options.camera.quiet)
      std::cerr << "flythrough: note: --frames " << one_line(options.frames) << " selects no frame of the "
                << plan.inputs.frame_count << " in this path; no video written\n";
    return kExitOk;
  }
  return render_offscreen(options, plan, plan.frames.to_vector());
}

// `flythrough check`'s collision and near-clip part on this run's frames, one warning line per finding
// kind (docs/check.md: its cost, a few percent of the render's); --no-check and --quiet leave it out.
void warn_about_geometry(const RenderOptions& options, const RenderPlan& plan) {
  if (options.no_check || options.camera.quiet || plan.frames.empty()) return;
  const ImageSize size = plan.arguments.size;
  const auto check = check_inputs(plan.inputs, plan.frames.to_vector(), double(size.width) / size.height, false);
  if (!check) {
    std::cerr << "flythrough: warning: check: " << check.error().message() << "\n";
    return;
  }
  for (const std::string& line : geometry_warnings(*check))
    std::cerr << "flythrough: warning: " << line << ": flythrough check for details\n";
}

// --annotations coco: the job's COCO file once every frame's part is there (this run made the last
// of them), else a note that another chunk or `verify` joins them (coco_annotations.h).
int join_annotations(const std::string& out_dir, bool quiet) {
  const auto joined = join_annotations_if_complete(out_dir);
  if (!joined) {
    std::cerr << "flythrough: " << joined.error().message() << "\n";
    return kExitRuntime;
  }
  if (!*joined && !quiet)
    std::cerr << "flythrough: note: " << one_line(out_dir) << ": frames of the job are still missing; "
              << "coco_instances.json is joined by the run that renders the last of them, or by flythrough verify\n";
  return kExitOk;
}

int run_render(const RenderOptions& options, const CommandHooks& hooks) {
  // The handlers go in before anything is written (the probe file, cameras.json, frames).
  SignalCapture capture;
  // Every check that can fail with exit 2 happens before any GL work.
  auto plan = plan_render(options);
  if (!plan) {
    std::cerr << "flythrough: " << plan.error().message() << "\n";
    return kExitBadInput;
  }
  if (hooks.render_startup) hooks.render_startup();
  if (const auto code = stopped_during_startup()) return *code;
  warn_about_geometry(options, *plan);
  // A video's poses are written once it is finished, for the frames it holds (video_output.h).
  if (plan->video) return render_video_plan(options, *plan);
  if (Status written = write_job_files(options.out_dir, *plan); !written) {
    std::cerr << "flythrough: " << written.error().message() << "\n";
    return kExitRuntime;
  }
  if (const auto code = stopped_during_startup()) return *code;
  const int total = plan->inputs.frame_count;
  if (plan->frames.empty()) {
    if (!options.camera.quiet)
      std::cerr << "flythrough: note: " << (plan->job.empty() ? "--frames " + one_line(options.frames) : "this chunk")
                << " selects no frame of the " << total << " in this path; nothing to render\n";
    return kExitOk;
  }
  report_stale_frames(options.out_dir, total, options.clean, options.camera.quiet);
  // A frame counts as done only if all its files are there and its color is whole and of this
  // render's size and layout (its header and end marker, image_header.h).
  const ImageSize size = plan->arguments.size;
  const int channels = plan->arguments.background.transparent ? 4 : 3;
  const std::vector<int> frames = drop_frames(plan->frames, [&](int k) {
    return options.skip_existing && frame_files_problem(options.out_dir, k, total, plan->dataset.spec, size.width,
                                                        size.height, channels, /*cheap=*/true)
                                        .empty();
  });
  const int code = render_offscreen(options, *plan, frames);
  return code == kExitOk && plan->dataset.spec.coco ? join_annotations(options.out_dir, options.camera.quiet) : code;
}

// The dataset options (docs/dataset.md); checked in plan_dataset, so bad values exit 2 before GL.
void add_dataset_options(CLI::App& sub, DatasetOptions& o) {
  sub.add_option("--format", o.output.format,
                 "Color frame format: png, jpeg, or exr (linear light before tone mapping, half float RGBA)")
      ->capture_default_str();
  sub.add_option("--quality", o.output.quality, "JPEG quality 1..100")
      ->check(integer_in(1, 100))
      ->capture_default_str();
  sub.add_option("--passes", o.output.passes,
                 "Files per frame, from color,depth,distance,normal,normal_camera,mask,id,semantic, flow,backward_flow "
                 "(color required)")
      ->capture_default_str();
  sub.add_option("--classes", o.classes, "The semantic pass's class table: classes with node-name patterns (JSON)")
      ->check(non_empty("leave --classes out without the semantic pass"));
  sub.add_option(
      "--annotations", o.output.annotations,
      "coco: write coco_instances.json (RLE masks, boxes from the id pass) and per-object boxes in cameras.json");
  sub.add_flag("--visibility", o.output.visibility,
               "With --annotations coco: each object's unoccluded box and visib_fract (one extra draw per object)");
  sub.add_option("--split", o.split, "Write transforms_train/_val/_test.json: e.g. train=0.8,val=0.1,test=0.1")
      ->check(non_empty("leave --split out for no split files"));
  sub.add_option("--split-seed", o.split_seed, "Seed of the --split assignment (docs/dataset.md states the rule)")
      ->check(integer_in(0, 2147483647))
      ->capture_default_str();
}

// Where the frames go and which: -o, --frames, resuming, the encoders and the GL backend.
void add_output_options(CLI::App* sub, RenderOptions& o) {
  sub->add_option("-o,--output", o.out_dir,
                  "Output folder (created if missing), or a video file: .mp4, .mkv, .mov, .webm")
      ->required();
  sub->add_option("--frames", o.frames, "Frames to render: N, A-B, A-B:STEP, comma lists (default: all)")
      ->check(non_empty("leave --frames out to render every frame"));
  sub->add_flag("--skip-existing", o.skip_existing,
                "Keep frames already in OUTDIR that are whole PNGs of this size (resume an interrupted render)");
  sub->add_flag(
      "--clean", o.clean,
      "Remove frame_NNNNN.png files past this path's last frame, left by an earlier longer render (nothing else)");
  // 256: past the cores of any machine this runs on; each thread holds a frame in flight (1280x720:
  // ~3.6 MB), and a thousand threads exhaust the process's thread limit on a default system.
  sub->add_option("--threads", o.threads, "PNG encoder threads, 0..256 (0, the default: one per core)")
      ->check(integer_in(0, 256));
  sub->add_option("--backend", o.backend, "Offscreen GL backend")
      ->check(CLI::IsMember({"osmesa", "egl"}))
      ->capture_default_str();
  sub->add_flag("--no-check", o.no_check,
                "Skip the collision and near-clip check before the first frame (flythrough check; docs/check.md)");
}

void add_farm_options(CLI::App* sub, RenderOptions& o) {
  sub->add_option(
      "--chunk", o.chunk,
      "Render part I of N (0-based) of the frame set, or auto: from SLURM_ARRAY_TASK_ID/COUNT or JOB_COMPLETION_INDEX");
  sub->add_option("--chunks", o.chunks, "Number of chunks for --chunk auto with JOB_COMPLETION_INDEX")
      ->check(integer_in(1, 1000000));
  sub->add_flag("--deterministic", o.deterministic,
                "Same pixels on every x86-64 CPU: pin llvmpipe to SSE4.1 code at 128-bit vectors");
}

}  // namespace

void add_render_command(CLI::App& app, Command& command) {
  auto o = std::make_shared<RenderOptions>();
  CLI::App* sub = app.add_subcommand(
      "render", "Render the fly-through offscreen to OUTDIR/frame_NNNNN.png and cameras.json, or to a video");
  sub->formatter(std::make_shared<UsageLine>("flythrough render [SCENE] [PATH] -o OUTDIR|OUT.mp4 [OPTIONS]"));
  add_camera_options(sub, o->camera, CameraOptionsFor::Render);
  in_option_group(sub, "Output", [&] { add_output_options(sub, *o); });
  in_option_group(sub, "Dataset (docs/dataset.md)", [&] { add_dataset_options(*sub, o->dataset); });
  in_option_group(sub, "Video (-o OUT.mp4; docs/video.md)", [&] { add_video_options(sub, o->video); });
  in_option_group(sub, "Render farm (docs/farm.md)", [&] { add_farm_options(sub, *o); });
  add_examples(sub, {{"flythrough render -o out", "the embedded default fly-through: PNG frames, cameras.json"},
                     {"flythrough render model.glb -o out", "an automatic orbit of your model, 12 s"},
                     {"flythrough render model.glb my.json -o tour.mp4", "your path as an H.264 video"},
                     {"flythrough render -o out --frames 0-900:30 --size 640x360", "every 30th frame, smaller"},
                     {"flythrough render model.glb my.json -o data --passes color,depth,mask --split train=0.9,val=0.1",
                      "a dataset: passes, poses, NeRF splits"},
                     {"flythrough render model.glb -o out --environment sky.hdr --background environment",
                      "lit by, and in front of, your HDR"}});
  sub->callback([&command, o] { command.run = [o, &command] { return run_render(*o, command.hooks); }; });
}

}  // namespace flythrough
