// `flythrough render [SCENE] [PATH] -o OUTDIR ...`: the main job. Renders the fly-through offscreen
// to OUTDIR/frame_NNNNN.png plus OUTDIR/cameras.json. Drawing, PBO readback and PNG encoding
// overlap: the GL thread draws frame k+1 while frame k's pixels are copied out and encoder threads
// compress earlier frames, fed through a bounded queue.
#include "app/cameras_json.h"
#include "app/command.h"
#include "app/default_assets.h"
#include "app/exit_codes.h"
#include "app/frame_spec.h"
#include "app/orbit_path.h"
#include "app/path_loading.h"
#include "app/progress.h"
#include "app/render_inputs.h"

#include "image/atomic_file.h"
#include "image/frame_writer.h"
#include "render/gl_context.h"
#include "render/render_target.h"
#include "render/scene_renderer.h"

#include <csignal>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>

namespace flythrough {

namespace {

namespace fs = std::filesystem;

std::atomic<int> g_signal{0};  // the one piece of process state: signals are process-wide

extern "C" void on_signal(int signal) { g_signal.store(signal); }

struct RenderOptions {
  std::vector<std::string> inputs;
  std::string out_dir;
  std::string size = "1280x720";
  std::optional<double> fps;
  std::string frames;
  int samples = 4;
  std::string background = "grey";
  std::string backend = "osmesa";
  int scene_index = -1;
  float exposure = 1.0f;
  int threads = 0;
  bool skip_existing = false;
  bool quiet = false;
};

// Converts the target's RGBA readback to what the PNG holds: RGB, or RGBA with straight alpha.
Image to_output_image(const std::vector<std::uint8_t>& rgba, int width, int height, bool keep_alpha) {
  Image image = make_image(width, height, keep_alpha ? 4 : 3);
  if (keep_alpha) {
    image.pixels = rgba;
    return image;
  }
  // Four-byte copies overlapping by one byte (the next pixel overwrites the alpha): 0.5 ms instead
  // of 1.4 ms for byte stores at 1280x720 (docs/performance.md). The last pixel is copied by itself
  // so nothing is written past the end.
  const size_t pixels = size_t(width) * size_t(height);
  const std::uint8_t* src = rgba.data();
  std::uint8_t* dst = image.pixels.data();
  for (size_t i = 0; i + 1 < pixels; ++i, src += 4, dst += 3) std::memcpy(dst, src, 4);
  if (pixels > 0) std::memcpy(dst, src, 3);
  return image;
}

// Fails (exit 2) before any rendering when OUTDIR cannot be created or written.
bool prepare_output_folder(const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) {
    std::cerr << "flythrough: " << dir << ": output folder: cannot create: "
              << (ec ? ec.message() : "not a directory") << "\n";
    return false;
  }
  const IoStatus probe = write_file_atomically((fs::path(dir) / ".flythrough-write-test").string(), "");
  if (!probe.ok()) {
    std::cerr << "flythrough: " << dir << ": output folder: not writable: " << probe.error << "\n";
    return false;
  }
  fs::remove(fs::path(dir) / ".flythrough-write-test", ec);
  return true;
}

int run_render(const RenderOptions& options) {
  // --- inputs: every check that can fail with exit 2 happens before any GL work.
  const auto size = parse_size(options.size);
  if (!size) {
    std::cerr << "flythrough: --size: expected WIDTHxHEIGHT with 1..16384 each, got \"" << options.size << "\"\n";
    return kExitBadInput;
  }
  const auto background = parse_background(options.background);
  if (!background) {
    std::cerr << "flythrough: --background: expected transparent, a name (grey, black, white), #RRGGBB or R,G,B in 0..1, got \""
              << options.background << "\"\n";
    return kExitBadInput;
  }
  const auto inputs = classify_inputs(options.inputs);
  if (!inputs.error.empty()) {
    std::cerr << "flythrough: " << inputs.error << "\n";
    return kExitBadInput;
  }
  auto scene = load_render_scene(inputs.scene_file, options.scene_index, options.quiet);
  if (!scene) return kExitBadInput;
  std::optional<CameraPath> path;
  if (!inputs.path_file.empty()) {
    path = load_camera_path(inputs.path_file);
  } else if (inputs.scene_file.empty()) {
    path = load_camera_path_text(default_path_json(), kDefaultPathName);
  } else {
    path = CameraPath::build(orbit_path(scene->bounds));
  }
  if (!path) return kExitBadInput;
  const double fps = options.fps.value_or(path->fps());
  const int total = frame_count(path->duration(), fps, path->closed());
  std::vector<int> frames;
  if (options.frames.empty()) {
    for (int k = 0; k < total; ++k) frames.push_back(k);
  } else {
    auto parsed = parse_frame_spec(options.frames, total);
    if (auto* error = std::get_if<FrameSpecError>(&parsed)) {
      std::cerr << "flythrough: --frames: " << error->what << "\n";
      return kExitBadInput;
    }
    frames = std::get<std::vector<int>>(parsed);
  }
  if (!prepare_output_folder(options.out_dir)) return kExitBadInput;

  // cameras.json lists every frame whatever --frames says, so all ranges write identical bytes.
  const IoStatus cameras = write_file_atomically((fs::path(options.out_dir) / "cameras.json").string(),
                                                 cameras_json(*path, fps, size->width, size->height));
  if (!cameras.ok()) {
    std::cerr << "flythrough: " << cameras.error << "\n";
    return kExitRuntime;
  }
  if (frames.empty()) {
    if (!options.quiet)
      std::cerr << "flythrough: note: --frames " << options.frames << " selects no frame of the " << total
                << " in this path; nothing to render\n";
    return kExitOk;
  }
  std::vector<int> frames_to_render;
  for (int k : frames)
    if (!options.skip_existing || !fs::exists(fs::path(options.out_dir) / frame_file_name(k, total))) frames_to_render.push_back(k);

  // --- GL: failures here are runtime (exit 1): another machine or a retry may succeed.
  OffscreenContextOptions context_options;
  context_options.backend = options.backend;
  auto context = create_offscreen_context(context_options);
  if (!context) {
    std::cerr << "flythrough: " << context.error().message() << "\n";
    return kExitRuntime;
  }
  RendererOptions renderer_options;
  renderer_options.background_srgb = background->color;
  renderer_options.transparent = background->transparent;
  renderer_options.exposure = options.exposure;
  auto renderer = SceneRenderer::create(**context, *scene, renderer_options);
  if (!renderer) {
    std::cerr << "flythrough: " << renderer.error().message() << "\n";
    return kExitRuntime;
  }
  auto target = RenderTarget::create(**context, {size->width, size->height, options.samples, DepthFormat::Depth24, 2});
  if (!target) {
    std::cerr << "flythrough: " << target.error().message() << "\n";
    return kExitRuntime;
  }
  if (!options.quiet) {
    std::cerr << "flythrough: " << (*context)->renderer_string() << " via " << (*context)->backend() << ", "
              << size->width << "x" << size->height << ", " << target->samples() << "x MSAA, "
              << frames_to_render.size() << " of " << total << " frames to render\n";
  }

  g_signal.store(0);
  auto previous_int = std::signal(SIGINT, on_signal);
  auto previous_term = std::signal(SIGTERM, on_signal);
  FrameWriterOptions writer_options;
  writer_options.threads = options.threads;
  FrameWriter writer(writer_options);
  Progress progress(static_cast<int>(frames_to_render.size()), options.quiet);
  std::vector<std::uint8_t> rgba(target->frame_bytes());
  std::vector<int> in_flight;  // frames whose readback is pending, oldest first
  int exit_code = kExitOk;
  std::string failure;
  const auto start = std::chrono::steady_clock::now();
  // Where the GL thread's time goes, for the summary: drawing, resolve + readback (on llvmpipe this
  // includes waiting for its rasterizer threads), RGBA to RGB, and blocking on a full encoder queue.
  double draw_seconds = 0, readback_seconds = 0, convert_seconds = 0, queue_seconds = 0;
  const auto seconds_since = [](std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };

  auto hand_over_oldest = [&]() -> bool {
    auto t0 = std::chrono::steady_clock::now();
    if (!target->finish_readback(rgba)) {
      failure = "reading back frame " + std::to_string(in_flight.front()) + " failed";
      return false;
    }
    readback_seconds += seconds_since(t0);
    const int frame = in_flight.front();
    in_flight.erase(in_flight.begin());
    t0 = std::chrono::steady_clock::now();
    Image image = to_output_image(rgba, size->width, size->height, background->transparent);
    convert_seconds += seconds_since(t0);
    t0 = std::chrono::steady_clock::now();
    const IoStatus submitted =
        writer.submit((fs::path(options.out_dir) / frame_file_name(frame, total)).string(), std::move(image));
    queue_seconds += seconds_since(t0);
    if (!submitted.ok()) {
      failure = submitted.error;
      return false;
    }
    progress.frame_done();
    return true;
  };

  for (int frame : frames_to_render) {
    if (g_signal.load() != 0) break;
    const CameraSample camera = path->at(frame / fps);
    auto t0 = std::chrono::steady_clock::now();
    renderer->draw(*target, ViewCamera{camera.position, camera.frame.forward, camera.frame.up, camera.fov_deg});
    draw_seconds += seconds_since(t0);
    if (target->pending_readbacks() == target->readback_slots() && !hand_over_oldest()) break;
    t0 = std::chrono::steady_clock::now();
    const bool queued = target->start_readback();
    readback_seconds += seconds_since(t0);
    if (!queued) {
      failure = "cannot queue the readback of frame " + std::to_string(frame);
      break;
    }
    in_flight.push_back(frame);
  }
  // Frames already drawn are finished even when interrupted: only complete frames are left.
  while (failure.empty() && !in_flight.empty() && hand_over_oldest()) {
  }
  const IoStatus written = writer.finish();
  if (failure.empty() && !written.ok()) failure = written.error;
  progress.finish();
  std::signal(SIGINT, previous_int);
  std::signal(SIGTERM, previous_term);

  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const auto counts = writer.counts();
  if (!failure.empty()) {
    std::cerr << "flythrough: " << failure << "\n";
    exit_code = kExitRuntime;
  } else if (g_signal.load() == SIGINT) {
    std::cerr << "flythrough: interrupted; " << counts.written << " complete frames kept (resume with --skip-existing)\n";
    exit_code = kExitInterrupted;
  } else if (g_signal.load() == SIGTERM) {
    std::cerr << "flythrough: terminated; " << counts.written << " complete frames kept (resume with --skip-existing)\n";
    exit_code = kExitTerminated;
  }
  if (!options.quiet && exit_code == kExitOk) {
    const auto per_frame = [&](double s) { return frames_to_render.empty() ? 0.0 : 1000 * s / double(frames_to_render.size()); };
    char line[320];
    std::snprintf(line, sizeof line,
                  "flythrough: %llu frames in %.2f s (%.1f fps); GL thread ms/frame: draw %.1f, readback %.1f, "
                  "to RGB %.1f, waiting for encoders %.1f (%d encoder threads)\n",
                  static_cast<unsigned long long>(counts.written), seconds,
                  seconds > 0 ? double(counts.written) / seconds : 0.0, per_frame(draw_seconds),
                  per_frame(readback_seconds), per_frame(convert_seconds), per_frame(queue_seconds),
                  writer.threads());
    std::cerr << line;
  }
  return exit_code;
}

}  // namespace

void add_render_command(CLI::App& app, Command& command) {
  auto o = std::make_shared<RenderOptions>();
  CLI::App* sub = app.add_subcommand("render", "Render the fly-through offscreen to OUTDIR/frame_NNNNN.png and cameras.json");
  sub->add_option("inputs", o->inputs, "[SCENE.gltf|.glb] [PATH.json]; none: the embedded default scene and path; a scene alone: an orbit around it")
      ->expected(0, 2);
  sub->add_option("-o,--output", o->out_dir, "Output folder (created if missing)")->required();
  sub->add_option("--size", o->size, "Image size WIDTHxHEIGHT")->capture_default_str();
  sub->add_option("--fps", o->fps, "Frame rate (default: the path's fps, else 30)")->check(CLI::PositiveNumber);
  sub->add_option("--frames", o->frames, "Frames to render: N, A-B, A-B:STEP, comma lists (default: all)");
  sub->add_option("--samples", o->samples, "MSAA samples per pixel (1 = off)")->check(CLI::Range(1, 16))->capture_default_str();
  sub->add_option("--background", o->background, "transparent, grey, black, white, #RRGGBB or R,G,B")->capture_default_str();
  sub->add_option("--backend", o->backend, "Offscreen GL backend")->check(CLI::IsMember({"osmesa", "egl"}))->capture_default_str();
  sub->add_option("--scene", o->scene_index, "Which scene of the glTF file (default: its default scene)")->check(CLI::NonNegativeNumber);
  sub->add_option("--exposure", o->exposure, "Linear exposure multiplier before tone mapping")->check(CLI::PositiveNumber)->capture_default_str();
  sub->add_option("--threads", o->threads, "PNG encoder threads (default: one per core)")->check(CLI::NonNegativeNumber);
  sub->add_flag("--skip-existing", o->skip_existing, "Keep frames already in OUTDIR (resume an interrupted render)");
  sub->add_flag("--quiet", o->quiet, "No progress or summary");
  sub->callback([&command, o] { command.run = [o] { return run_render(*o); }; });
}

}  // namespace flythrough
