#include "app/render_job.h"

#include "app/frame_spec.h"
#include "motion/arc_length_spec.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <iostream>

namespace flythrough {

Result<FrameSet> frames_of_chunk(const FrameSet& job, const ChunkArguments& arguments, const EnvLookup& env) {
  // --chunks counts the chunks only where the scheduler gives just an index; elsewhere it would be
  // silently ignored, and a job meant to be split would render whole in every task.
  if (arguments.chunks && arguments.chunk != "auto")
    return fail("", "--chunks",
                "only with --chunk auto (I/N names the count itself; without --chunk the whole job renders)");
  if (arguments.chunk.empty()) {
    const std::string present = scheduler_variables_present(env);
    if (!present.empty() && !arguments.quiet)
      std::cerr << "flythrough: note: " << present
                << " set but ignored: this run renders the whole job unless given --chunk auto\n";
    return job;
  }
  if (arguments.chunk == "auto") {
    auto found = chunk_from_environment(arguments.chunks, env);
    if (!found) return fail("", "--chunk", found.error().what);
    if (!arguments.quiet)
      std::cerr << "flythrough: chunk " << found->chunk.index << "/" << found->chunk.count << " from " << found->source
                << "\n";
    return chunk_frames(job, found->chunk);
  }
  auto chunk = parse_chunk(arguments.chunk);
  if (!chunk) return fail("", "--chunk", chunk.error().what);
  return chunk_frames(job, *chunk);
}

SequenceRecord job_record(const LoadedInputs& inputs, const FrameSet& job, const CheckedArguments& arguments) {
  SequenceRecord record;
  record.frames = frame_spec_text(job);
  record.frame_count = job.size();
  record.grid_frames = inputs.frame_count;
  record.fps = inputs.fps;
  record.width = arguments.size.width;
  record.height = arguments.size.height;
  record.channels = arguments.background.transparent ? 4 : 3;
  record.scene = inputs.scene_identity;
  record.path = inputs.path_identity;
  if (arguments.arc_length) record.arc_length = describe(*arguments.arc_length);
  return record;
}

Result<FrameSet> record_frames(const SequenceRecord& record) {
  if (record.frames.empty()) return FrameSet{};
  return parse_frame_spec(record.frames, record.grid_frames);
}

SequenceRecord recorded_job(const std::string& out_dir, const SequenceRecord& record) {
  const std::string file = (std::filesystem::path(out_dir) / "sequence.json").string();
  if (!std::filesystem::exists(file)) return record;
  auto existing = read_sequence_json(file);
  if (!existing || existing->frames == record.frames) return record;
  const auto same_job = [&](SequenceRecord other) {
    other.frames = record.frames;
    other.frame_count = record.frame_count;
    return sequence_json(other) == sequence_json(record);
  };
  if (!same_job(*existing)) return record;
  auto theirs = record_frames(*existing);
  auto mine = record_frames(record);
  if (!theirs || !mine || !theirs->includes(*mine)) return record;
  return *existing;
}

void pin_llvmpipe_cpu() {
  ::setenv("GALLIUM_OVERRIDE_CPU_CAPS", kDeterministicCpuCaps, 1);
  ::setenv("LP_NATIVE_VECTOR_WIDTH", kDeterministicVectorWidth, 1);
}

}  // namespace flythrough
