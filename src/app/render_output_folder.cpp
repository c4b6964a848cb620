#include "app/render_output_folder.h"

#include "app/cameras_json.h"
#include "app/dataset_split.h"
#include "app/frame_files.h"
#include "app/frame_spec.h"
#include "app/render_job.h"

#include "image/atomic_file.h"

#include <algorithm>
#include <climits>
#include <filesystem>
#include <iostream>

namespace flythrough {

namespace fs = std::filesystem;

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

namespace {

// The frame files of this run (`frames`, each with every pass of `spec`) that something other than
// a regular file stands in: found by listing the folder once, so the check costs one look per file
// already there, not one per frame of a long job.
Status check_frame_files(const std::string& dir, const RenderPlan& plan) {
  const int total = plan.inputs.frame_count;
  const std::vector<FrameFile> files = frame_files(plan.dataset.spec);
  const auto written_here = [&](const std::string& name) {
    const auto index = frame_index(name, total);
    if (!index || *index > INT_MAX) return false;
    const int frame = int(*index);
    return std::find(plan.frames.begin(), plan.frames.end(), frame) != plan.frames.end() &&
           std::any_of(files.begin(), files.end(),
                       [&](const FrameFile& f) { return frame_file_name(frame, total, f.suffix) == name; });
  };
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    // The entry's own type (a link is not followed): only a regular file is replaced.
    if (fs::is_regular_file(it->symlink_status(ec)) || !written_here(it->path().filename().string())) continue;
    if (Status ok = check_output_file(it->path().string()); !ok) return ok;
  }
  return {};
}

}  // namespace

Status check_folder_outputs(const std::string& dir, const RenderPlan& plan) {
  std::vector<std::string> names{"sequence.json", "cameras.json"};
  if (plan.dataset.split)
    for (const char* split : kSplitNames) names.push_back(std::string("transforms_") + split + ".json");
  if (plan.dataset.spec.coco) names.push_back("coco_instances.json");
  for (const std::string& name : names)
    if (Status ok = check_output_file((fs::path(dir) / name).string()); !ok) return ok;
  return check_frame_files(dir, plan);
}

Status write_job_files(const std::string& out_dir, const RenderPlan& plan) {
  const ImageSize size = plan.arguments.size;
  SequenceRecord fresh = job_record(plan.inputs, plan.job, plan.arguments);
  fresh.format = plan.dataset.spec.format_name();
  fresh.passes = plan.dataset.spec.pass_names();
  fresh.annotations = plan.dataset.spec.annotation_names();
  fresh.classes = plan.dataset.classes;
  const SequenceRecord record = recorded_job(out_dir, fresh);
  const Status sequence = write_file_atomically((fs::path(out_dir) / "sequence.json").string(), sequence_json(record));
  if (!sequence) return sequence;
  auto job = record_frames(record);
  if (!job) return fail(job.error());
  const Status cameras =
      write_file_atomically((fs::path(out_dir) / "cameras.json").string(),
                            cameras_json(plan.inputs.path, plan.inputs.fps, size.width, size.height, *job,
                                         plan.inputs.frame_count, dataset_fields(plan.dataset, plan.inputs.scene)));
  if (!cameras) return cameras;
  return write_split_files(out_dir, plan.dataset, plan.inputs, size.width, size.height, *job);
}

void report_stale_frames(const std::string& out_dir, int total, bool clean, bool quiet) {
  if (clean) {
    const int removed = remove_frames_past_the_grid(out_dir, total);
    if (removed > 0 && !quiet)
      std::cerr << "flythrough: " << one_line(out_dir) << ": removed " << removed
                << " frames left from an earlier render (--clean)\n";
    return;
  }
  const auto stale = frames_past_the_grid(out_dir, total);
  if (!stale.empty() && !quiet)
    std::cerr << "flythrough: warning: " << one_line(out_dir) << ": frames " << frame_ranges(stale)
              << " are left from an earlier render (this path has " << total << " frames; --clean removes them)\n";
}

}  // namespace flythrough
