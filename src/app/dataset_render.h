// What `render` adds for datasets, in one place so render_command.cpp and verify_command.cpp agree:
// the checked --format / --quality / --passes / --split options, the cameras.json fields they add,
// the transforms_<split>.json files, the per-frame pass step the frame loop calls, and whether a
// frame's files are all there (--skip-existing) or what is wrong with one (verify).
//
//   auto dataset = plan_dataset(options, transparent, inputs, job);      // exit 2 on error
//   cameras_json(path, fps, w, h, job, grid, dataset_fields(*dataset, inputs.scene));
//   auto step = make_pass_step(context, renderer, *dataset, {out_dir, grid, w, h, samples}, writer, progress);
//   run_frame_loop(renderer, target, {path, fps, frames, &stop, *step, !dataset->spec_exr()}, sink);
#pragma once

#include "app/cameras_json.h"
#include "app/class_table.h"
#include "app/dataset_split.h"
#include "app/frame_loop.h"
#include "app/output_spec.h"
#include "app/progress.h"
#include "app/render_inputs.h"

#include "image/frame_writer.h"
#include "render/gl_context.h"
#include "render/scene_renderer.h"

#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace flythrough {

struct DatasetOptions {
  OutputOptions output;
  std::string classes;  // --classes FILE.json: the semantic pass's and COCO's class table (class_table.h)
  std::vector<SemanticClass> recorded_classes;  // verify: sequence.json's table, used when `classes` is ""
  std::string split;                            // "" : no transforms_<split>.json
  std::uint32_t split_seed = 0;
};

struct DatasetPlan {
  OutputSpec spec;
  std::optional<SplitSpec> split;
  std::uint32_t split_seed = 0;
  double depth_scale = 0;                // depth and distance PNGs (without exr): depth_png_scale of the job
  std::vector<std::string> class_names;  // the semantic pass: class id - 1 -> name
  std::vector<SemanticClass> classes;    // --classes' table, as sequence.json records it
  std::vector<std::uint16_t> class_of;   // the semantic pass: id pass value -> class id
};

// Checks the options against the inputs (exit 2 material: option errors name the option; --split
// with a non-PNG color or an animated fov, which the NeRF-synthetic layout cannot say).
Result<DatasetPlan> plan_dataset(const DatasetOptions& options, bool transparent, const LoadedInputs& inputs,
                                 const FrameSet& job);

// The cameras.json fields of the plan: file keys and suffixes, depth scale, object id table.
DatasetFields dataset_fields(const DatasetPlan& plan, const Scene& scene);

// transforms_train.json / _val / _test of the job's frames (dataset_split.h), atomically.
Status write_split_files(const std::string& out_dir, const DatasetPlan& plan, const LoadedInputs& inputs, int width,
                         int height, const FrameSet& job);

struct PassStepSetup {
  std::string out_dir;
  int frame_count = 0;  // of the grid: the names' digits
  int width = 0, height = 0, samples = 0;
  // The flow passes (flow_pass.h): the scene, path and animation, and the job's frames (the neighbours).
  const LoadedInputs* inputs = nullptr;
  const FrameSet* job = nullptr;
};

// The frame loop's per-frame pass step (FrameLoopJob::passes), or an empty function when the plan
// needs none (PNG or JPEG color alone). It owns its PassTarget; with EXR color it ticks `progress`.
Result<std::function<Status(int, const ViewCamera&)>> make_pass_step(GlContext& context, SceneRenderer& renderer,
                                                                     const DatasetPlan& plan,
                                                                     const PassStepSetup& setup, FrameWriter& writer,
                                                                     Progress& progress);

// Why frame `k`'s files in `out_dir` are not a finished frame of this shape, or "" when they are:
// the color file decodes (PNG, JPEG) or is a whole EXR of the size, and every pass file exists (all
// are written atomically). `cheap`: for color only the header and end (image_header.h).
std::string frame_files_problem(const std::string& out_dir, int k, int frame_count, const OutputSpec& spec, int width,
                                int height, int channels, bool cheap);

}  // namespace flythrough
