#include "app/dataset_render.h"

#include "app/class_table.h"
#include "app/coco_annotations.h"
#include "app/flow_pass.h"
#include "app/pass_writer.h"

#include "image/atomic_file.h"
#include "image/exr_io.h"
#include "image/jpeg_io.h"
#include "image/image_header.h"
#include "image/png_io.h"
#include "render/pass_outputs.h"

#include <filesystem>
#include <memory>

namespace flythrough {

namespace fs = std::filesystem;

Result<DatasetPlan> plan_dataset(const DatasetOptions& options, bool transparent, const LoadedInputs& inputs,
                                 const FrameSet& job) {
  DatasetPlan plan;
  auto spec = parse_output_spec(options.output, transparent);
  if (!spec) return fail(spec.error());
  plan.spec = *spec;
  plan.split_seed = options.split_seed;
  if (!options.split.empty()) {
    auto split = parse_split(options.split);
    if (!split) return fail(split.error());
    if (plan.spec.format != ImageFormat::Png)
      return fail("", "--split", "the NeRF-synthetic layout's loaders read PNG color frames; use --format png");
    if (!inputs.path.spec().fov_keys.empty())
      return fail("", "--split", "the NeRF-synthetic layout has one camera_angle_x, and this path animates the fov");
    plan.split = *split;
  }
  const bool has_table = !options.classes.empty() || !options.recorded_classes.empty();
  if (plan.spec.semantic && !has_table)
    return fail("", "--passes", "the semantic pass needs --classes FILE.json (docs/dataset.md)");
  if (has_table && !plan.spec.semantic && !plan.spec.coco)
    return fail("", "--classes", "a class table is for --passes ...,semantic or --annotations coco");
  if (has_table) {
    auto table = options.classes.empty() ? Result<ClassTable>(ClassTable{options.recorded_classes})
                                         : read_class_table(options.classes);
    if (!table) return fail(table.error());
    for (const SemanticClass& c : table->classes) plan.class_names.push_back(c.name);
    plan.classes = table->classes;
    plan.class_of = class_of_ids(*table, inputs.scene);
  }
  if ((plan.spec.depth || plan.spec.distance) && plan.spec.format != ImageFormat::Exr)
    plan.depth_scale = depth_png_scale(inputs.path, inputs.fps, job, inputs.scene);
  return plan;
}

DatasetFields dataset_fields(const DatasetPlan& plan, const Scene& scene) {
  DatasetFields fields;
  fields.files = frame_files(plan.spec);
  fields.depth_scale = plan.depth_scale;
  // COCO's categories without a class table are these (coco_annotations.h reads them back).
  if (plan.spec.id || plan.spec.coco) fields.object_ids = object_id_table(scene);
  for (std::size_t c = 0; plan.spec.semantic && c < plan.class_names.size(); ++c)
    fields.semantic_classes.emplace_back(int(c + 1), plan.class_names[c]);
  return fields;
}

Status write_split_files(const std::string& out_dir, const DatasetPlan& plan, const LoadedInputs& inputs, int width,
                         int height, const FrameSet& job) {
  if (!plan.split) return {};
  const std::vector<int> frames = job.to_vector();  // the split files list every frame anyway
  DatasetFields fields;
  fields.blender = true;
  for (int s = 0; s < 3; ++s) {
    const std::vector<int> part = frames_of_split(frames, *plan.split, plan.split_seed, SplitName(s));
    const std::string file = (fs::path(out_dir) / (std::string("transforms_") + kSplitNames[s] + ".json")).string();
    const Status written = write_file_atomically(
        file, cameras_json(inputs.path, inputs.fps, width, height, part, inputs.frame_count, fields));
    if (!written) return written;
  }
  return {};
}

namespace {

// --visibility: each object the id pass shows, drawn alone (one geometry draw and id read each, on
// the GL thread; the box scan is a pass over one float per pixel, small beside the draw).
Status draw_objects_alone(PassTarget& target, SceneRenderer& renderer, const ViewCamera& camera, const FloatImage& ids,
                          std::vector<ObjectBox>& alone) {
  FloatImage scratch;
  for (const int id : ids_present(ids)) {
    if (Status drawn = target.draw_node_alone(renderer, camera, id - 1, scratch); !drawn) return drawn;
    alone.push_back(alone_box(scratch, id));
  }
  return {};
}

}  // namespace

Result<std::function<Status(int, const ViewCamera&)>> make_pass_step(GlContext& context, SceneRenderer& renderer,
                                                                     const DatasetPlan& plan,
                                                                     const PassStepSetup& setup, FrameWriter& writer,
                                                                     Progress& progress) {
  const bool exr = plan.spec.format == ImageFormat::Exr;
  if (!exr && !plan.spec.geometry() && !plan.spec.any_flow()) return std::function<Status(int, const ViewCamera&)>();
  std::shared_ptr<PassTarget> shared;  // the GPU pass: EXR color and the geometry passes
  if (exr || plan.spec.geometry()) {
    auto target = PassTarget::create(context, {setup.width, setup.height, setup.samples, exr, plan.spec.geometry()});
    if (!target) return fail(target.error());
    shared = std::make_shared<PassTarget>(std::move(*target));
  }
  auto passes = std::make_shared<PassWriter>(plan.spec, setup.out_dir, setup.frame_count, plan.depth_scale, writer,
                                             plan.class_of);
  std::shared_ptr<FlowPasses> flow;  // the CPU passes: optical flow
  if (plan.spec.any_flow() && (!setup.inputs || !setup.job))
    return fail("", "--passes", "the flow passes need the job's scene, path and frames (PassStepSetup)");
  if (plan.spec.any_flow())
    flow = std::make_shared<FlowPasses>(*setup.inputs, *setup.job, plan.spec, setup.out_dir, setup.frame_count,
                                        setup.width, setup.height);
  return std::function<Status(int, const ViewCamera&)>(
      [shared, passes, flow, &renderer, &progress, &writer, exr, visibility = plan.spec.visibility](
          int frame, const ViewCamera& camera) -> Status {
        if (shared) {
          if (Status drawn = shared->draw(renderer, camera); !drawn) return drawn;
          PassFrame pixels;
          if (Status read = shared->read(pixels); !read) return read;
          std::vector<ObjectBox> alone;
          if (visibility)
            if (Status drawn = draw_objects_alone(*shared, renderer, camera, pixels.object, alone); !drawn)
              return drawn;
          if (Status queued = passes->take(frame, std::move(pixels), camera, std::move(alone)); !queued) return queued;
        }
        if (flow)
          if (Status queued = flow->take(frame, writer); !queued) return queued;
        if (exr) progress.frame_done();  // no color sink ticks it
        return {};
      });
}

namespace {

// The frame's header first (image_header.h: a few bytes, never a decode), so a planted file that
// declares a huge size or is garbage is a bad frame at once; then its end marker; verify (not
// `cheap`) then decodes a PNG or JPEG of the job's size to find damage in the middle.
std::string color_problem(const std::string& file, const OutputSpec& spec, int width, int height, int channels,
                          bool cheap) {
  const auto header = read_image_header(file);
  if (!header) return "does not decode: " + header.error().message();
  const ImageKind kind = spec.format == ImageFormat::Exr    ? ImageKind::Exr
                         : spec.format == ImageFormat::Jpeg ? ImageKind::Jpeg
                                                            : ImageKind::Png;
  if (header->kind != kind) return "does not decode: " + file + ": not a " + spec.format_name() + " file";
  // An EXR's channels are the passes' layout, not the job's 3 or 4; a PNG frame is 8-bit.
  const int found = kind == ImageKind::Exr ? channels : header->channels;
  if (header->width != width || header->height != height || found != channels)
    return "is " + std::to_string(header->width) + "x" + std::to_string(header->height) + " with " +
           std::to_string(found) + " channels, the job is " + std::to_string(width) + "x" + std::to_string(height) +
           " with " + std::to_string(channels);
  if (kind == ImageKind::Png && header->bit_depth != 8) return "does not decode: " + file + ": not an 8-bit PNG";
  if (!image_file_is_complete(file, kind)) return "does not decode: " + file + ": cut short (no end marker)";
  if (cheap || kind == ImageKind::Exr) return "";
  auto image = kind == ImageKind::Jpeg ? read_jpeg(file) : read_png(file);
  if (!image) return "does not decode: " + image.error().message();
  return "";
}

}  // namespace

std::string frame_files_problem(const std::string& out_dir, int k, int frame_count, const OutputSpec& spec, int width,
                                int height, int channels, bool cheap) {
  for (const FrameFile& f : frame_files(spec)) {
    const std::string file = (fs::path(out_dir) / frame_file_name(k, frame_count, f.suffix)).string();
    std::error_code ec;
    if (!fs::is_regular_file(file, ec)) return file + ": missing";
    if (f.key == "objects_file_path" && !cheap) {
      if (auto objects = read_frame_objects(file, width, height); !objects) return objects.error().message();
    }
    if (f.key != "file_path") continue;
    if (std::string problem = color_problem(file, spec, width, height, channels, cheap); !problem.empty())
      return file + ": " + problem;
  }
  return "";
}

}  // namespace flythrough
