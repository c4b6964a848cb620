// `flythrough frames [PATH] [--fps F] [--frames SPEC] --chunks N`: the N parts `render --chunk I/N`
// renders, as --frames specs, one line per chunk (an empty line for a chunk with no frames), for
// job scripts of schedulers other than Slurm's arrays.
#include "app/chunks.h"
#include "app/command.h"
#include "app/default_assets.h"
#include "app/exit_codes.h"
#include "app/option_checks.h"
#include "app/frame_loop.h"
#include "app/path_loading.h"
#include "app/render_inputs.h"

#include <iostream>

namespace flythrough {

namespace {

struct FramesOptions {
  std::string path_file;  // empty: the embedded default path
  std::optional<double> fps;
  std::string frames;
  int chunks = 1;
};

int run_frames(const FramesOptions& o) {
  auto path = o.path_file.empty() ? load_camera_path_text(default_path_json(), kDefaultPathName)
                                  : load_camera_path(o.path_file);
  const std::string name = o.path_file.empty() ? kDefaultPathName : o.path_file;
  auto count = path ? checked_frame_count(*path, o.fps.value_or(path->fps()), name) : Result<int>(fail(path.error()));
  auto job = count ? select_frames(o.frames, *count) : Result<FrameSet>(fail(count.error()));
  if (!job) {
    std::cerr << "flythrough: " << job.error().message() << "\n";
    return kExitBadInput;
  }
  for (int i = 0; i < o.chunks; ++i) std::cout << frame_spec_text(chunk_frames(*job, {i, o.chunks})) << "\n";
  return std::cout.flush() ? kExitOk : kExitRuntime;
}

}  // namespace

void add_frames_command(CLI::App& app, Command& command) {
  auto o = std::make_shared<FramesOptions>();
  CLI::App* sub =
      app.add_subcommand("frames", "Print the --frames spec of each of N chunks of a render job, one per line");
  sub->formatter(std::make_shared<UsageLine>("flythrough frames [PATH] --chunks N [--frames SPEC] [--fps F]"));
  sub->add_option("path", o->path_file, "Path file (.json); default: the embedded default path");
  sub->add_option("--fps", o->fps, "Frame rate (default: the path's)")->check(fps_number());
  sub->add_option("--frames", o->frames, "The job's frame set, as render's --frames (default: all)")
      ->check(non_empty("leave --frames out for every frame"));
  sub->add_option("--chunks", o->chunks, "Number of chunks")->required()->check(integer_in(1, 1000000));
  add_examples(sub, {{"flythrough frames my.json --chunks 4", "four --frames specs, one per line"},
                     {"flythrough frames --frames 0-899:2 --chunks 8", "every other frame of the default path"}});
  sub->callback([&command, o] { command.run = [o] { return run_frames(*o); }; });
}

}  // namespace flythrough
