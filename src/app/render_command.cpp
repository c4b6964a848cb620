// `flythrough render [SCENE] [PATH] -o OUTDIR ...`: the main job. Renders the fly-through offscreen
// to OUTDIR/frame_NNNNN.png plus OUTDIR/cameras.json: inputs are resolved as `view` resolves them
// (render_inputs.h), then the offscreen frame loop (frame_loop.h) draws and reads back while encoder
// threads compress earlier frames (png_frame_sink.h), fed through a bounded queue. `-o OUT.mp4`
// (.mkv, .mov, .webm) makes a video instead, with OUT.cameras.json beside it (video_frame_sink.h).
#include "app/animation_option.h"
#include "app/arc_length_option.h"
#include "app/cameras_json.h"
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
#include <cstdlib>
#include <cstdio>
#include <filesystem>
#include <iostream>

namespace flythrough {

namespace {

namespace fs = std::filesystem;

struct RenderOptions {
  std::vector<std::string> inputs;
  std::string out_dir;
  std::string size = "1280x720";
  std::optional<double> fps;
  std::string frames;
  int samples = 4;
  std::string background = "grey";
  std::string arc_length;
  std::vector<std::string> animations;
  std::string backend = "osmesa";
  int scene_index = -1;
  std::string variant;
  float exposure = 1.0f;
  std::string shadows = "on";
  std::string point_shadows = "on";
  int threads = 0;
  bool skip_existing = false;
  bool clean = false;
  bool quiet = false;
  std::string chunk;
  std::optional<int> chunks;
  bool deterministic = false;
  bool allow_outside_links = false;
  DatasetOptions dataset;  // --format, --quality, --passes, --split, --split-seed
  VideoArguments video;
  std::string camera;  // --camera gltf:N|NAME
  LightingArguments lighting;
};

// Fails (exit 2) before any rendering when OUTDIR cannot be created or written.
Status prepare_output_folder(const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir))
    return fail(dir, "output folder", "cannot create: " + (ec ? ec.message() : "not a directory"));
  const Status probe = write_file_atomically((fs::path(dir) / ".flythrough-write-test").string(), "");
  if (!probe) return fail(dir, "output folder", "not writable: " + probe.error().what);
  fs::remove(fs::path(dir) / ".flythrough-write-test", ec);
  return {};
}

// Everything a render needs that can be checked without GL; every failure here is exit 2.
struct RenderPlan {
  CheckedArguments arguments;
  LoadedInputs inputs;
  std::vector<int> job;     // the job's frame set: --frames, or every frame
  std::vector<int> frames;  // this run's part of it (--chunk), before --skip-existing
  DatasetPlan dataset;
  std::optional<VideoSettings> video;  // -o OUT.mp4: the video's settings
  ResolvedLighting lighting;
};

// -o OUT.mp4: the options that make sense only for a folder of frames are refused, and the video
// settings checked, before anything is loaded.
Status check_video_render(const RenderOptions& o) {
  const auto refuse = [](const std::string& option, const std::string& why) {
    return fail("", option, "not with a video output: " + why);
  };
  if (!o.chunk.empty() || o.chunks)
    return refuse(o.chunk.empty() ? "--chunks" : "--chunk", "a video is made in one run; render the chunks into a folder, then `flythrough encode FOLDER -o OUT.mp4`");
  if (o.skip_existing) return refuse("--skip-existing", "an encoded video cannot be resumed; render a clip with --frames instead");
  if (o.clean) return refuse("--clean", "it removes frame files from an output folder");
  if (o.threads != 0) return refuse("--threads", "it sets PNG encoder threads (the video has one encoder thread of its own)");
  if (o.background == "transparent") return refuse("--background", "a video has no alpha channel; give a color, or render PNG frames");
  if (o.dataset.output.format != "png") return refuse("--format", "a video is its own format; render image frames into a folder");
  if (o.dataset.output.passes != "color") return refuse("--passes", "a video holds the color frames only; render the passes into a folder");
  if (!o.dataset.split.empty()) return refuse("--split", "dataset splits name image files; render into a folder");
  return prepare_video_output(o.out_dir);
}

Result<RenderPlan> plan_render(const RenderOptions& options) {
  const bool video = is_video_file(options.out_dir);
  if (const std::string given = video_option_given(options.video); !video && !given.empty())
    return fail("", given, "applies to a video output (-o OUT with " + video_extensions_text() + ")");
  if (video)
    if (Status fits = check_video_render(options); !fits) return fail(fits.error());
  auto arguments = check_arguments({options.inputs, options.size, options.background, false, options.arc_length});
  if (!arguments) return fail(arguments.error());
  arguments->files.gltf_camera = options.camera;
  const LoadOptions load{options.scene_index, options.fps, options.quiet, arguments->arc_length,
                         options.allow_outside_links, double(arguments->size.width) / arguments->size.height,
                         options.animations, options.variant};
  auto inputs = load_inputs(arguments->files, load);
  if (!inputs) return fail(inputs.error());
  auto lighting = resolve_lighting(options.lighting, arguments->background, path_file_environment(*inputs));
  if (!lighting) return fail(lighting.error());
  auto job = select_frames(options.frames, inputs->frame_count);
  if (!job) return fail(job.error());
  auto frames = frames_of_chunk(*job, {options.chunk, options.chunks, options.quiet});
  if (!frames) return fail(frames.error());
  auto dataset = plan_dataset(options.dataset, arguments->background.transparent, *inputs, *job);
  if (!dataset) return fail(dataset.error());
  std::optional<VideoSettings> settings;
  if (video) {
    auto checked = video_settings_for(options.out_dir, options.video, arguments->size, inputs->fps);
    if (!checked) return fail(checked.error());
    settings = *checked;
  } else if (Status folder = prepare_output_folder(options.out_dir); !folder) {
    return fail(folder.error());
  }
  return RenderPlan{std::move(*arguments), std::move(*inputs), std::move(*job), std::move(*frames), std::move(*dataset),
                    std::move(settings), std::move(*lighting)};
}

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
  RendererOptions renderer_options;
  renderer_options.background_srgb = plan.arguments.background.color;
  renderer_options.transparent = plan.arguments.background.transparent;
  renderer_options.exposure = options.exposure;
  apply_lighting(plan.lighting, renderer_options);
  // EXR color: linear light before tone mapping.
  renderer_options.linear_output = plan.dataset.spec.format == ImageFormat::Exr;
  renderer_options.shadows.enabled = options.shadows == "on";
  renderer_options.shadows.point_lights = options.point_shadows == "on";
  return renderer_options;
}

// Once per run, where the frames are about to be drawn: the environment's prefiltering, and why
// metals may come out black without one.
void log_lighting(const RenderPlan& plan) {
  const std::string& scene_file = plan.arguments.files.scene_file;
  if (const auto& env = plan.lighting.environment) {
    char line[160];
    std::snprintf(line, sizeof line, "%d levels from %dx%d prefiltered in %.2f s (%.2f s of CPU)",
                  int(env->levels.size()), env->levels[0].width, env->levels[0].height, env->seconds,
                  env->cpu_seconds);
    std::cerr << "flythrough: environment " << quoted(env->name) << ": " << line << "\n";
    if (env->sun) std::cerr << "flythrough: environment " << quoted(env->name) << ": " << describe_sun(*env->sun) << "\n";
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
  auto target = RenderTarget::create(**context, frame_target(size.width, size.height, options.samples));
  if (!target) {
    std::cerr << "flythrough: " << target.error().message() << "\n";
    return kExitRuntime;
  }
  const int total = plan.inputs.frame_count;
  if (!options.quiet) {
    std::cerr << "flythrough: " << (*context)->renderer_string() << " via " << (*context)->backend() << ", "
              << size.width << "x" << size.height << ", " << target->samples() << "x MSAA, "
              << frames.size() << " of " << total << " frames to render\n";
    log_lighting(plan);
  }

  if (plan.video)
    return render_to_video(*renderer, *target,
                           {plan.inputs.path, plan.inputs.fps, frames, total, options.out_dir, *plan.video, options.quiet,
                            &plan.inputs.scene, &plan.inputs.animation});
  FrameWriterOptions writer_options;
  writer_options.threads = options.threads;
  FrameWriter writer(writer_options);
  Progress progress(static_cast<int>(frames.size()), options.quiet);
  ImageFrameSink sink(options.out_dir, total, plan.arguments.background.transparent, writer, progress,
                      plan.dataset.spec.format, plan.dataset.spec.quality);
  auto pass_step = make_pass_step(**context, *renderer, plan.dataset,
                                  {options.out_dir, total, size.width, size.height, options.samples}, writer, progress);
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
  if (!options.quiet && code == kExitOk) print_summary(writer, written, seconds, frames.size(), loop_times, sink);
  return code;
}

// sequence.json and cameras.json describe the whole job, not this chunk: every chunk writes the
// same bytes, atomically, so any of them may finish last.
Status write_job_files(const std::string& out_dir, const RenderPlan& plan) {
  const ImageSize size = plan.arguments.size;
  SequenceRecord fresh = job_record(plan.inputs, plan.job, plan.arguments);
  fresh.format = plan.dataset.spec.format_name();
  fresh.passes = plan.dataset.spec.pass_names();
  const SequenceRecord record = recorded_job(out_dir, fresh);
  const Status sequence = write_file_atomically((fs::path(out_dir) / "sequence.json").string(), sequence_json(record));
  if (!sequence) return sequence;
  auto job = record_frames(record);
  if (!job) return fail(job.error());
  const Status cameras = write_file_atomically(
      (fs::path(out_dir) / "cameras.json").string(),
      cameras_json(plan.inputs.path, plan.inputs.fps, size.width, size.height, *job, plan.inputs.frame_count,
                   dataset_fields(plan.dataset, plan.inputs.scene)));
  if (!cameras) return cameras;
  return write_split_files(out_dir, plan.dataset, plan.inputs, size.width, size.height, *job);
}

// Frames past this path's grid, left by an earlier render of a longer path: --clean removes them,
// otherwise a warning names them (a dataset loader would pick them up with the new ones).
void report_stale_frames(const RenderOptions& options, int total) {
  if (options.clean) {
    const int removed = remove_frames_past_the_grid(options.out_dir, total);
    if (removed > 0 && !options.quiet)
      std::cerr << "flythrough: " << one_line(options.out_dir) << ": removed " << removed
                << " frames left from an earlier render (--clean)\n";
    return;
  }
  const auto stale = frames_past_the_grid(options.out_dir, total);
  if (!stale.empty() && !options.quiet)
    std::cerr << "flythrough: warning: " << one_line(options.out_dir) << ": frames " << frame_ranges(stale)
              << " are left from an earlier render (this path has " << total << " frames; --clean removes them)\n";
}

// A signal that arrived during start-up (loading, cameras.json): the handlers let the step in
// progress finish, so no partial temporary is left, and the render stops before the next one.
std::optional<int> stopped_during_startup() {
  const int signal = received_signal().load();
  if (signal != SIGINT && signal != SIGTERM) return std::nullopt;
  return finish_code({}, signal, 0);
}

// FLYTHROUGH_TEST_SIGNAL_AT_STARTUP=15 raises that signal just before cameras.json is written: the
// tests' deterministic stand-in for a SIGTERM that arrives during a slow start-up.
void raise_test_signal() {
  if (const char* number = std::getenv("FLYTHROUGH_TEST_SIGNAL_AT_STARTUP")) std::raise(std::atoi(number));
}

int render_video_plan(const RenderOptions& options, const RenderPlan& plan) {
  if (plan.frames.empty()) {
    if (!options.quiet)
      std::cerr << "flythrough: note: --frames " << options.frames << " selects no frame of the " << plan.inputs.frame_count
                << " in this path; no video written\n";
    return kExitOk;
  }
  return render_offscreen(options, plan, plan.frames);
}

int run_render(const RenderOptions& options) {
  // The handlers go in before anything is written (the probe file, cameras.json, frames).
  SignalCapture capture;
  // Every check that can fail with exit 2 happens before any GL work.
  auto plan = plan_render(options);
  if (!plan) {
    std::cerr << "flythrough: " << plan.error().message() << "\n";
    return kExitBadInput;
  }
  raise_test_signal();
  if (const auto code = stopped_during_startup()) return *code;
  // A video's poses are written once it is finished, for the frames it holds (video_output.h).
  if (plan->video) return render_video_plan(options, *plan);
  if (Status written = write_job_files(options.out_dir, *plan); !written) {
    std::cerr << "flythrough: " << written.error().message() << "\n";
    return kExitRuntime;
  }
  if (const auto code = stopped_during_startup()) return *code;
  const int total = plan->inputs.frame_count;
  if (plan->frames.empty()) {
    if (!options.quiet)
      std::cerr << "flythrough: note: " << (plan->job.empty() ? "--frames " + options.frames : "this chunk")
                << " selects no frame of the " << total << " in this path; nothing to render\n";
    return kExitOk;
  }
  report_stale_frames(options, total);
  // A frame counts as done only if all its files are there and its color is whole and of this
  // render's size and layout (png_check.h for PNG).
  const ImageSize size = plan->arguments.size;
  const int channels = plan->arguments.background.transparent ? 4 : 3;
  const std::vector<int> frames = drop_frames(plan->frames, [&](int k) {
    return options.skip_existing && frame_files_problem(options.out_dir, k, total, plan->dataset.spec, size.width,
                                                        size.height, channels, /*cheap=*/true)
                                        .empty();
  });
  return render_offscreen(options, *plan, frames);
}

}  // namespace

namespace {

// The dataset options (docs/dataset.md); checked in plan_dataset, so bad values exit 2 before GL.
void add_dataset_options(CLI::App& sub, DatasetOptions& o) {
  sub.add_option("--format", o.output.format, "Color frame format: png, jpeg, or exr (linear light before tone mapping, half float RGBA)")
      ->capture_default_str();
  sub.add_option("--quality", o.output.quality, "JPEG quality 1..100")->check(integer_in(1, 100))->capture_default_str();
  sub.add_option("--passes", o.output.passes, "Files per frame, from color,depth,normal,mask,id (color required)")
      ->capture_default_str();
  sub.add_option("--split", o.split, "Write transforms_train/_val/_test.json: e.g. train=0.8,val=0.1,test=0.1")
      ->check(non_empty("leave --split out for no split files"));
  sub.add_option("--split-seed", o.split_seed, "Seed of the --split assignment (docs/dataset.md states the rule)")
      ->check(integer_in(0, 2147483647))->capture_default_str();
}

}  // namespace

void add_render_command(CLI::App& app, Command& command) {
  auto o = std::make_shared<RenderOptions>();
  CLI::App* sub = app.add_subcommand("render", "Render the fly-through offscreen to OUTDIR/frame_NNNNN.png and cameras.json, or to a video");
  sub->formatter(std::make_shared<UsageLine>("flythrough render [SCENE] [PATH] -o OUTDIR|OUT.mp4 [OPTIONS]"));
  sub->add_option("inputs", o->inputs, "[SCENE.gltf|.glb] [PATH.json]; none: the embedded default scene and path; a scene alone: an orbit around it")
      ->expected(0, 2);
  sub->add_option("-o,--output", o->out_dir, "Output folder (created if missing), or a video file: .mp4, .mkv, .mov, .webm")->required();
  sub->add_option("--size", o->size, "Image size WIDTHxHEIGHT")->capture_default_str();
  sub->add_option("--fps", o->fps, "Frame rate (default: the path's fps, else 30)")->check(positive_number());
  sub->add_option("--frames", o->frames, "Frames to render: N, A-B, A-B:STEP, comma lists (default: all)")
      ->check(non_empty("leave --frames out to render every frame"));
  sub->add_option("--samples", o->samples, "MSAA samples per pixel (1 = off)")->check(integer_in(1, 16))->capture_default_str();
  sub->add_option("--background", o->background, "environment, blurred (the environment, rough), transparent, grey, black, white, #RRGGBB or R,G,B")->capture_default_str();
  add_lighting_options(sub, o->lighting);
  sub->add_option("--arc-length", o->arc_length, kArcLengthOptionHelp);
  sub->add_option("--animation", o->animations, kAnimationOptionHelp);
  sub->add_option("--backend", o->backend, "Offscreen GL backend")->check(CLI::IsMember({"osmesa", "egl"}))->capture_default_str();
  sub->add_option("--scene", o->scene_index, "Which scene of the glTF file (default: its default scene)")->check(integer_in(0, 1 << 30));
  sub->add_option("--variant", o->variant, "KHR_materials_variants variant to draw (default: the default materials)")
      ->check(non_empty("leave --variant out for the default materials"));
  sub->add_option("--exposure", o->exposure, "Linear exposure multiplier before tone mapping")->check(positive_number())->capture_default_str();
  sub->add_option("--shadows", o->shadows, "Shadow maps of directional, spot and point lights and the default key light")->check(CLI::IsMember({"on", "off"}))->capture_default_str();
  sub->add_option("--point-shadows", o->point_shadows, "With --shadows on: point lights cast too (off: only directional and spot lights)")->check(CLI::IsMember({"on", "off"}))->capture_default_str();
  // 256: past the cores of any machine this runs on; each thread holds a frame in flight (1280x720:
  // ~3.6 MB), and a thousand threads exhaust the process's thread limit on a default system.
  sub->add_option("--threads", o->threads, "PNG encoder threads, 0..256 (0, the default: one per core)")->check(integer_in(0, 256));
  sub->add_flag("--skip-existing", o->skip_existing, "Keep frames already in OUTDIR that are whole PNGs of this size (resume an interrupted render)");
  sub->add_flag("--clean", o->clean, "Remove frame_NNNNN.png files past this path's last frame, left by an earlier longer render (nothing else)");
  sub->add_option("--chunk", o->chunk, "Render part I of N (0-based) of the frame set, or auto: from SLURM_ARRAY_TASK_ID/COUNT or JOB_COMPLETION_INDEX");
  sub->add_option("--chunks", o->chunks, "Number of chunks for --chunk auto with JOB_COMPLETION_INDEX")->check(integer_in(1, 1000000));
  sub->add_flag("--deterministic", o->deterministic, "Same pixels on every x86-64 CPU: pin llvmpipe to SSE4.1 code at 128-bit vectors");
  sub->add_option("--camera", o->camera, "gltf:N or gltf:NAME: fly the scene's own camera (animated, or one frame of a still one)")
      ->check(non_empty("leave --camera out to use the path"));
  sub->add_flag("--quiet", o->quiet, "No progress or summary");
  add_video_options(sub, o->video);
  sub->add_flag("--allow-outside-links", o->allow_outside_links, "Follow symbolic links in the scene folder that lead out of it");
  add_dataset_options(*sub, o->dataset);
  sub->callback([&command, o] { command.run = [o] { return run_render(*o); }; });
}

}  // namespace flythrough
