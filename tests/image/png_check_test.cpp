// png_file_is_complete (png_check.h): what --skip-existing accepts as a finished frame. Exact
// byte-level cases, no tolerance: each either is or is not a whole PNG of the shape asked for.
#include "image/png_check.h"
#include "image/png_io.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <sys/stat.h>

#include <filesystem>
#include <fstream>

namespace flythrough {
namespace {

Image small_image(int width, int height, int channels) {
  Image image;
  image.width = width;
  image.height = height;
  image.channels = channels;
  image.pixels.assign(size_t(width) * height * channels, 7);
  return image;
}

TEST(PngCheck, OnlyWholeFramesOfTheRightShapePass) {
  test::ScratchDir dir;
  const std::string frame = dir.file("frame_00000.png");
  ASSERT_TRUE(write_png(frame, small_image(32, 18, 3)));
  EXPECT_TRUE(png_file_is_complete(frame, {32, 18, 3}));
  EXPECT_FALSE(png_file_is_complete(frame, {32, 18, 4})) << "RGB is not the RGBA a transparent render writes";
  EXPECT_FALSE(png_file_is_complete(frame, {64, 36, 3})) << "a frame of another --size";

  const auto size = std::filesystem::file_size(frame);
  std::filesystem::resize_file(frame, size - 1);
  EXPECT_FALSE(png_file_is_complete(frame, {32, 18, 3})) << "cut short by one byte";
  std::filesystem::resize_file(frame, 0);
  EXPECT_FALSE(png_file_is_complete(frame, {32, 18, 3})) << "empty";
  EXPECT_FALSE(png_file_is_complete(dir.file("missing.png"), {32, 18, 3}));
  const std::string fifo = dir.file("fifo.png");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_FALSE(png_file_is_complete(fifo, {32, 18, 3})) << "a FIFO must fail at once, not block";
}

// compare's inputs: FIFOs and devices are refused before any read (a FIFO would block forever,
// /dev/zero read until memory runs out), and a file over the size limit is refused by its size.
TEST(PngCheck, ReadPngRefusesWhatIsNotARegularFile) {
  test::ScratchDir dir;
  const std::string fifo = dir.file("in.png");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(read_png(fifo).error, fifo + ": file: is a FIFO, expected a regular PNG file");
  const std::string zero = dir.file("zero.png");
  std::filesystem::create_symlink("/dev/zero", zero);
  EXPECT_EQ(read_png(zero).error, zero + ": file: is a device, expected a regular PNG file");
  const std::string frame = dir.file("f.png");
  ASSERT_TRUE(write_png(frame, small_image(4, 4, 3)));
  PngReadLimits limits;
  limits.max_file_bytes = 10;
  EXPECT_EQ(read_png(frame, limits).error.rfind(frame + ": file: too large (", 0), 0u) << read_png(frame, limits).error;
}

}  // namespace
}  // namespace flythrough
