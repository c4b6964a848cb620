// The frame headers --skip-existing and verify read (image_header.h): each kind's size and layout
// from its header alone, the end marker that says a file is whole, and the files that are not ours.
// Exact byte-level cases, no tolerance: each either is or is not a whole frame of the size asked for.
#include "image/exr_io.h"
#include "image/image_header.h"
#include "image/jpeg_io.h"
#include "image/png_io.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <string>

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

// What a frame of each kind declares, read without decoding it.
TEST(ImageHeader, EachKindsSizeAndLayoutFromItsHeader) {
  test::ScratchDir dir;
  const std::string png = dir.file("f.png"), rgba = dir.file("a.png"), jpeg = dir.file("f.jpg"),
                    exr = dir.file("f.exr");
  ASSERT_TRUE(write_png(png, small_image(32, 18, 3)));
  ASSERT_TRUE(write_png(rgba, small_image(8, 4, 4)));
  ASSERT_TRUE(write_jpeg(jpeg, small_image(40, 24, 3), 90));
  FloatImage depth{6, 2, 1, std::vector<float>(12, 1.5f)};
  ASSERT_TRUE(write_exr(exr, depth, {"Z"}, ExrPixel::Float));
  const struct {
    std::string file;
    ImageKind kind;
    int width, height, channels, bit_depth;
  } cases[] = {{png, ImageKind::Png, 32, 18, 3, 8},
               {rgba, ImageKind::Png, 8, 4, 4, 8},
               {jpeg, ImageKind::Jpeg, 40, 24, 3, 8},
               {exr, ImageKind::Exr, 6, 2, 1, 32}};
  for (const auto& c : cases) {
    const auto header = read_image_header(c.file);
    ASSERT_TRUE(header) << c.file << ": " << header.error().message();
    EXPECT_EQ(header->kind, c.kind) << c.file;
    EXPECT_EQ(header->width, c.width) << c.file;
    EXPECT_EQ(header->height, c.height) << c.file;
    EXPECT_EQ(header->channels, c.channels) << c.file;
    EXPECT_EQ(header->bit_depth, c.bit_depth) << c.file;
    EXPECT_TRUE(image_file_is_complete(c.file, c.kind)) << c.file;
  }
}

// A frame cut short keeps its header but loses its end; an empty file, a FIFO and another format
// are refused at once (a FIFO must not block verify).
TEST(ImageHeader, CutShortEmptyFifoAndForeignFiles) {
  test::ScratchDir dir;
  const std::string png = dir.file("f.png"), jpeg = dir.file("f.jpg");
  ASSERT_TRUE(write_png(png, small_image(32, 18, 3)));
  ASSERT_TRUE(write_jpeg(jpeg, small_image(32, 18, 3), 90));
  for (const std::string& file : {png, jpeg}) {
    std::filesystem::resize_file(file, std::filesystem::file_size(file) - 1);
    EXPECT_TRUE(read_image_header(file)) << file << ": the header is still there";
    EXPECT_FALSE(image_file_is_complete(file, file == png ? ImageKind::Png : ImageKind::Jpeg)) << file;
    std::filesystem::resize_file(file, 0);
    EXPECT_FALSE(read_image_header(file)) << file << ": empty";
  }
  const std::string fifo = dir.file("fifo.png");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const auto piped = read_image_header(fifo);
  ASSERT_FALSE(piped);
  EXPECT_NE(piped.error().message().find("is a FIFO"), std::string::npos) << piped.error().message();
  const std::string gif = dir.file("f.gif");
  std::ofstream(gif) << "GIF89a" << std::string(20, '\0');
  EXPECT_FALSE(read_image_header(gif));
  EXPECT_FALSE(read_image_header(dir.file("missing.png")));
}

// A PNG header with a bit depth its color type does not allow (0 was read as a header without
// channels: frame_header_fuzzer) is refused; the allowed ones are read.
TEST(ImageHeader, PngBitDepthMustSuitTheColorType) {
  const auto header = [](int depth, int color) {
    std::vector<std::uint8_t> b = {0x89,
                                   'P',
                                   'N',
                                   'G',
                                   '\r',
                                   '\n',
                                   0x1a,
                                   '\n',
                                   0,
                                   0,
                                   0,
                                   13,
                                   'I',
                                   'H',
                                   'D',
                                   'R',
                                   0,
                                   0,
                                   0,
                                   8,
                                   0,
                                   0,
                                   0,
                                   8,
                                   std::uint8_t(depth),
                                   std::uint8_t(color),
                                   0,
                                   0,
                                   0};
    return parse_image_header(b);
  };
  EXPECT_TRUE(header(8, 2));
  EXPECT_TRUE(header(16, 6));
  EXPECT_TRUE(header(1, 0));
  EXPECT_TRUE(header(4, 3));
  EXPECT_FALSE(header(0, 0));
  EXPECT_FALSE(header(16, 3));
  EXPECT_FALSE(header(4, 2));
  EXPECT_EQ(header(0, 2).error().what, "PNG header: bit depth 0 with color type 2");
}

// compare's inputs: FIFOs and devices are refused before any read (a FIFO would block forever,
// /dev/zero read until memory runs out), and a file over the size limit is refused by its size.
TEST(ReadPng, RefusesWhatIsNotARegularFile) {
  test::ScratchDir dir;
  const std::string fifo = dir.file("in.png");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(read_png(fifo).error().message(), fifo + ": file: is a FIFO, expected a regular PNG file");
  const std::string zero = dir.file("zero.png");
  std::filesystem::create_symlink("/dev/zero", zero);
  EXPECT_EQ(read_png(zero).error().message(), zero + ": file: is a device, expected a regular PNG file");
  const std::string frame = dir.file("f.png");
  ASSERT_TRUE(write_png(frame, small_image(4, 4, 3)));
  PngReadLimits limits;
  limits.max_file_bytes = 10;
  const auto too_large = read_png(frame, limits);
  ASSERT_FALSE(too_large);
  EXPECT_EQ(too_large.error().message().rfind(frame + ": file: too large (", 0), 0u) << too_large.error().message();
}

}  // namespace
}  // namespace flythrough
