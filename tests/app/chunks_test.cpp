// Chunking one render job for a farm (app/chunks.h): chunks cover the frame set exactly once, in
// order, with sizes differing by at most one; the scheduler variables map to the right chunk.
#include "app/chunks.h"
#include "app/frame_spec.h"

#include <gtest/gtest.h>

#include <map>
#include <numeric>

namespace flythrough {
namespace {

std::vector<int> iota_frames(int n) {
  std::vector<int> frames(static_cast<size_t>(n));
  std::iota(frames.begin(), frames.end(), 0);
  return frames;
}

EnvLookup env_of(std::map<std::string, std::string> values) {
  return [values](const char* name) -> std::optional<std::string> {
    const auto it = values.find(name);
    if (it == values.end()) return std::nullopt;
    return it->second;
  };
}

TEST(Chunks, ParseAcceptsIndexBelowCount) {
  const auto chunk = parse_chunk("2/4");
  ASSERT_TRUE(chunk);
  EXPECT_EQ(chunk->index, 2);
  EXPECT_EQ(chunk->count, 4);
  for (const char* bad : {"4/4", "-1/4", "1/0", "1", "a/b", "1/4x", "", "/", "1/1000001"})
    EXPECT_FALSE(parse_chunk(bad)) << bad;
}

TEST(Chunks, PartsCoverTheFramesOnceWithNearEqualSizes) {
  for (int n : {0, 1, 7, 10, 901}) {
    for (int count : {1, 2, 3, 4, 7, 16}) {
      const auto frames = iota_frames(n);
      std::vector<int> joined;
      size_t smallest = frames.size(), largest = 0;
      for (int i = 0; i < count; ++i) {
        const auto part = chunk_frames(FrameSet::of(frames), {i, count}).to_vector();
        joined.insert(joined.end(), part.begin(), part.end());
        smallest = std::min(smallest, part.size());
        largest = std::max(largest, part.size());
      }
      EXPECT_EQ(joined, frames) << "n=" << n << " count=" << count;
      EXPECT_LE(largest - smallest, 1u) << "n=" << n << " count=" << count;
    }
  }
  // 10 frames in 4 parts: 3, 3, 2, 2 (the first n % N parts get one more).
  EXPECT_EQ(chunk_frames(FrameSet::grid(10), {1, 4}).to_vector(), (std::vector<int>{3, 4, 5}));
  EXPECT_EQ(chunk_frames(FrameSet::grid(10), {3, 4}).to_vector(), (std::vector<int>{8, 9}));
}

TEST(Chunks, SpecTextRoundTripsThroughTheFrameSpecParser) {
  EXPECT_EQ(frame_spec_text(std::vector<int>{}), "");
  EXPECT_EQ(frame_spec_text({5}), "5");
  EXPECT_EQ(frame_spec_text({0, 1}), "0-1");
  EXPECT_EQ(frame_spec_text({0, 2, 4, 6, 7}), "0-6:2,7");
  EXPECT_EQ(frame_spec_text({0, 30, 60, 90}), "0-90:30");
  EXPECT_EQ(frame_spec_text({1, 5, 6, 7, 20}), "1,5-7,20");
  const std::vector<std::vector<int>> lists = {{0, 3}, {3, 4, 5, 9, 11, 13, 40}, iota_frames(901), {2, 3, 10, 17, 24}};
  for (const auto& frames : lists) {
    const std::string spec = frame_spec_text(frames);
    const auto parsed = parse_frame_spec(spec, 100000);
    ASSERT_TRUE(parsed) << spec;
    EXPECT_EQ(parsed->to_vector(), frames) << spec;
  }
}

TEST(Chunks, SlurmArrayVariablesGiveTheChunk) {
  const auto chunk =
      chunk_from_environment(std::nullopt, env_of({{"SLURM_ARRAY_TASK_ID", "3"}, {"SLURM_ARRAY_TASK_COUNT", "4"}}));
  ASSERT_TRUE(chunk) << chunk.error().what;
  EXPECT_EQ(chunk->chunk.index, 3);
  EXPECT_EQ(chunk->chunk.count, 4);
  EXPECT_EQ(chunk->source, "SLURM_ARRAY_TASK_ID=3, SLURM_ARRAY_TASK_COUNT=4");
  // An array that does not start at 0 (--array=1-4) gives an index equal to the count: refused.
  EXPECT_FALSE(
      chunk_from_environment(std::nullopt, env_of({{"SLURM_ARRAY_TASK_ID", "4"}, {"SLURM_ARRAY_TASK_COUNT", "4"}})));
  EXPECT_FALSE(chunk_from_environment(5, env_of({{"SLURM_ARRAY_TASK_ID", "1"}, {"SLURM_ARRAY_TASK_COUNT", "4"}})));
}

TEST(Chunks, KubernetesIndexNeedsTheChunkCount) {
  EXPECT_FALSE(chunk_from_environment(std::nullopt, env_of({{"JOB_COMPLETION_INDEX", "2"}})));
  const auto chunk = chunk_from_environment(8, env_of({{"JOB_COMPLETION_INDEX", "2"}}));
  ASSERT_TRUE(chunk);
  EXPECT_EQ(chunk->chunk.index, 2);
  EXPECT_EQ(chunk->chunk.count, 8);
  EXPECT_FALSE(chunk_from_environment(8, env_of({{"JOB_COMPLETION_INDEX", "8"}})));
  EXPECT_FALSE(chunk_from_environment(std::nullopt, env_of({})));
  EXPECT_EQ(scheduler_variables_present(env_of({})), "");
  EXPECT_EQ(scheduler_variables_present(env_of({{"JOB_COMPLETION_INDEX", "2"}})), "JOB_COMPLETION_INDEX=2");
}

// A scheduler's value is quoted escaped (one_line): a newline in it cannot split the error (issue 27).
TEST(Chunks, AVariableWithANewlineGivesAOneLineError) {
  const auto chunk = chunk_from_environment(
      std::nullopt, env_of({{"SLURM_ARRAY_TASK_ID", "0\n1"}, {"SLURM_ARRAY_TASK_COUNT", "2\r"}}));
  ASSERT_FALSE(chunk);
  EXPECT_EQ(chunk.error().what.find_first_of("\n\r"), std::string::npos) << chunk.error().what;
  EXPECT_EQ(chunk.error().what.rfind("SLURM_ARRAY_TASK_ID=0\\u000a1, SLURM_ARRAY_TASK_COUNT=2\\u000d: ", 0), 0u)
      << chunk.error().what;
  const auto index = chunk_from_environment(4, env_of({{"JOB_COMPLETION_INDEX", "1\n"}}));
  ASSERT_FALSE(index);
  EXPECT_EQ(index.error().what.rfind("JOB_COMPLETION_INDEX=1\\u000a: ", 0), 0u) << index.error().what;
  EXPECT_EQ(scheduler_variables_present(env_of({{"JOB_COMPLETION_INDEX", "2\n3"}})), "JOB_COMPLETION_INDEX=2\\u000a3");
}

}  // namespace
}  // namespace flythrough
