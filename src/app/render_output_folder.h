// What `render` writes into a folder output besides the frames: the folder made and probed for
// writing before anything is loaded into it, the job's sequence.json and cameras.json (and the
// dataset's split files), and what to do with frames an earlier, longer render left there.
//
//   if (Status ok = prepare_output_folder(out_dir); !ok) ...            // exit 2
//   if (Status ok = check_folder_outputs(out_dir, plan); !ok) ...       // exit 2
//   if (Status ok = write_job_files(out_dir, plan); !ok) ...            // exit 1
//   report_stale_frames(out_dir, plan.inputs.frame_count, clean, quiet);
#pragma once

#include "app/render_plan.h"
#include "base/error.h"

#include <string>

namespace flythrough {

// Fails when OUTDIR cannot be created or written.
Status prepare_output_folder(const std::string& dir);

// Every file this render writes into OUTDIR, checked by the one output rule (check_output_file)
// before anything is drawn, so an output in the way is exit 2, not a failure after the render:
// sequence.json, cameras.json, the split's transforms_*.json, and this run's frames with every pass.
Status check_folder_outputs(const std::string& dir, const RenderPlan& plan);

// sequence.json and cameras.json describe the whole job, not this chunk: every chunk writes the
// same bytes, atomically, so any of them may finish last.
Status write_job_files(const std::string& out_dir, const RenderPlan& plan);

// Frames past this path's grid of `total` frames, left by an earlier render of a longer path:
// `clean` removes them, otherwise a warning names them (a dataset loader would pick them up).
void report_stale_frames(const std::string& out_dir, int total, bool clean, bool quiet);

}  // namespace flythrough
