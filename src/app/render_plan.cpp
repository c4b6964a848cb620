#include "app/render_plan.h"

#include "app/frame_loop.h"
#include "app/render_job.h"
#include "app/render_output_folder.h"
#include "app/signals.h"

namespace flythrough {

namespace {

// -o OUT.mp4: the options that make sense only for a folder of frames are refused, and the video
// settings checked, before anything is loaded.
Status check_video_render(const RenderOptions& o) {
  const auto refuse = [](const std::string& option, const std::string& why) {
    return fail("", option, "not with a video output: " + why);
  };
  if (!o.chunk.empty() || o.chunks)
    return refuse(
        o.chunk.empty() ? "--chunks" : "--chunk",
        "a video is made in one run; render the chunks into a folder, then `flythrough encode FOLDER -o OUT.mp4`");
  if (o.skip_existing)
    return refuse("--skip-existing", "an encoded video cannot be resumed; render a clip with --frames instead");
  if (o.clean) return refuse("--clean", "it removes frame files from an output folder");
  if (o.threads != 0)
    return refuse("--threads", "it sets PNG encoder threads (the video has one encoder thread of its own)");
  if (o.camera.background == "transparent")
    return refuse("--background", "a video has no alpha channel; give a color, or render PNG frames");
  if (o.dataset.output.format != "png")
    return refuse("--format", "a video is its own format; render image frames into a folder");
  if (o.dataset.output.passes != "color")
    return refuse("--passes", "a video holds the color frames only; render the passes into a folder");
  if (!o.dataset.split.empty()) return refuse("--split", "dataset splits name image files; render into a folder");
  if (!o.dataset.output.annotations.empty())
    return refuse("--annotations", "annotations name image files; render into a folder");
  return prepare_video_output(o.out_dir, /*with_cameras=*/true);
}

}  // namespace

Result<RenderPlan> plan_render(const RenderOptions& options) {
  const bool video = is_video_file(options.out_dir);
  if (const std::string given = video_option_given(options.video); !video && !given.empty())
    return fail("", given, "applies to a video output (-o OUT with " + video_extensions_text() + ")");
  if (video)
    if (Status fits = check_video_render(options); !fits) return fail(fits.error());
  auto arguments = check_camera_arguments(options.camera, CameraOptionsFor::Render);
  if (!arguments) return fail(arguments.error());
  std::optional<InputReading> reading(std::in_place);  // only reading until the lighting is resolved
  auto inputs = load_inputs(arguments->files, load_options(options.camera, *arguments));
  if (!inputs) return fail(inputs.error());
  auto lighting = resolve_lighting(options.camera.lighting, arguments->background, path_file_environment(*inputs));
  if (!lighting) return fail(lighting.error());
  reading.reset();
  auto job = select_frames(options.frames, inputs->frame_count);
  if (!job) return fail(job.error());
  auto frames = frames_of_chunk(*job, {options.chunk, options.chunks, options.camera.quiet});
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
  RenderPlan plan{std::move(*arguments), std::move(*inputs),  std::move(*job),     std::move(*frames),
                  std::move(*dataset),   std::move(settings), std::move(*lighting)};
  // Every file the render writes passes the output rule before the first frame is drawn.
  if (!video)
    if (Status outputs = check_folder_outputs(options.out_dir, plan); !outputs) return fail(outputs.error());
  return plan;
}

}  // namespace flythrough
