// StreamingFile (image/atomic_file.h, the file the video writer fills): a file written in pieces
// appears under its final name only when committed, never partial; dropped or failed, it leaves nothing.
#include "image/atomic_file.h"
#include "app/run_command.h"
#include "image/test_support.h"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <unistd.h>

#include <filesystem>

namespace flythrough {
namespace {

std::string contents(const std::string& path) { return test::slurp(path); }

TEST(StreamingFile, AppearsUnderTheFinalNameOnlyWhenCommitted) {
  test::ScratchDir dir;
  const std::string path = dir.file("clip.mp4");
  ASSERT_TRUE(write_file_atomically(path, std::string_view("old")).has_value());
  auto file = StreamingFile::create(path);
  ASSERT_TRUE(file.has_value()) << file.error().message();
  ASSERT_EQ(::write(file->fd(), "header", 6), 6);
  ASSERT_EQ(::lseek(file->fd(), 0, SEEK_SET), 0);  // a muxer rewrites its header at the end
  ASSERT_EQ(::write(file->fd(), "HEADER+data", 11), 11);
  EXPECT_EQ(contents(path), "old");  // the earlier file stays until the commit
  EXPECT_TRUE(std::filesystem::exists(file->temporary()));
  ASSERT_TRUE(file->commit().has_value());
  EXPECT_EQ(contents(path), "HEADER+data");
  EXPECT_EQ(test::list_folder(dir.path()), (std::set<std::string>{"clip.mp4"}));
  EXPECT_FALSE(file->commit().has_value());  // once only
}

TEST(StreamingFile, DroppedOrDiscardedLeavesNothing) {
  test::ScratchDir dir;
  {
    auto file = StreamingFile::create(dir.file("a.mp4"));
    ASSERT_TRUE(file.has_value());
    ASSERT_EQ(::write(file->fd(), "partial", 7), 7);
  }
  auto file = StreamingFile::create(dir.file("b.mp4"));
  ASSERT_TRUE(file.has_value());
  file->discard();
  EXPECT_TRUE(test::list_folder(dir.path()).empty());
}

TEST(StreamingFile, OnlyARegularFileIsReplaced) {
  test::ScratchDir dir;
  std::filesystem::create_directory(dir.file("clip.mp4"));
  const auto refused = StreamingFile::create(dir.file("clip.mp4"));
  ASSERT_FALSE(refused.has_value());
  EXPECT_EQ(refused.error().what, "cannot write: a folder is in the way");
  // A folder that appears while the file is written is refused at the commit, and nothing is left.
  auto file = StreamingFile::create(dir.file("late.mp4"));
  ASSERT_TRUE(file.has_value());
  std::filesystem::create_directory(dir.file("late.mp4"));
  const Status committed = file->commit();
  ASSERT_FALSE(committed.has_value());
  EXPECT_EQ(committed.error().what, "cannot write: a folder is in the way");
  EXPECT_EQ(test::list_folder(dir.path()), (std::set<std::string>{"clip.mp4", "late.mp4"}));
}

}  // namespace
}  // namespace flythrough
