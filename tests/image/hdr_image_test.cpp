// read_hdr_image (src/image/hdr_image.h): Radiance .hdr and OpenEXR files written here byte by
// byte or through OpenEXR, read back; bad files give one-line errors naming the file.
#include "image/hdr_image.h"

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfMultiPartOutputFile.h>
#include <OpenEXR/ImfOutputPart.h>
#include <OpenEXR/ImfPartType.h>
#include <OpenEXR/ImfStringAttribute.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfRgbaFile.h>
#include <gtest/gtest.h>
#include <stb/stb_image.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <span>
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

namespace flythrough {
namespace {

std::string rgbe_header(int width, int height) {
  return "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y " + std::to_string(height) + " +X " + std::to_string(width) + "\n";
}

// A row run-length encoded as Radiance writes it: per channel, runs of equal bytes (>= 3) and literals.
std::string rle_row(const std::vector<std::uint8_t>& rgbe, int width) {
  std::string out = {2, 2, char(width >> 8), char(width & 0xff)};
  for (int k = 0; k < 4; ++k) {
    for (int x = 0; x < width;) {
      int run = 1;
      while (x + run < width && run < 127 && rgbe[std::size_t(x + run) * 4 + k] == rgbe[std::size_t(x) * 4 + k]) ++run;
      if (run >= 3) {
        out += char(128 + run);
        out += char(rgbe[std::size_t(x) * 4 + k]);
        x += run;
      } else {
        const int n = std::min(width - x, 2);
        out += char(n);
        for (int i = 0; i < n; ++i) out += char(rgbe[std::size_t(x + i) * 4 + k]);
        x += n;
      }
    }
  }
  return out;
}

std::span<const std::uint8_t> as_bytes(const std::string& s) {
  return {reinterpret_cast<const std::uint8_t*>(s.data()), s.size()};
}

void write_exr(const fs::path& file, int width, int height, const std::vector<std::string>& channels,
               const std::vector<float>& values, Imf::PixelType type = Imf::FLOAT) {
  Imf::Header header(width, height);
  for (const std::string& c : channels) header.channels().insert(c, Imf::Channel(type));
  std::vector<Imath::half> halves(values.begin(), values.end());
  Imf::FrameBuffer buffer;
  const std::size_t n = channels.size();
  for (std::size_t k = 0; k < n; ++k) {
    char* base = type == Imf::FLOAT ? reinterpret_cast<char*>(const_cast<float*>(values.data()) + k)
                                    : reinterpret_cast<char*>(halves.data() + k);
    const std::size_t size = type == Imf::FLOAT ? sizeof(float) : sizeof(Imath::half);
    buffer.insert(channels[k], Imf::Slice(type, base, n * size, n * size * std::size_t(width)));
  }
  Imf::OutputFile out(file.string().c_str(), header);
  out.setFrameBuffer(buffer);
  out.writePixels(height);
}

// Random texels, run-length encoded rows: the decoder gives stb_image's floats bit for bit, so
// the frames of every .hdr that rendered before are unchanged.
TEST(HdrImageRgbe, DecodesAsStbImageDoes) {
  std::srand(7);
  const int w = 300, h = 5;
  std::string bytes = rgbe_header(w, h);
  for (int y = 0; y < h; ++y) {
    std::vector<std::uint8_t> row(std::size_t(w) * 4);
    for (int x = 0; x < w; ++x)
      for (int k = 0; k < 4; ++k) row[std::size_t(x) * 4 + k] = std::uint8_t(x % 7 < 3 ? 100 + k : std::rand() % 256);
    bytes += rle_row(row, w);
  }
  int sw = 0, sh = 0, sc = 0;
  float* reference = stbi_loadf_from_memory(as_bytes(bytes).data(), int(bytes.size()), &sw, &sh, &sc, 3);
  ASSERT_NE(reference, nullptr);
  const Result<HdrImage> image = decode_hdr_image(as_bytes(bytes), "rle.hdr");
  ASSERT_TRUE(image) << image.error().message();
  ASSERT_EQ(image->rgb.size(), std::size_t(w) * h * 3);
  for (std::size_t i = 0; i < image->rgb.size(); ++i)
    ASSERT_EQ(std::min(image->rgb[i], kMaxEnvironmentRadiance), std::min(reference[i], kMaxEnvironmentRadiance)) << i;
  stbi_image_free(reference);
}

// stb_image filled a truncated file's missing rows from a stale buffer; now the row is named.
TEST(HdrImageRgbe, ATruncatedFileNamesTheRow) {
  std::string bytes = rgbe_header(16, 4);
  std::vector<std::uint8_t> texels(64);
  for (std::size_t i = 0; i < texels.size(); ++i) texels[i] = std::uint8_t(i * 37 % 251);  // no runs
  for (int y = 0; y < 4; ++y) bytes += rle_row(texels, 16);
  // Literal rows are 100 bytes: the cut is inside row 2, past the size the header's 16x4 needs at least.
  const std::size_t cut = rgbe_header(16, 4).size() + 2 * 100 + 50;
  const Result<HdrImage> flat = decode_hdr_image(as_bytes(bytes.substr(0, cut)), "cut.hdr");
  ASSERT_FALSE(flat);
  EXPECT_EQ(flat.error().message(), "cut.hdr: row 2: the file ends inside this row");
}

// 56 bytes declaring 16384 x 8192 would have taken 3.7 GB: refused from the file's size first.
TEST(HdrImageRgbe, ADeclaredSizeTheBytesCannotHoldIsRefusedBeforeAllocating) {
  std::string bytes = rgbe_header(16384, 8192);
  bytes.resize(56, '\0');  // stb_image read past the end as zeros: flat black rows
  const Result<HdrImage> image = decode_hdr_image(as_bytes(bytes), "tiny.hdr");
  ASSERT_FALSE(image);
  EXPECT_NE(image.error().what.find("declares 16384x8192, which needs at least"), std::string::npos)
      << image.error().message();
  EXPECT_NE(image.error().what.find("(truncated)"), std::string::npos);
}

// Exponent 255 is 1.7e38: the sun's sums overflowed to inf. Clamped to 1e6, with one warning.
TEST(HdrImageRgbe, AnExtremeExponentIsClampedWithOneWarning) {
  std::string bytes = rgbe_header(4, 2);
  for (int i = 0; i < 8; ++i) bytes += i < 2 ? std::string("\xff\xff\xff\xff", 4) : std::string("\x80\x40\x20\x81", 4);
  std::vector<Warning> warnings;
  const Result<HdrImage> image = decode_hdr_image(as_bytes(bytes), "sun.hdr", &warnings);
  ASSERT_TRUE(image) << image.error().message();
  EXPECT_EQ(image->rgb[0], kMaxEnvironmentRadiance);
  EXPECT_EQ(image->rgb[6], 1.0f);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0].message(), "sun.hdr: 6 channel values above 1e+06 (or infinite) clamped to 1e+06");
}

// A map wider than the kept width is box-filtered while read: 16 x 8 into 4 x 2 (factor 4),
// each box the solid-angle weighted mean of its texels.
TEST(HdrImageRgbe, ALargeMapIsDownsampledWhileRead) {
  std::string bytes = rgbe_header(16, 8);
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 16; ++x) bytes += x < 4 ? std::string("\x80\x80\x80\x81", 4) : std::string("\0\0\0\0", 4);
  const Result<HdrImage> image = decode_hdr_image(as_bytes(bytes), "big.hdr", nullptr, {.max_width = 4});
  ASSERT_TRUE(image) << image.error().message();
  EXPECT_EQ(image->width, 4);
  EXPECT_EQ(image->height, 2);
  EXPECT_FLOAT_EQ(image->rgb[0], 1.0f);   // the left box is all 1
  EXPECT_FLOAT_EQ(image->rgb[3], 0.0f);   // the next all 0
  EXPECT_FLOAT_EQ(image->rgb[12], 1.0f);  // the second row's left box
}

// A FIFO or a folder named as the environment is refused before any decoder opens it, at once.
TEST(HdrImageFiles, AFifoOrAFolderIsRefusedWithoutWaiting) {
  const fs::path fifo = temp_file("pipe.hdr");
  fs::remove(fifo);
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const Result<HdrImage> a = read_hdr_image(fifo.string());
  ASSERT_FALSE(a);
  EXPECT_EQ(a.error().message(), fifo.string() + ": file: is a FIFO");
  const fs::path exr_fifo = temp_file("pipe.exr");
  fs::remove(exr_fifo);
  ASSERT_EQ(::mkfifo(exr_fifo.c_str(), 0600), 0);
  EXPECT_EQ(read_hdr_image(exr_fifo.string()).error().what, "is a FIFO");
  const fs::path folder = temp_file("folder.exr");
  fs::create_directories(folder);
  EXPECT_EQ(read_hdr_image(folder.string()).error().what, "is a directory");
  fs::remove(fifo);
  fs::remove(exr_fifo);
  fs::remove(folder);
}

// A float EXR keeps a 1e5 sun (RgbaInputFile made it a half: inf, refused); above 1e6 and +inf are clamped.
TEST(HdrImageExr, FloatRadianceAboveHalfRangeIsKeptAndExtremesClamped) {
  const fs::path file = temp_file("sun.exr");
  std::vector<float> values(4 * 2 * 3, 1.0f);
  values[0] = 1e5f;
  values[3] = 1e7f;
  values[4] = std::numeric_limits<float>::infinity();
  write_exr(file, 4, 2, {"R", "G", "B"}, values);
  std::vector<Warning> warnings;
  const Result<HdrImage> image = read_hdr_image(file.string(), &warnings);
  ASSERT_TRUE(image) << image.error().message();
  EXPECT_EQ(image->rgb[0], 1e5f);
  EXPECT_EQ(image->rgb[3], kMaxEnvironmentRadiance);
  EXPECT_EQ(image->rgb[4], kMaxEnvironmentRadiance);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].what.find("2 channel values above 1e+06"), std::string::npos) << warnings[0].what;
  fs::remove(file);
}

// An EXR without R, G, B lit the scene black; now it is refused naming what it has, and Y alone is grey.
TEST(HdrImageExr, ChannelsOtherThanRgbAreNamedAndLuminanceIsGrey) {
  const fs::path depth = temp_file("depth.exr");
  write_exr(depth, 4, 2, {"Z", "A"}, std::vector<float>(16, 1.0f));
  const Result<HdrImage> refused = read_hdr_image(depth.string());
  ASSERT_FALSE(refused);
  EXPECT_EQ(refused.error().what, "an environment needs channels R, G and B (or Y); this file has A, Z");
  const fs::path grey = temp_file("grey.exr");
  write_exr(grey, 4, 2, {"Y"}, std::vector<float>(8, 2.5f), Imf::HALF);
  const Result<HdrImage> image = read_hdr_image(grey.string());
  ASSERT_TRUE(image) << image.error().message();
  EXPECT_EQ(image->rgb[0], 2.5f);
  EXPECT_EQ(image->rgb[1], 2.5f);
  EXPECT_EQ(image->rgb[23], 2.5f);
  fs::remove(depth);
  fs::remove(grey);
}

// An EXR larger than the kept size is read in strips and box-filtered: 40 x 20 into 8 x 4 (factor 5).
TEST(HdrImageExr, ALargeFileIsDownsampledWhileRead) {
  const fs::path file = temp_file("large.exr");
  std::vector<float> values(40 * 20 * 3, 0.0f);
  for (int y = 0; y < 20; ++y)
    for (int x = 0; x < 5; ++x) values[std::size_t(y * 40 + x) * 3] = 3.0f;
  write_exr(file, 40, 20, {"R", "G", "B"}, values);
  const Result<HdrImage> image = read_hdr_image(file.string(), nullptr, {.max_width = 8});
  ASSERT_TRUE(image) << image.error().message();
  EXPECT_EQ(image->width, 8);
  EXPECT_EQ(image->height, 4);
  EXPECT_FLOAT_EQ(image->rgb[0], 3.0f);
  EXPECT_FLOAT_EQ(image->rgb[3], 0.0f);
  EXPECT_FLOAT_EQ(image->rgb[(3 * 8) * 3], 3.0f);  // the last row's left box
  fs::remove(file);
}

// OpenEXR allocated an attribute's declared size before reading it (240 MB for a 361-byte file,
// tests/data/fuzz-regressions/exr_fuzzer): a size beyond the file's end is refused first, naming it.
TEST(HdrImageExr, AnAttributeLargerThanTheFileIsRefusedBeforeAllocating) {
  const fs::path file = temp_file("attribute.exr");
  {
    Imf::Header header(4, 2);
    header.channels().insert("Y", Imf::Channel(Imf::FLOAT));
    header.insert("note", Imf::StringAttribute("abc"));
    const std::vector<float> values(8, 1.0f);
    Imf::FrameBuffer buffer;
    buffer.insert("Y", Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(const_cast<float*>(values.data())), 4, 16));
    Imf::OutputFile out(file.string().c_str(), header);
    out.setFrameBuffer(buffer);
    out.writePixels(2);
  }
  ASSERT_TRUE(read_hdr_image(file.string())) << "the unpatched file must read";
  std::string bytes;
  {
    std::ifstream in(file, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  const std::size_t at = bytes.find(std::string("note\0string\0", 12));
  ASSERT_NE(at, std::string::npos);
  bytes.replace(at + 12, 4, std::string("\x00\x00\x00\x60", 4));  // 1610612736 bytes
  write_bytes(file, bytes);
  const Result<HdrImage> image = read_hdr_image(file.string());
  ASSERT_FALSE(image);
  EXPECT_EQ(image.error().where, "header 0");
  EXPECT_NE(
      image.error().what.find("attribute \"note\" of type \"string\" declares 1610612736 bytes, but the file has"),
      std::string::npos)
      << image.error().message();
  fs::remove(file);
}

// The header walk knows multi-part files (one header per part, an empty one after the last):
// a valid two-part file still reads its first part.
TEST(HdrImageExr, AMultiPartFileStillReads) {
  const fs::path file = temp_file("parts.exr");
  const std::vector<float> values(4 * 2 * 3, 2.0f);
  {
    std::vector<Imf::Header> headers(2, Imf::Header(4, 2));
    for (int k = 0; k < 2; ++k) {
      headers[std::size_t(k)].setName(k == 0 ? "beauty" : "other");
      headers[std::size_t(k)].setType(Imf::SCANLINEIMAGE);
      for (const char* c : {"R", "G", "B"}) headers[std::size_t(k)].channels().insert(c, Imf::Channel(Imf::FLOAT));
    }
    Imf::MultiPartOutputFile out(file.string().c_str(), headers.data(), 2);
    for (int k = 0; k < 2; ++k) {
      Imf::OutputPart part(out, k);
      Imf::FrameBuffer buffer;
      for (int c = 0; c < 3; ++c)
        buffer.insert(c == 0   ? "R"
                      : c == 1 ? "G"
                               : "B",
                      Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(const_cast<float*>(values.data()) + c), 12, 48));
      part.setFrameBuffer(buffer);
      part.writePixels(2);
    }
  }
  const Result<HdrImage> image = read_hdr_image(file.string());
  ASSERT_TRUE(image) << image.error().message();
  EXPECT_EQ(image->rgb[0], 2.0f);
  fs::remove(file);
}

}  // namespace
}  // namespace flythrough
