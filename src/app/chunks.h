// Splitting one render job over many machines: `render --chunk I/N` renders the I-th of N
// contiguous, near-equal parts of the job's frame set (the frames --frames selects, all frames when
// absent), so chunks of one job never overlap and together cover it. `--chunk auto` takes I and N
// from a scheduler's environment (Slurm array tasks, or Kubernetes Indexed Jobs with --chunks N).
// `flythrough frames --chunks N` prints the same parts as --frames specs.
//
//   auto chunk = parse_chunk("2/4");                         // {index 2, count 4}
//   FrameSet mine = chunk_frames(FrameSet::grid(10), *chunk);   // {5, 6} (sizes 3, 3, 2, 2)
//   std::string spec = frame_spec_text(mine);                    // "5-6"
#pragma once

#include "app/frame_spec.h"
#include "base/error.h"

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace flythrough {

struct Chunk {
  int index = 0;  // 0-based, < count
  int count = 1;  // >= 1
};

// "I/N" with 0 <= I < N; the reason in Error::what names what is wrong. "auto" is not handled here.
Result<Chunk> parse_chunk(std::string_view text);

// Reads an environment variable; the default is std::getenv. Tests pass their own.
using EnvLookup = std::function<std::optional<std::string>(const char* name)>;
std::optional<std::string> process_env(const char* name);

// Where a scheduler's task index comes from, for the log line.
struct AutoChunk {
  Chunk chunk;
  std::string source;  // e.g. "SLURM_ARRAY_TASK_ID=2, SLURM_ARRAY_TASK_COUNT=4"
};

// `--chunk auto`: Slurm's SLURM_ARRAY_TASK_ID / SLURM_ARRAY_TASK_COUNT (the array must start at 0:
// --array=0-N-1, as scripts/slurm/render-array.sbatch documents), else Kubernetes'
// JOB_COMPLETION_INDEX with `chunks` (--chunks N, required for it). Fails when neither is set.
Result<AutoChunk> chunk_from_environment(std::optional<int> chunks, const EnvLookup& env = process_env);

// The scheduler variables that are set, for a note when --chunk is absent but they are present
// (the chunk is used only when asked with --chunk auto); "" when none is set.
std::string scheduler_variables_present(const EnvLookup& env = process_env);

// The chunk's part of `frames`: part i holds floor(n/N) frames, plus one for i < n % N. O(runs).
FrameSet chunk_frames(const FrameSet& frames, Chunk chunk);

// frame_spec_text (frame_spec.h) of sorted, unique frames held in a list (render's, tests').
std::string frame_spec_text(const std::vector<int>& frames);

}  // namespace flythrough
