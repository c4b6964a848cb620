// Image comparison for golden-image tests and `flythrough compare`: the maximum per-pixel
// difference and where it is, the mean difference, the share of pixels over a per-pixel
// threshold, and PSNR, checked against limits; plus a difference image that makes changed pixels
// obvious. A pixel's difference is the largest of its channel differences (0..255).
//
//   CompareReport report = compare_images(expected, actual, thresholds);
//   if (!report.passed) std::cout << describe(report) << "\n";
//   write_png("diff.png", difference_image(expected, actual, thresholds.pixel_threshold));
#pragma once

#include "image/image.h"

#include <string>
#include <vector>

namespace flythrough {

struct CompareThresholds {
  // A pixel counts as different when one of its channels differs by more than this. 16/255
  // (6%) is above the rounding and anti-aliasing noise of one rasterizer run to the next, and far
  // below any visible change of color.
  int pixel_threshold = 16;
  // Fail when the largest per-pixel difference exceeds this (255: no limit, since one edge pixel
  // may flip completely under a sub-pixel change without mattering).
  int max_difference = 255;
  // Fail when the mean per-channel absolute difference exceeds this (0..255 units).
  double max_mean = 0.5;
  // Fail when more than this share of pixels (percent) is over pixel_threshold.
  double max_percent_over = 0.1;
  // Fail when PSNR (dB, over all channels) is below this; 0: no limit.
  double min_psnr = 0;
};

struct CompareReport {
  bool comparable = false;  // same size; channel counts 3 or 4
  std::string problem;      // why not comparable
  int width = 0, height = 0;
  int max_difference = 0;      // 0..255
  int max_x = 0, max_y = 0;    // where (first such pixel, row-major from the top-left)
  double mean_difference = 0;  // per channel, 0..255
  double percent_over = 0;     // pixels over pixel_threshold, %
  long long pixels_over = 0;
  double psnr = 0;  // dB; infinity when identical
  bool passed = false;
  std::vector<std::string> failures;  // each limit exceeded, e.g. "mean difference 2.31 > 0.5"
};

// Compares RGB against RGB, RGBA against RGBA, and RGB against RGBA as if the RGB were opaque.
CompareReport compare_images(const Image& expected, const Image& actual, const CompareThresholds& limits = {});

// One or a few lines: the numbers, and what failed.
std::string describe(const CompareReport& report);

// RGB image of the comparison: the expected image dimmed to grey as context, pixels over the
// threshold in saturated red-to-yellow by size, smaller non-zero differences in blue.
Image difference_image(const Image& expected, const Image& actual, int pixel_threshold);

}  // namespace flythrough
