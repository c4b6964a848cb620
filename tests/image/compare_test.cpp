#include "image/compare.h"

#include <gtest/gtest.h>

#include <cmath>

namespace flythrough {
namespace {

Image gradient(int w, int h, int channels) {
  Image image = make_image(w, h, channels);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < channels; ++c)
        image.pixels[size_t((y * w + x) * channels + c)] = uint8_t((x * 7 + y * 3 + c * 40) % 256);
  return image;
}

TEST(Compare, IdenticalImagesPassWithInfinitePsnr) {
  const Image a = gradient(32, 16, 3);
  const CompareReport r = compare_images(a, a);
  EXPECT_TRUE(r.comparable);
  EXPECT_TRUE(r.passed);
  EXPECT_EQ(r.max_difference, 0);
  EXPECT_EQ(r.mean_difference, 0);
  EXPECT_TRUE(std::isinf(r.psnr));
}

TEST(Compare, ReportsMaxWhereMeanShareAndPsnrExactly) {
  const Image a = gradient(10, 10, 3);
  Image b = a;
  // One pixel, (3, 2), changed by 100 in red; one pixel (5, 5) by 10 in blue.
  b.pixels[size_t((2 * 10 + 3) * 3)] = uint8_t((a.pixels[size_t((2 * 10 + 3) * 3)] + 100) % 256);
  const int before = a.pixels[size_t((5 * 10 + 5) * 3 + 2)];
  b.pixels[size_t((5 * 10 + 5) * 3 + 2)] = uint8_t(before >= 10 ? before - 10 : before + 10);
  CompareThresholds limits;
  limits.pixel_threshold = 16;
  const CompareReport r = compare_images(a, b, limits);
  const int d = std::abs(int(b.pixels[size_t((2 * 10 + 3) * 3)]) - int(a.pixels[size_t((2 * 10 + 3) * 3)]));
  EXPECT_EQ(r.max_difference, d);
  EXPECT_EQ(r.max_x, 3);
  EXPECT_EQ(r.max_y, 2);
  EXPECT_EQ(r.pixels_over, 1);  // the 10-step change is under the threshold
  EXPECT_DOUBLE_EQ(r.percent_over, 1.0);
  EXPECT_DOUBLE_EQ(r.mean_difference, (d + 10) / 300.0);
  EXPECT_NEAR(r.psnr, 10 * std::log10(255.0 * 255 / ((d * d + 100) / 300.0)), 1e-12);
  // 1% of pixels over the threshold fails the default 0.1% limit.
  EXPECT_FALSE(r.passed);
  limits.max_percent_over = 1.0;
  limits.max_mean = 1.0;
  EXPECT_TRUE(compare_images(a, b, limits).passed);
  limits.max_difference = d - 1;
  EXPECT_FALSE(compare_images(a, b, limits).passed);
}

TEST(Compare, DifferentSizesCannotBeCompared) {
  const CompareReport r = compare_images(gradient(4, 4, 3), gradient(4, 5, 3));
  EXPECT_FALSE(r.comparable);
  EXPECT_NE(r.problem.find("sizes differ"), std::string::npos) << r.problem;
}

TEST(Compare, RgbAgainstRgbaTreatsRgbAsOpaque) {
  const Image rgb = gradient(4, 4, 3);
  Image rgba = make_image(4, 4, 4);
  for (size_t i = 0; i < 16; ++i) {
    for (int c = 0; c < 3; ++c) rgba.pixels[4 * i + size_t(c)] = rgb.pixels[3 * i + size_t(c)];
    rgba.pixels[4 * i + 3] = 255;
  }
  EXPECT_EQ(compare_images(rgb, rgba).max_difference, 0);
  rgba.pixels[3] = 0;  // one transparent pixel
  EXPECT_EQ(compare_images(rgb, rgba).max_difference, 255);
}

TEST(Compare, DifferenceImageMarksChangedPixelsInRed) {
  const Image a = gradient(8, 8, 3);
  Image b = a;
  b.pixels[0] = uint8_t(a.pixels[0] + 128);
  const Image diff = difference_image(a, b, 16);
  ASSERT_EQ(diff.channels, 3);
  EXPECT_EQ(diff.pixels[0], 255);  // changed: saturated red channel
  EXPECT_EQ(diff.pixels[2], 0);
  // Unchanged pixels are dim grey context, never red.
  EXPECT_LT(diff.pixels[3 * 9], 100);
  EXPECT_EQ(diff.pixels[3 * 9], diff.pixels[3 * 9 + 1]);
}

}  // namespace
}  // namespace flythrough
