// The dataset formats of the image layer: OpenEXR (read back through OpenEXR itself: channel names,
// pixel types, values), JPEG at several qualities (decode, PSNR, size), 16-bit and 8-bit gray PNG
// round trips, and FrameWriter::submit_task.
#include "image/exr_io.h"
#include "image/frame_writer.h"
#include "image/jpeg_io.h"
#include "image/png_gray.h"

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <Imath/half.h>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>

namespace flythrough {
namespace {

namespace fs = std::filesystem;

fs::path temp_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("flythrough-formats-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// Every channel of an EXR file as OpenEXR reads it (as float), with its stored pixel type.
struct ExrChannel {
  Imf::PixelType type;
  std::vector<float> values;
};
std::map<std::string, ExrChannel> read_exr_channels(const std::string& path, int& width, int& height) {
  Imf::InputFile file(path.c_str());
  const Imath::Box2i window = file.header().dataWindow();
  width = window.max.x - window.min.x + 1;
  height = window.max.y - window.min.y + 1;
  std::map<std::string, ExrChannel> channels;
  Imf::FrameBuffer buffer;
  for (auto it = file.header().channels().begin(); it != file.header().channels().end(); ++it)
    channels[it.name()] = {it.channel().type, std::vector<float>(std::size_t(width) * height)};
  for (auto& [name, channel] : channels)
    buffer.insert(name, Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(channel.values.data()), sizeof(float),
                                   sizeof(float) * std::size_t(width)));
  file.setFrameBuffer(buffer);
  file.readPixels(window.min.y, window.max.y);
  return channels;
}

TEST(Exr, DepthIsOneFloatChannelNamedZReadBackExactly) {
  const fs::path dir = temp_dir("depth");
  FloatImage depth = make_float_image(7, 5, 1);
  for (std::size_t i = 0; i < depth.pixels.size(); ++i)
    depth.pixels[i] = i == 3 ? 0.0f : 1.0f / 3.0f + float(i) * 1234.5678f;
  ASSERT_TRUE(write_exr((dir / "d.exr").string(), depth, {"Z"}, ExrPixel::Float));
  int w = 0, h = 0;
  const auto channels = read_exr_channels((dir / "d.exr").string(), w, h);
  EXPECT_EQ(w, 7);
  EXPECT_EQ(h, 5);
  ASSERT_EQ(channels.size(), 1u);
  ASSERT_EQ(channels.count("Z"), 1u);
  EXPECT_EQ(channels.at("Z").type, Imf::FLOAT);
  EXPECT_EQ(channels.at("Z").values, depth.pixels);  // 32-bit float, lossless ZIP: bit for bit
  const auto size = read_exr_size((dir / "d.exr").string());
  ASSERT_TRUE(size);
  EXPECT_EQ(*size, (std::pair<int, int>{7, 5}));
  fs::remove_all(dir);
}

TEST(Exr, ColorIsHalfRgbaRoundedToHalf) {
  const fs::path dir = temp_dir("color");
  FloatImage color = make_float_image(4, 3, 4);
  for (std::size_t i = 0; i < color.pixels.size(); ++i) color.pixels[i] = 0.01f * float(i * i) + 0.001f;
  ASSERT_TRUE(write_exr((dir / "c.exr").string(), color, {"R", "G", "B", "A"}, ExrPixel::Half));
  int w = 0, h = 0;
  const auto channels = read_exr_channels((dir / "c.exr").string(), w, h);
  ASSERT_EQ(channels.size(), 4u);
  const char* names[] = {"R", "G", "B", "A"};
  for (int c = 0; c < 4; ++c) {
    const ExrChannel& channel = channels.at(names[c]);
    EXPECT_EQ(channel.type, Imf::HALF);
    for (std::size_t p = 0; p < channel.values.size(); ++p)  // exactly the nearest half
      EXPECT_EQ(channel.values[p], float(Imath::half(color.pixels[p * 4 + c]))) << names[c] << p;
  }
  fs::remove_all(dir);
}

TEST(Exr, BadInputIsAnErrorNotAFile) {
  const fs::path dir = temp_dir("bad");
  const FloatImage image = make_float_image(2, 2, 3);
  EXPECT_FALSE(write_exr((dir / "x.exr").string(), image, {"R", "G"}, ExrPixel::Half));
  EXPECT_FALSE(write_exr((dir / "x.exr").string(), image, {"R", "R", "B"}, ExrPixel::Half));
  EXPECT_FALSE(fs::exists(dir / "x.exr"));
  std::ofstream(dir / "cut.exr") << "v/1\x01 not an exr";
  EXPECT_FALSE(read_exr_size((dir / "cut.exr").string()));
  fs::remove_all(dir);
}

// A smooth gradient with a sharp edge: what rendered frames look like to a JPEG coder.
Image test_frame() {
  Image image = make_image(64, 48, 3);
  for (int y = 0; y < 48; ++y)
    for (int x = 0; x < 64; ++x) {
      std::uint8_t* p = &image.pixels[(y * 64 + x) * 3];
      p[0] = std::uint8_t(x * 4);
      p[1] = std::uint8_t(y * 5);
      p[2] = x > 40 ? 220 : 30;
    }
  return image;
}

double psnr(const Image& a, const Image& b) {
  double sum = 0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i) sum += std::pow(double(a.pixels[i]) - b.pixels[i], 2);
  return 10 * std::log10(255.0 * 255.0 / (sum / double(a.pixels.size())));
}

TEST(Jpeg, QualityRoundTrip) {
  const Image frame = test_frame();
  std::map<int, std::pair<double, std::size_t>> results;  // quality: PSNR, bytes
  for (int quality : {10, 50, 90, 100}) {
    auto bytes = encode_jpeg(frame, quality);
    ASSERT_TRUE(bytes) << bytes.error().what;
    auto back = decode_jpeg(*bytes, "frame.jpg");
    ASSERT_TRUE(back) << back.error().message();
    ASSERT_EQ(back->width, 64);
    ASSERT_EQ(back->height, 48);
    ASSERT_EQ(back->channels, 3);
    results[quality] = {psnr(frame, *back), bytes->size()};
  }
  // Higher quality: closer and larger. Measured with Debian's libjpeg-turbo 2.1.5 on this frame:
  // 25.2 / 29.2 / 31.0 / 31.3 dB and 750 / 837 / 1118 / 1813 bytes at quality 10 / 50 / 90 / 100;
  // 4:2:0 chroma subsampling of the sharp blue edge caps the PSNR near 31 dB. 30 dB leaves margin
  // for another libjpeg version while failing a broken quality setting (q=10 gives 25 dB).
  EXPECT_GT(results[90].first, 30.0);
  EXPECT_GT(results[100].first, results[90].first);
  EXPECT_GT(results[90].first, results[50].first);
  EXPECT_GT(results[50].first, results[10].first);
  EXPECT_GT(results[100].second, results[90].second);
  EXPECT_GT(results[90].second, results[10].second);
}

TEST(Jpeg, RefusesAlphaAndBadQualityAndCorruptFiles) {
  EXPECT_FALSE(encode_jpeg(make_image(4, 4, 4), 90));
  EXPECT_FALSE(encode_jpeg(make_image(4, 4, 3), 0));
  EXPECT_FALSE(encode_jpeg(make_image(4, 4, 3), 101));
  const std::vector<std::uint8_t> junk{0xff, 0xd8, 0xff, 0x00, 0x01};
  auto back = decode_jpeg(junk, "junk.jpg");
  ASSERT_FALSE(back);
  EXPECT_NE(back.error().message().find("junk.jpg"), std::string::npos);
}

TEST(GrayPng, SixteenAndEightBitRoundTrips) {
  const fs::path dir = temp_dir("gray");
  std::vector<std::uint16_t> values(5 * 3);
  for (std::size_t i = 0; i < values.size(); ++i) values[i] = std::uint16_t(i * 4369 + 1);  // up to 61167
  ASSERT_TRUE(write_png_gray16((dir / "a.png").string(), 5, 3, values));
  auto back = read_png_gray16((dir / "a.png").string());
  ASSERT_TRUE(back) << back.error().message();
  EXPECT_EQ(back->width, 5);
  EXPECT_EQ(back->pixels, values);
  const std::vector<std::uint8_t> mask{0, 255, 0, 255, 255, 0};
  ASSERT_TRUE(write_png_gray8((dir / "m.png").string(), 3, 2, mask));
  auto m = read_png_gray16((dir / "m.png").string());
  ASSERT_TRUE(m);
  EXPECT_EQ(m->pixels, (std::vector<std::uint16_t>{0, 65535, 0, 65535, 65535, 0}));
  EXPECT_FALSE(write_png_gray16((dir / "b.png").string(), 5, 4, values));  // too few samples
  fs::remove_all(dir);
}

TEST(FrameWriterTask, RunsOnTheEncoderThreadsAndStopsAtTheFirstFailure) {
  const fs::path dir = temp_dir("task");
  FrameWriter writer({.threads = 2});
  for (int i = 0; i < 6; ++i) {
    const std::string path = (dir / "t").string() + std::to_string(i);  // "t" + i trips GCC 12's false -Wrestrict
    ASSERT_TRUE(writer.submit_task(path, [path] { return write_file_atomically(path, "x"); }));
  }
  ASSERT_TRUE(writer.finish());
  EXPECT_EQ(writer.counts().written, 6u);
  FrameWriter failing({.threads = 1});
  ASSERT_TRUE(failing.submit_task("bad", [] { return Status(fail("bad", "file", "cannot write: test")); }));
  const Status done = failing.finish();
  ASSERT_FALSE(done);
  EXPECT_NE(done.error().message().find("cannot write: test"), std::string::npos);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace flythrough
