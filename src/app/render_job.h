// One render job as every chunk of it sees it: the frame set it asked for (--frames), this run's part
// of it (--chunk), what OUTDIR/sequence.json records of it, and --deterministic's pinned llvmpipe.
// `render` uses these between planning and drawing; `verify` rebuilds the record to compare.
//
//   auto job = select_frames(options.frames, inputs.frame_count);          // the job's frame set
//   auto mine = frames_of_chunk(*job, {options.chunk, options.chunks}, env); // this chunk's part
//   SequenceRecord record = job_record(inputs, *job, arguments);
//   write_file_atomically(out_dir + "/sequence.json", sequence_json(record));
#pragma once

#include "app/chunks.h"
#include "app/render_inputs.h"
#include "app/sequence.h"

#include <optional>
#include <string>
#include <vector>

namespace flythrough {

struct ChunkArguments {
  std::string chunk;          // --chunk: "I/N", "auto", or "" (the whole job)
  std::optional<int> chunks;  // --chunks N, for --chunk auto from JOB_COMPLETION_INDEX
  bool quiet = false;         // no note about scheduler variables or the chunk taken
};

// This run's part of the job's frames. Without --chunk, scheduler variables that are set get a
// one-line note that they are ignored. Errors (bad I/N, auto without variables) name --chunk.
Result<FrameSet> frames_of_chunk(const FrameSet& job, const ChunkArguments& arguments,
                                 const EnvLookup& env = process_env);

// What sequence.json records of a job: frames, grid, size, channels, format, passes, input hashes.
SequenceRecord job_record(const LoadedInputs& inputs, const FrameSet& job, const CheckedArguments& arguments);

// The frames a record's job holds (its --frames spec over its grid; "" is an empty job).
Result<FrameSet> record_frames(const SequenceRecord& record);

// The job OUTDIR records when this run only re-renders part of it: when OUTDIR/sequence.json holds a
// job of the same inputs, grid and size whose frames include all of `record`'s, that job (so
// `render --frames SPEC` with the spec `verify` prints keeps the folder's record); else `record`.
SequenceRecord recorded_job(const std::string& out_dir, const SequenceRecord& record);

// The llvmpipe settings --deterministic pins: SSE4.1 code (what every x86-64 farm node since 2008
// runs; AVX/FMA round differently) at 128-bit vectors, the values the golden tests use.
inline constexpr const char* kDeterministicCpuCaps = "sse4.1";
inline constexpr const char* kDeterministicVectorWidth = "128";

// Sets GALLIUM_OVERRIDE_CPU_CAPS and LP_NATIVE_VECTOR_WIDTH (overwriting), to be called before the
// GL context exists: Mesa reads them once, when llvmpipe starts.
void pin_llvmpipe_cpu();

}  // namespace flythrough
