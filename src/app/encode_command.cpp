// `flythrough encode FRAMES_DIR -o OUT.mp4 [--fps F] [--codec C] [--crf N] [--preset P]`: a folder
// of frame_NNNNN.png (a render, or the chunks of a farm render gathered in one folder) into a video.
// FRAMES_DIR/sequence.json, when there, says which frames the job holds and its fps; without it the
// frames are the ones in the folder, from the first to the last. Every frame must be there: the
// first gap is exit 2, before anything is encoded. OUT.cameras.json is FRAMES_DIR/cameras.json.
#include "app/command.h"
#include "app/exit_codes.h"
#include "app/cameras_json.h"
#include "app/frame_files.h"
#include "app/option_checks.h"
#include "app/progress.h"
#include "app/render_job.h"
#include "app/signals.h"
#include "app/video_output.h"

#include "image/png_io.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

namespace flythrough {

namespace {

namespace fs = std::filesystem;

struct EncodeOptions {
  std::string dir;
  std::string out;
  std::optional<double> fps;
  VideoArguments video;
  bool quiet = false;
};

// The frames to encode, the grid that names their files, and the fps: from sequence.json, else
// from the folder (30 fps unless --fps).
struct EncodeJob {
  FrameSet frames;
  int grid_frames = 1;
  double fps = kDefaultFps;
  std::optional<ImageSize> size;  // sequence.json's, which every frame must have
  std::string record_file;        // sequence.json when it gave the job, else ""
};

Result<EncodeJob> find_job(const EncodeOptions& o) {
  if (!fs::is_directory(o.dir)) return fail(o.dir, "", "not a folder of frames");
  EncodeJob job;
  const std::string record_file = (fs::path(o.dir) / "sequence.json").string();
  if (fs::exists(record_file)) {
    auto record = read_sequence_json(record_file);
    if (!record) return fail(record.error());
    auto frames = record_frames(*record);
    if (!frames) return fail(record_file, "/frames", frames.error().what);
    job.frames = std::move(*frames);
    job.grid_frames = record->grid_frames;
    job.fps = record->fps;
    job.size = ImageSize{record->width, record->height};
    job.record_file = record_file;
  } else {
    auto found = frames_in_folder(o.dir);
    if (!found) return fail(found.error());
    if (!found->frames.empty()) {
      FrameSetBuilder all;
      all.add_run({found->frames.front(), found->frames.back(), 1});
      job.frames = all.take();
    }
    job.grid_frames = found->grid_frames;
  }
  if (job.frames.empty()) return fail(o.dir, "frames", "no frame_NNNNN.png to encode");
  if (o.fps) job.fps = *o.fps;
  return job;
}

std::string read_text(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

std::string frame_path(const EncodeOptions& o, const EncodeJob& job, int k) {
  return (fs::path(o.dir) / frame_file_name(k, job.grid_frames)).string();
}

// Exit 2 before encoding when a frame file is missing: the first gap, and all of them as ranges.
Status check_no_gap(const EncodeOptions& o, const EncodeJob& job) {
  FrameSetBuilder missing;  // as runs: a folder missing every other frame is one run
  for (int k : job.frames)
    if (!fs::is_regular_file(frame_path(o, job, k))) missing.add(k);
  if (missing.set().empty()) return {};
  return fail(o.dir, "frames",
              frame_file_name(missing.set().front(), job.grid_frames) + " is missing, the first gap (" +
                  std::to_string(missing.set().size()) + " of " + std::to_string(job.frames.size()) +
                  " frames missing: " + frame_ranges(missing.set()) + "); render them into " + one_line(o.dir) +
                  " with --frames and --skip-existing");
}

// A frame as the video takes it: readable, RGB (a video has no alpha), of the video's size.
Result<Image> read_frame(const std::string& file, std::optional<ImageSize> size) {
  auto image = read_png(file);
  if (!image) return fail(image.error());
  if (image->channels != 3)
    return fail(file, "",
                "has an alpha channel (a transparent background); a video has none: render with --background COLOR");
  if (size && (image->width != size->width || image->height != size->height))
    return fail(file, "",
                "is " + std::to_string(image->width) + "x" + std::to_string(image->height) + ", the video " +
                    std::to_string(size->width) + "x" + std::to_string(size->height));
  return image;
}

// Reads every frame in order and hands it to the writer; a bad frame file is bad input.
Status feed_frames(const EncodeOptions& o, const EncodeJob& job, VideoWriter& writer, ImageSize size, bool& bad_input) {
  Progress progress(int(job.frames.size()), o.quiet);
  for (int k : job.frames) {
    if (received_signal().load() != 0) break;
    auto image = read_frame(frame_path(o, job, k), size);
    if (!image) {
      bad_input = true;
      return fail(image.error());
    }
    if (Status sent = writer.submit(std::move(*image)); !sent) return sent;
    progress.frame_done();
  }
  progress.finish();
  return {};
}

int run_encode(const EncodeOptions& o) {
  SignalCapture capture;
  auto job = find_job(o);
  Status ready = job ? check_no_gap(o, *job) : Status(fail(job.error()));
  Result<Image> first =
      ready ? read_frame(frame_path(o, *job, job->frames.front()), job->size) : Result<Image>(fail(ready.error()));
  const ImageSize size = first ? ImageSize{first->width, first->height} : ImageSize{};
  auto settings =
      first ? video_settings_for(o.out, o.video, size, job->fps) : Result<VideoSettings>(fail(first.error()));
  // OUT.cameras.json is written when the folder has a cameras.json (below).
  const std::string cameras = (fs::path(o.dir) / "cameras.json").string();
  // The size is the frames' (sequence.json's w and h, or the first frame's): encode has no --size.
  if (!settings && settings.error().where == "--size")
    settings = job->record_file.empty() ? fail(frame_path(o, *job, job->frames.front()), "size", settings.error().what)
                                        : fail(job->record_file, "/w", settings.error().what);
  if (settings)
    if (Status output = prepare_video_output(o.out, fs::exists(cameras)); !output) settings = fail(output.error());
  if (!settings) {
    std::cerr << "flythrough: " << settings.error().message() << "\n";
    return kExitBadInput;
  }
  auto writer = VideoWriter::create(o.out, *settings);
  if (!writer) {
    std::cerr << "flythrough: " << writer.error().message() << "\n";
    return kExitRuntime;
  }
  const auto start = std::chrono::steady_clock::now();
  VideoEnd end;
  end.out = o.out;
  end.outcome = feed_frames(o, *job, **writer, size, end.bad_input);
  end.quiet = o.quiet;
  // The folder's cameras.json lists the job's frames: it describes the video only when all are in it.
  if (fs::exists(cameras))
    end.cameras = [&](std::int64_t n) { return n == std::int64_t(job->frames.size()) ? read_text(cameras) : ""; };
  std::int64_t frames = 0;
  const int code = finish_video(**writer, end, &frames);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!o.quiet && code == kExitOk) {
    char line[64];
    std::snprintf(line, sizeof line, "%.2f s (%.1f fps)", seconds, seconds > 0 ? double(frames) / seconds : 0.0);
    std::cerr << "flythrough: " << frames << " frames of " << one_line(o.dir) << " in " << line << " into "
              << one_line(o.out) << ", " << video_settings_text(*settings) << "\n";
  }
  return code;
}

}  // namespace

void add_encode_command(CLI::App& app, Command& command) {
  auto o = std::make_shared<EncodeOptions>();
  CLI::App* sub = app.add_subcommand("encode", "Make a video of a folder of rendered frames (frame_NNNNN.png)");
  sub->formatter(std::make_shared<UsageLine>("flythrough encode FRAMES_DIR -o OUT.mp4 [OPTIONS]"));
  sub->add_option("frames_dir", o->dir, "Folder of frame_NNNNN.png (and sequence.json, when render wrote it)")
      ->required();
  sub->add_option("-o,--output", o->out, "Video file: .mp4, .mkv, .mov or .webm (the extension picks the container)")
      ->required();
  sub->add_option("--fps", o->fps, "Frame rate (default: sequence.json's, else " + number_text(kDefaultFps) + ")")
      ->check(fps_number());
  add_video_options(sub, o->video);
  sub->add_flag("--quiet", o->quiet, "No progress or summary");
  add_examples(sub, {{"flythrough encode out -o out.mp4", "H.264 at the frames' fps (sequence.json)"},
                     {"flythrough encode out -o out.webm --crf 24", "VP9, better quality than the default 30"}});
  sub->callback([&command, o] { command.run = [o] { return run_encode(*o); }; });
}

}  // namespace flythrough
