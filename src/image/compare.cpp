#include "image/compare.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

namespace flythrough {

namespace {

// Channel c of pixel i, with a missing alpha read as opaque.
int channel(const Image& image, size_t i, int c) {
  if (c >= image.channels) return 255;
  return image.pixels[i * size_t(image.channels) + size_t(c)];
}

std::string format(const char* fmt, double a, double b) {
  char text[128];
  std::snprintf(text, sizeof text, fmt, a, b);
  return text;
}

}  // namespace

CompareReport compare_images(const Image& expected, const Image& actual, const CompareThresholds& limits) {
  CompareReport r;
  r.width = expected.width;
  r.height = expected.height;
  if (!image_problem(expected).empty() || !image_problem(actual).empty()) {
    r.problem =
        !image_problem(expected).empty() ? "expected: " + image_problem(expected) : "actual: " + image_problem(actual);
    return r;
  }
  if (expected.width != actual.width || expected.height != actual.height) {
    r.problem = "sizes differ: expected " + std::to_string(expected.width) + "x" + std::to_string(expected.height) +
                ", actual " + std::to_string(actual.width) + "x" + std::to_string(actual.height);
    return r;
  }
  r.comparable = true;
  const int channels = std::max(expected.channels, actual.channels);
  const size_t pixels = size_t(expected.width) * size_t(expected.height);
  double sum = 0, sum_sq = 0;
  for (size_t i = 0; i < pixels; ++i) {
    int worst = 0;
    for (int c = 0; c < channels; ++c) {
      const int d = std::abs(channel(expected, i, c) - channel(actual, i, c));
      worst = std::max(worst, d);
      sum += d;
      sum_sq += double(d) * d;
    }
    if (worst > r.max_difference) {
      r.max_difference = worst;
      r.max_x = int(i % size_t(expected.width));
      r.max_y = int(i / size_t(expected.width));
    }
    if (worst > limits.pixel_threshold) ++r.pixels_over;
  }
  const double samples = double(pixels) * channels;
  r.mean_difference = samples > 0 ? sum / samples : 0;
  r.percent_over = pixels > 0 ? 100.0 * double(r.pixels_over) / double(pixels) : 0;
  const double mse = samples > 0 ? sum_sq / samples : 0;
  r.psnr = mse > 0 ? 10 * std::log10(255.0 * 255.0 / mse) : std::numeric_limits<double>::infinity();

  if (r.max_difference > limits.max_difference)
    r.failures.push_back(format("max difference %.0f > %.0f", r.max_difference, limits.max_difference));
  if (r.mean_difference > limits.max_mean)
    r.failures.push_back(format("mean difference %.4g > %.4g", r.mean_difference, limits.max_mean));
  if (r.percent_over > limits.max_percent_over)
    r.failures.push_back(
        format("%.4g%% of pixels over the threshold > %.4g%%", r.percent_over, limits.max_percent_over));
  if (limits.min_psnr > 0 && r.psnr < limits.min_psnr)
    r.failures.push_back(format("PSNR %.2f dB < %.2f dB", r.psnr, limits.min_psnr));
  r.passed = r.failures.empty();
  return r;
}

std::string describe(const CompareReport& r) {
  if (!r.comparable) return "cannot compare: " + r.problem;
  char text[320];
  std::snprintf(text, sizeof text,
                "max difference %d at (%d, %d), mean %.4g, %lld pixels (%.4g%%) over threshold, PSNR %s dB",
                r.max_difference, r.max_x, r.max_y, r.mean_difference, r.pixels_over, r.percent_over,
                std::isinf(r.psnr) ? "inf" : format("%.2f", r.psnr, 0).c_str());
  std::string out = text;
  out += r.passed ? ": within limits" : ": DIFFERENT";
  for (const auto& f : r.failures) out += "\n  " + f;
  return out;
}

Image difference_image(const Image& expected, const Image& actual, int pixel_threshold) {
  Image diff = make_image(expected.width, expected.height, 3);
  if (expected.width != actual.width || expected.height != actual.height) return diff;
  const int channels = std::max(expected.channels, actual.channels);
  const size_t pixels = size_t(expected.width) * size_t(expected.height);
  for (size_t i = 0; i < pixels; ++i) {
    int worst = 0;
    for (int c = 0; c < channels; ++c)
      worst = std::max(worst, std::abs(channel(expected, i, c) - channel(actual, i, c)));
    uint8_t* out = &diff.pixels[3 * i];
    if (worst > pixel_threshold) {
      // Red for a difference just over the threshold, to yellow for a complete change.
      out[0] = 255;
      out[1] = uint8_t(std::min(255, 64 + 191 * (worst - pixel_threshold) / std::max(1, 255 - pixel_threshold)));
      out[2] = 0;
    } else if (worst > 0) {
      out[0] = 0;
      out[1] = 64;
      out[2] = uint8_t(128 + 127 * worst / std::max(1, pixel_threshold));
    } else {
      const int luma = (2 * channel(expected, i, 0) + 5 * channel(expected, i, 1) + channel(expected, i, 2)) / 8;
      out[0] = out[1] = out[2] = uint8_t(luma / 4 + 16);  // dim context
    }
  }
  return diff;
}

}  // namespace flythrough
