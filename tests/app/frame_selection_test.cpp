// The frame loop's frame list (frame_loop.h), GL-free: --frames selection and --skip-existing.
#include "app/frame_loop.h"

#include <gtest/gtest.h>

#include <set>

namespace flythrough {
namespace {

TEST(SelectFrames, EmptySpecIsEveryFrame) {
  auto frames = select_frames("", 4);
  ASSERT_TRUE(frames);
  EXPECT_EQ(frames->to_vector(), (std::vector<int>{0, 1, 2, 3}));
  EXPECT_TRUE(select_frames("", 0)->empty());
}

TEST(SelectFrames, SpecIsParsedAndClamped) {
  auto frames = select_frames("8-20:4,1", 14);
  ASSERT_TRUE(frames);
  EXPECT_EQ(frames->to_vector(), (std::vector<int>{1, 8, 12}));
  EXPECT_TRUE(select_frames("50-60", 14)->empty());  // a farm's overshooting last chunk
}

TEST(SelectFrames, ErrorsNameTheOption) {
  auto frames = select_frames("5-2", 14);
  ASSERT_FALSE(frames);
  EXPECT_EQ(frames.error().message(), "--frames: \"5-2\": start is after end");
}

TEST(DropFrames, KeepsOrderAndDropsDone) {
  const std::set<int> done = {0, 3};
  EXPECT_EQ(drop_frames(FrameSet::grid(5), [&](int k) { return done.count(k) > 0; }), (std::vector<int>{1, 2, 4}));
  EXPECT_EQ(drop_frames(FrameSet::of({1, 2}), [](int) { return false; }), (std::vector<int>{1, 2}));
}

}  // namespace
}  // namespace flythrough
