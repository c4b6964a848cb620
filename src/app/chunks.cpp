#include "app/chunks.h"

#include <algorithm>
#include <charconv>
#include <cstdlib>

namespace flythrough {

namespace {

// A decimal integer filling all of text, in [min, max].
std::optional<int> parse_int(std::string_view text, int min, int max) {
  int value = 0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || ec != std::errc() || ptr != text.data() + text.size()) return std::nullopt;
  if (value < min || value > max) return std::nullopt;
  return value;
}

// NAME=VALUE for a message: the value is the scheduler's, so control bytes are escaped (one_line)
// and a newline in it cannot split the error over two lines.
std::string variable_text(const char* name, const std::string& value) {
  return std::string(name) + "=" + one_line(value);
}

// Chunk counts beyond this are refused: no farm runs a million tasks for one sequence.
constexpr int kMaxChunks = 1000000;

}  // namespace

Result<Chunk> parse_chunk(std::string_view text) {
  const size_t slash = text.find('/');
  const auto count = slash == std::string_view::npos ? std::nullopt : parse_int(text.substr(slash + 1), 1, kMaxChunks);
  if (!count) return fail("", "", "expected I/N with 0 <= I < N <= 1000000, or auto, got " + quoted(text));
  const auto index = parse_int(text.substr(0, slash), 0, *count - 1);
  if (!index) return fail("", "", "chunk index must be in 0.." + std::to_string(*count - 1) + ", got " + quoted(text));
  return Chunk{*index, *count};
}

std::optional<std::string> process_env(const char* name) {
  const char* value = std::getenv(name);
  if (value == nullptr || *value == '\0') return std::nullopt;
  return std::string(value);
}

Result<AutoChunk> chunk_from_environment(std::optional<int> chunks, const EnvLookup& env) {
  const auto slurm_id = env("SLURM_ARRAY_TASK_ID");
  const auto slurm_count = env("SLURM_ARRAY_TASK_COUNT");
  if (slurm_id && slurm_count) {
    const std::string source =
        variable_text("SLURM_ARRAY_TASK_ID", *slurm_id) + ", " + variable_text("SLURM_ARRAY_TASK_COUNT", *slurm_count);
    auto chunk = parse_chunk(*slurm_id + "/" + *slurm_count);
    if (!chunk) return fail("", "", source + ": " + chunk.error().what + " (submit with --array=0-N-1)");
    if (chunks && *chunks != chunk->count)
      return fail("", "", source + " disagrees with --chunks " + std::to_string(*chunks));
    return AutoChunk{*chunk, source};
  }
  if (const auto index = env("JOB_COMPLETION_INDEX")) {
    const std::string source = variable_text("JOB_COMPLETION_INDEX", *index);
    if (!chunks) return fail("", "", source + " is set: give the number of completions with --chunks N");
    auto chunk = parse_chunk(*index + "/" + std::to_string(*chunks));
    if (!chunk) return fail("", "", source + ": " + chunk.error().what);
    return AutoChunk{*chunk, source + ", --chunks " + std::to_string(*chunks)};
  }
  return fail("", "",
              "--chunk auto: none of SLURM_ARRAY_TASK_ID + SLURM_ARRAY_TASK_COUNT or "
              "JOB_COMPLETION_INDEX is set");
}

std::string scheduler_variables_present(const EnvLookup& env) {
  std::string present;
  for (const char* name : {"SLURM_ARRAY_TASK_ID", "SLURM_ARRAY_TASK_COUNT", "JOB_COMPLETION_INDEX"}) {
    const auto value = env(name);
    if (!value) continue;
    if (!present.empty()) present += ", ";
    present += variable_text(name, *value);
  }
  return present;
}

FrameSet chunk_frames(const FrameSet& frames, Chunk chunk) {
  const long long n = frames.size(), parts = chunk.count, i = chunk.index;
  const long long base = n / parts, extra = n % parts;
  return frames.part(i * base + std::min(i, extra), base + (i < extra ? 1 : 0));
}

std::string frame_spec_text(const std::vector<int>& frames) { return frame_spec_text(FrameSet::of(frames)); }

}  // namespace flythrough
