// `render`'s options as typed, and the plan made of them before any GL work: the checked
// arguments, the loaded inputs, the job's frame set and this run's part of it, the dataset's and
// the video's settings, and the resolved lighting. Every failure here is bad input (exit 2); a
// folder output is created and probed for writing here too.
//
//   RenderOptions options;                       // filled by add_render_command's options
//   auto plan = plan_render(options);
//   if (!plan) { std::cerr << "flythrough: " << plan.error().message() << "\n"; return kExitBadInput; }
#pragma once

#include "app/camera_options.h"
#include "app/dataset_render.h"
#include "app/lighting_options.h"
#include "app/render_inputs.h"
#include "app/video_output.h"
#include "base/error.h"

#include <optional>
#include <string>
#include <vector>

namespace flythrough {

struct RenderOptions {
  CameraArguments camera;  // the options render shares with view (camera_options.h)
  std::string out_dir;     // -o: a folder, or a video file
  std::string frames;      // --frames; "": every frame
  std::string backend = "osmesa";
  int threads = 0;  // --threads: PNG encoder threads; 0: one per core
  bool skip_existing = false;
  bool clean = false;
  std::string chunk;
  std::optional<int> chunks;
  bool deterministic = false;
  bool no_check = false;   // --no-check: no collision and near-clip check before the first frame
  DatasetOptions dataset;  // --format, --quality, --passes, --split, --split-seed
  VideoArguments video;
};

struct RenderPlan {
  CheckedArguments arguments;
  LoadedInputs inputs;
  FrameSet job;     // the job's frame set: --frames, or every frame
  FrameSet frames;  // this run's part of it (--chunk), before --skip-existing
  DatasetPlan dataset;
  std::optional<VideoSettings> video;  // -o OUT.mp4: the video's settings
  ResolvedLighting lighting;
};

Result<RenderPlan> plan_render(const RenderOptions& options);

}  // namespace flythrough
