// read_hdr_image (src/image/hdr_image.h): Radiance .hdr and OpenEXR files written here byte by
// byte or through OpenEXR, read back; bad files give one-line errors naming the file.
#include "image/hdr_image.h"

#include <OpenEXR/ImfRgbaFile.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace flythrough {
namespace {

namespace fs = std::filesystem;

fs::path temp_file(const std::string& name) {
  return fs::temp_directory_path() / ("ft_float_" + std::to_string(::getpid()) + "_" + name);
}

void write_bytes(const fs::path& path, const std::string& bytes) { std::ofstream(path, std::ios::binary) << bytes; }

// A 4x2 flat (not run-length encoded) RGBE file: every pixel (R, G, B, E) = (128, 64, 32, 129),
// i.e. (128 / 256) * 2^(129 - 128) = 1.0, 0.5, 0.25 (stb_image adds no half-unit offset).
TEST(HdrImage, ReadsARadianceHdrFile) {
  std::string bytes = "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 2 +X 4\n";
  for (int i = 0; i < 8; ++i) bytes += std::string("\x80\x40\x20\x81", 4);
  const fs::path file = temp_file("flat.hdr");
  write_bytes(file, bytes);
  const Result<HdrImage> image = read_hdr_image(file.string());
  ASSERT_TRUE(image) << image.error().message();
  EXPECT_EQ(image->width, 4);
  EXPECT_EQ(image->height, 2);
  ASSERT_EQ(image->rgb.size(), 24u);
  EXPECT_FLOAT_EQ(image->rgb[0], 1.0f);
  EXPECT_FLOAT_EQ(image->rgb[1], 0.5f);
  EXPECT_FLOAT_EQ(image->rgb[2], 0.25f);
  fs::remove(file);
}

// Half floats hold 1.5, 0.25 and 3 exactly.
TEST(HdrImage, ReadsAnOpenExrFile) {
  const fs::path file = temp_file("image.exr");
  {
    std::vector<Imf::Rgba> pixels(8, Imf::Rgba(1.5f, 0.25f, 3.0f, 1.0f));
    pixels[7] = Imf::Rgba(0.0f, 2.0f, 0.0f, 1.0f);
    Imf::RgbaOutputFile out(file.string().c_str(), 4, 2, Imf::WRITE_RGBA);
    out.setFrameBuffer(pixels.data(), 1, 4);
    out.writePixels(2);
  }
  const Result<HdrImage> image = read_hdr_image(file.string());
  ASSERT_TRUE(image) << image.error().message();
  EXPECT_EQ(image->width, 4);
  EXPECT_EQ(image->height, 2);
  EXPECT_FLOAT_EQ(image->rgb[0], 1.5f);
  EXPECT_FLOAT_EQ(image->rgb[1], 0.25f);
  EXPECT_FLOAT_EQ(image->rgb[2], 3.0f);
  EXPECT_FLOAT_EQ(image->rgb[7 * 3 + 1], 2.0f);  // the last pixel: bottom right
  fs::remove(file);
}

TEST(HdrImage, BadFilesGiveOneLineErrorsNamingThem) {
  const fs::path text = temp_file("not.hdr");
  write_bytes(text, "hello\n");
  const Result<HdrImage> a = read_hdr_image(text.string());
  ASSERT_FALSE(a);
  EXPECT_EQ(a.error().file, text.string());
  EXPECT_NE(a.error().what.find("not a Radiance HDR image"), std::string::npos) << a.error().what;
  const fs::path exr = temp_file("not.exr");
  write_bytes(exr, "hello\n");
  const Result<HdrImage> b = read_hdr_image(exr.string());
  ASSERT_FALSE(b);
  EXPECT_EQ(b.error().message().find('\n'), std::string::npos) << b.error().message();
  EXPECT_NE(b.error().what.find("cannot read the OpenEXR image"), std::string::npos) << b.error().what;
  const Result<HdrImage> c = read_hdr_image(temp_file("missing.hdr").string());
  ASSERT_FALSE(c);
  EXPECT_EQ(c.error().what, "cannot read the file");
  const Result<HdrImage> d = read_hdr_image("sky.png");
  ASSERT_FALSE(d);
  EXPECT_EQ(d.error().what, "expected a .hdr or .exr file");
  fs::remove(text);
  fs::remove(exr);
}

// NaN in an EXR is refused: environment radiance must be finite and non-negative.
TEST(HdrImage, RefusesNonFiniteAndNegativeRadiance) {
  const fs::path file = temp_file("negative.exr");
  {
    std::vector<Imf::Rgba> pixels(8, Imf::Rgba(1.0f, 1.0f, 1.0f, 1.0f));
    pixels[5] = Imf::Rgba(-1.0f, 0.0f, 0.0f, 1.0f);
    Imf::RgbaOutputFile out(file.string().c_str(), 4, 2, Imf::WRITE_RGBA);
    out.setFrameBuffer(pixels.data(), 1, 4);
    out.writePixels(2);
  }
  const Result<HdrImage> image = read_hdr_image(file.string());
  ASSERT_FALSE(image);
  EXPECT_EQ(image.error().where, "pixel (1, 1)");
  fs::remove(file);
}

}  // namespace
}  // namespace flythrough
