// PNG encode/decode: exact round trips for every option, the options really reach the file, the
// decoder's conversions of kinds we never write, and clear errors for broken files.
#include "image/png_io.h"
#include "png_bytes.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <sys/stat.h>

#include <cstdio>
#include <fstream>
#include <tuple>

namespace flythrough {
namespace {

using test::build_png;
using test::Bytes;
using test::png_chunk;
using test::PngSpec;

// Pixels compared exactly everywhere in this file: PNG is lossless, so any difference is a bug.
void expect_same_image(const Image& actual, const Image& expected, const std::string& what) {
  ASSERT_EQ(actual.width, expected.width) << what;
  ASSERT_EQ(actual.height, expected.height) << what;
  ASSERT_EQ(actual.channels, expected.channels) << what;
  ASSERT_EQ(actual.pixels.size(), expected.pixels.size()) << what;
  for (size_t i = 0; i < actual.pixels.size(); ++i)
    ASSERT_EQ(int{actual.pixels[i]}, int{expected.pixels[i]})
        << what << ": first difference at byte " << i << " (pixel " << i / expected.channels << ", channel "
        << i % expected.channels << ")";
}

Image image_from(int width, int height, int channels, std::vector<uint8_t> pixels) {
  Image image{width, height, channels, std::move(pixels)};
  EXPECT_EQ(image_problem(image), "");
  return image;
}

const char* filter_name(PngFilter f) {
  switch (f) {
    case PngFilter::None: return "None";
    case PngFilter::Sub: return "Sub";
    case PngFilter::Up: return "Up";
    case PngFilter::Average: return "Average";
    case PngFilter::Paeth: return "Paeth";
    case PngFilter::Adaptive: return "Adaptive";
  }
  return "?";
}

TEST(PngRoundTrip, EveryLevelFilterStrategySizeAndChannelCountDecodesToTheSamePixels) {
  const PngFilter filters[] = {PngFilter::None,    PngFilter::Sub,   PngFilter::Up,
                               PngFilter::Average, PngFilter::Paeth, PngFilter::Adaptive};
  const std::tuple<int, int> sizes[] = {{1, 1}, {7, 3}, {64, 33}, {1, 50}};
  for (int channels : {3, 4})
    for (auto [width, height] : sizes)
      for (int level : {0, 1, 6, 9})
        for (PngFilter filter : filters)
          for (PngStrategy strategy : {PngStrategy::Default, PngStrategy::Rle, PngStrategy::HuffmanOnly}) {
            const Image image = test::noisy_gradient(width, height, channels, 17u + width * height);
            const std::string what = std::to_string(width) + "x" + std::to_string(height) + "x" +
                                     std::to_string(channels) + " level " + std::to_string(level) + " filter " +
                                     filter_name(filter) + " strategy " + std::to_string(static_cast<int>(strategy));
            const Result<std::vector<uint8_t>> encoded = encode_png(image, {level, filter, strategy});
            ASSERT_TRUE(encoded.has_value()) << what << ": " << encoded.error().message();
            const Result<Image> decoded = decode_png(*encoded, "memory");
            ASSERT_TRUE(decoded.has_value()) << what << ": " << decoded.error().message();
            expect_same_image(*decoded, image, what);
          }
}

TEST(PngRoundTrip, FileRoundTripForRgbAndRgbaAndOverwrite) {
  test::ScratchDir dir;
  const std::string path = dir.file("frame_00000.png");
  for (int channels : {3, 4}) {
    const Image image = test::noisy_gradient(320, 180, channels, 5u + channels);
    ASSERT_TRUE(write_png(path, image).has_value());  // the second pass replaces the first file
    const Result<Image> read = read_png(path);
    ASSERT_TRUE(read.has_value()) << read.error().message();
    expect_same_image(*read, image, "channels " + std::to_string(channels));
  }
  EXPECT_EQ(test::list_folder(dir.path()), std::set<std::string>{"frame_00000.png"});
}

TEST(PngEncode, HeaderSaysRgb8OrRgba8AndOutputIsDeterministic) {
  for (int channels : {3, 4}) {
    const Image image = test::noisy_gradient(33, 9, channels, 3);
    const Result<std::vector<uint8_t>> a = encode_png(image);
    const Result<std::vector<uint8_t>> b = encode_png(image);
    ASSERT_TRUE(a.has_value()) << a.error().message();
    EXPECT_EQ(*a, *b);
    const auto chunks = test::list_chunks(*a);
    ASSERT_FALSE(chunks.empty());
    ASSERT_EQ(chunks.front().type, "IHDR");
    const size_t ihdr = chunks.front().data_at;
    EXPECT_EQ(test::get_u32(*a, ihdr), 33u);
    EXPECT_EQ(test::get_u32(*a, ihdr + 4), 9u);
    EXPECT_EQ((*a)[ihdr + 8], 8) << "bit depth";
    EXPECT_EQ((*a)[ihdr + 9], channels == 4 ? 6 : 2) << "colour type: 6 = RGBA, 2 = RGB";
    EXPECT_EQ((*a)[ihdr + 12], 0) << "not interlaced";
    EXPECT_EQ(chunks.back().type, "IEND");
  }
}

TEST(PngEncode, TheChosenFilterIsOnEveryRow) {
  // PNG filter type bytes (spec 9.2): None 0, Sub 1, Up 2, Average 3, Paeth 4.
  const std::pair<PngFilter, int> cases[] = {
      {PngFilter::None, 0}, {PngFilter::Sub, 1}, {PngFilter::Up, 2}, {PngFilter::Average, 3}, {PngFilter::Paeth, 4}};
  const int width = 40, height = 12, channels = 3;
  const Image image = test::noisy_gradient(width, height, channels, 11);
  for (auto [filter, type_byte] : cases) {
    const Result<std::vector<uint8_t>> encoded = encode_png(image, {1, filter});
    ASSERT_TRUE(encoded.has_value()) << encoded.error().message();
    const size_t row = 1 + width * channels;
    const Bytes raw = test::inflate_idat(*encoded, row * height);
    ASSERT_EQ(raw.size(), row * height) << filter_name(filter);
    for (int y = 0; y < height; ++y) EXPECT_EQ(int{raw[y * row]}, type_byte) << filter_name(filter) << " row " << y;
  }
}

TEST(PngEncode, TheCompressionLevelReachesZlib) {
  // The zlib header's FLEVEL bits (RFC 1950 2.2): 0 for level 0-1, 1 for 2-5, 2 for 6, 3 for 7-9.
  const Image image = test::noisy_gradient(64, 64, 3, 2);
  const std::pair<int, int> cases[] = {{1, 0}, {3, 1}, {6, 2}, {9, 3}};
  for (auto [level, flevel] : cases) {
    const Result<std::vector<uint8_t>> encoded = encode_png(image, {level, PngFilter::Sub});
    ASSERT_TRUE(encoded.has_value()) << encoded.error().message();
    const Bytes stream = test::idat_stream(*encoded);
    ASSERT_GE(stream.size(), 2u);
    EXPECT_EQ(stream[1] >> 6, flevel) << "level " << level;
  }
  // Level 0 stores: the file is larger than the raw pixels; level 9 beats level 1 on this image.
  const auto size_at = [&](int level) { return encode_png(image, {level, PngFilter::Sub})->size(); };
  EXPECT_GT(size_at(0), image.pixels.size());
  EXPECT_LT(size_at(9), size_at(1));
}

TEST(PngEncode, TheStrategyReachesZlib) {
  // Rows of a 7-pixel pattern: after the SUB filter the bytes repeat every 21, never as runs of
  // one value. LZ77 (Default) finds the repeats, Rle can only match runs, HuffmanOnly matches
  // nothing, so each is clearly larger than the one before (measured 1462, 4273 and 9503 bytes;
  // the factor 2 below leaves margin for another zlib version).
  Image image = make_image(210, 100, 3);
  for (size_t i = 0; i < image.pixels.size(); ++i) image.pixels[i] = static_cast<uint8_t>((i % 21) * 37 + i / 630);
  const auto size_with = [&](PngStrategy s) { return encode_png(image, {1, PngFilter::Sub, s})->size(); };
  EXPECT_LT(2 * size_with(PngStrategy::Default), size_with(PngStrategy::Rle));
  EXPECT_LT(2 * size_with(PngStrategy::Rle), size_with(PngStrategy::HuffmanOnly));
}

TEST(PngEncode, RejectsMalformedImagesAndOptionsWithoutWritingAFile) {
  test::ScratchDir dir;
  Image two_channels = make_image(4, 4, 2);
  Image short_pixels = make_image(4, 4, 3);
  short_pixels.pixels.pop_back();
  const std::pair<Image, std::string> cases[] = {
      {two_channels, "image has 2 channels, expected 3 (RGB) or 4 (RGBA)"},
      {short_pixels, "image holds 47 bytes, expected 48 for 4x4x3"},
      {make_image(0, 4, 3), "image is 0x4, expected a positive width and height"},
  };
  for (const auto& [image, message] : cases) {
    const std::string path = dir.file("bad.png");
    const Status status = write_png(path, image);
    EXPECT_EQ(test::error_text(status), path + ": file: cannot write: " + message);
  }
  EXPECT_EQ(encode_png(make_image(2, 2, 3), {10, PngFilter::Sub}).error().message(),
            "PNG compression level 10 is outside 0..9");
  EXPECT_EQ(encode_png(make_image(2, 2, 3), {-1, PngFilter::Sub}).error().message(),
            "PNG compression level -1 is outside 0..9");
  EXPECT_TRUE(test::list_folder(dir.path()).empty());
}

// --- Decoding kinds we never write (hand-built files) ---

struct DecodeCase {
  const char* name;
  PngSpec spec;
  Image expected;
};

Bytes plte(std::initializer_list<uint8_t> rgb) { return png_chunk("PLTE", Bytes(rgb)); }
Bytes trns(std::initializer_list<uint8_t> v) { return png_chunk("tRNS", Bytes(v)); }

TEST(PngDecode, ConvertsEveryOtherKindToRgba8) {
  // 16-bit samples are mostly multiples of 257 (k * 257 is exactly k in 8 bits); gray16_rounding
  // has 0x12ff = 18.92 * 257 and 0x1280 = 18.43 * 257: rounding gives 19 and 18, truncation 18, 18.
  const DecodeCase cases[] = {
      {"gray8", {2, 1, 8, 0, 0, {0, 10, 200}, {}}, image_from(2, 1, 4, {10, 10, 10, 255, 200, 200, 200, 255})},
      {"gray16",
       {2, 1, 16, 0, 0, {0, 10, 10, 200, 200}, {}},  // 0x0a0a = 10 * 257
       image_from(2, 1, 4, {10, 10, 10, 255, 200, 200, 200, 255})},
      {"gray16_rounding",
       {2, 1, 16, 0, 0, {0, 0x12, 0xff, 0x12, 0x80}, {}},
       image_from(2, 1, 4, {19, 19, 19, 255, 18, 18, 18, 255})},
      {"gray1",
       {8, 1, 1, 0, 0, {0, 0b10100001}, {}},
       image_from(8, 1, 4, {255, 255, 255, 255, 0, 0, 0, 255, 255, 255, 255, 255, 0,   0,   0,   255,
                            0,   0,   0,   255, 0, 0, 0, 255, 0,   0,   0,   255, 255, 255, 255, 255})},
      {"gray_alpha8", {1, 1, 8, 4, 0, {0, 50, 128}, {}}, image_from(1, 1, 4, {50, 50, 50, 128})},
      {"gray8_with_key",
       {2, 1, 8, 0, 0, {0, 7, 8}, {png_chunk("tRNS", {0, 7})}},
       image_from(2, 1, 4, {7, 7, 7, 0, 8, 8, 8, 255})},
      {"palette8_with_alpha",
       {3, 1, 8, 3, 0, {0, 0, 1, 2}, {plte({255, 0, 0, 0, 255, 0, 0, 0, 255}), trns({0, 128})}},
       image_from(3, 1, 4, {255, 0, 0, 0, 0, 255, 0, 128, 0, 0, 255, 255})},
      {"palette2_opaque",
       {4, 1, 2, 3, 0, {0, 0b00011001}, {plte({1, 2, 3, 4, 5, 6, 7, 8, 9})}},
       image_from(4, 1, 4, {1, 2, 3, 255, 4, 5, 6, 255, 7, 8, 9, 255, 4, 5, 6, 255})},
      {"rgb8_with_key",
       {2, 1, 8, 2, 0, {0, 1, 2, 3, 4, 5, 6}, {png_chunk("tRNS", {0, 1, 0, 2, 0, 3})}},
       image_from(2, 1, 4, {1, 2, 3, 0, 4, 5, 6, 255})},
      {"rgb16", {1, 1, 16, 2, 0, {0, 1, 1, 2, 2, 255, 255}, {}}, image_from(1, 1, 4, {1, 2, 255, 255})},
      {"rgba16", {1, 1, 16, 6, 0, {0, 3, 3, 4, 4, 5, 5, 6, 6}, {}}, image_from(1, 1, 4, {3, 4, 5, 6})},
      {"rgb8_stays_rgb", {2, 1, 8, 2, 0, {0, 1, 2, 3, 4, 5, 6}, {}}, image_from(2, 1, 3, {1, 2, 3, 4, 5, 6})},
      // Adam7 of a 2x2 image: pass 1 holds (0,0), pass 6 (1,0), pass 7 row 1.
      {"rgb8_interlaced",
       {2, 2, 8, 2, 1, {0, 10, 11, 12, 0, 20, 21, 22, 0, 30, 31, 32, 40, 41, 42}, {}},
       image_from(2, 2, 3, {10, 11, 12, 20, 21, 22, 30, 31, 32, 40, 41, 42})},
  };
  for (const DecodeCase& c : cases) {
    const Result<Image> decoded = decode_png(build_png(c.spec), c.name);
    ASSERT_TRUE(decoded.has_value()) << c.name << ": " << decoded.error().message();
    expect_same_image(*decoded, c.expected, c.name);
  }
}

// --- Broken files: one-line errors naming the file, where, and what ---

Bytes valid_png() {
  const Result<std::vector<uint8_t>> encoded = encode_png(test::noisy_gradient(64, 64, 3, 9));
  EXPECT_TRUE(encoded.has_value());
  return *encoded;
}

TEST(PngDecode, EmptyAndNonPngInputsAreRejected) {
  EXPECT_EQ(decode_png({}, "a.png").error().message(), "a.png: empty file, expected a PNG");
  const std::string gif = "GIF89a\x01\x00\x01\x00";
  EXPECT_EQ(decode_png(Bytes(gif.begin(), gif.end()), "b.png").error().message(),
            "b.png: not a PNG file (it does not start with the PNG signature)");
  EXPECT_EQ(decode_png(Bytes(test::kPngSignature.begin(), test::kPngSignature.begin() + 5), "c.png").error().message(),
            "c.png: not a PNG file (it does not start with the PNG signature)");
}

TEST(PngDecode, TruncatedFileSaysWhereItEnds) {
  Bytes png = valid_png();
  png.resize(png.size() / 2);
  const Result<Image> r = decode_png(png, "half.png");
  // "near byte" is where the read that ran out started (inside IDAT), so only its form is fixed.
  EXPECT_TRUE(test::starts_with_text(r.error().message(), "half.png: corrupt PNG near byte ")) << r.error().message();
  EXPECT_TRUE(
      test::ends_with_text(r.error().message(), ": file is truncated: it ends at byte " + std::to_string(png.size())))
      << r.error().message();
}

TEST(PngDecode, MissingIendIsAnError) {
  PngSpec spec{2, 1, 8, 2, 0, {0, 1, 2, 3, 4, 5, 6}, {}};
  spec.with_iend = false;
  const Result<Image> r = decode_png(build_png(spec), "no_iend.png");
  EXPECT_FALSE(r.has_value());
  EXPECT_NE(r.error().message().find("no_iend.png: corrupt PNG near byte"), std::string::npos) << r.error().message();
}

TEST(PngDecode, FlippedByteInImageDataIsACrcError) {
  Bytes png = valid_png();
  for (const auto& chunk : test::list_chunks(png))
    if (chunk.type == "IDAT") {
      png[chunk.data_at + chunk.length / 2] ^= 0x40;
      break;
    }
  const Result<Image> r = decode_png(png, "flipped.png");
  EXPECT_FALSE(r.has_value());
  EXPECT_NE(r.error().message().find("flipped.png: corrupt PNG near byte"), std::string::npos) << r.error().message();
  EXPECT_NE(r.error().message().find("IDAT: CRC error"), std::string::npos) << r.error().message();
}

TEST(PngDecode, BadHeaderFieldsAreNamed) {
  const Result<Image> depth = decode_png(build_png({1, 1, 3, 2, 0, {0, 1, 2, 3}, {}}), "depth.png");
  EXPECT_NE(depth.error().message().find("depth.png: corrupt PNG near byte 33: "), std::string::npos)
      << depth.error().message();
  EXPECT_NE(depth.error().message().find("bit depth"), std::string::npos) << depth.error().message();
  const Result<Image> zero = decode_png(build_png({0, 1, 8, 2, 0, {0}, {}}), "zero.png");
  EXPECT_NE(zero.error().message().find("zero.png: corrupt PNG near byte 33: "), std::string::npos)
      << zero.error().message();
  EXPECT_NE(zero.error().message().find("width is zero"), std::string::npos) << zero.error().message();
}

TEST(PngDecode, HostileDimensionsAreRefusedBeforeAllocating) {
  // Headers only: the decoder must refuse before it tries to allocate or inflate anything.
  const Result<Image> wide = decode_png(build_png({100000, 1, 8, 2, 0, {0}, {}}), "wide.png");
  EXPECT_NE(wide.error().message().find("wide.png: corrupt PNG near byte 33: "), std::string::npos)
      << wide.error().message();
  EXPECT_NE(wide.error().message().find("exceeds user limit"), std::string::npos) << wide.error().message();
  const Result<Image> big = decode_png(build_png({60000, 60000, 8, 6, 0, {0}, {}}), "big.png");
  EXPECT_EQ(big.error().message(), "big.png: image is 60000x60000, more than the limit of 134217728 pixels");
  PngReadLimits tight;
  tight.max_pixels = 15;
  EXPECT_EQ(decode_png(build_png({4, 4, 8, 2, 0, {0}, {}}), "tight.png", tight).error().message(),
            "tight.png: image is 4x4, more than the limit of 15 pixels");
}

TEST(PngRead, FileErrorsNameThePath) {
  test::ScratchDir dir;
  const std::string missing = dir.file("missing.png");
  EXPECT_EQ(read_png(missing).error().message(), missing + ": file: cannot open: No such file or directory");
  EXPECT_EQ(read_png(dir.path().string()).error().message(),
            dir.path().string() + ": file: is a folder, expected a PNG file");
  const std::string text = dir.file("notes.png");
  std::ofstream(text) << "hello";
  EXPECT_EQ(read_png(text).error().message(), text + ": not a PNG file (it does not start with the PNG signature)");
}

}  // namespace
}  // namespace flythrough
