#include "image/kept_map.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace flythrough {

namespace {

int factor_for(int width, int height, int max_width) {
  const int max_height = std::max(1, max_width / 2);
  return std::max({1, (width + max_width - 1) / max_width, (height + max_height - 1) / max_height});
}

std::string radiance_text(float v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", double(v));
  return text;
}

}  // namespace

KeptMap::KeptMap(std::string path, int width, int height, int max_width)
    : path_(std::move(path)), width_(width), height_(height), factor_(factor_for(width, height, max_width)) {
  out_.width = (width + factor_ - 1) / factor_;
  out_.height = (height + factor_ - 1) / factor_;
  out_.rgb.assign(std::size_t(out_.width) * std::size_t(out_.height) * 3, 0.0f);
  if (factor_ > 1) sum_.assign(std::size_t(out_.width) * 3, 0.0);
}

Status KeptMap::add_row(float* rgb) {
  for (int i = 0; i < width_ * 3; ++i) {
    float& v = rgb[i];
    if (std::isnan(v) || v < 0.0f)
      return fail(path_, "pixel (" + std::to_string(i / 3) + ", " + std::to_string(y_) + ")",
                  "radiance " + std::to_string(v) + " is not finite and non-negative");
    if (v > kMaxEnvironmentRadiance) {  // +inf too: brighter than the format holds
      v = kMaxEnvironmentRadiance;
      ++clamped_;
    }
  }
  if (factor_ == 1) {
    std::copy(rgb, rgb + std::size_t(width_) * 3, out_.rgb.begin() + std::ptrdiff_t(y_) * width_ * 3);
  } else {
    // Rows weighted by their solid angle (sin theta), as downsample_equirect, so flux is kept near the poles.
    const double w = std::sin(std::numbers::pi * (y_ + 0.5) / height_);
    for (int x = 0; x < width_; ++x)
      for (int c = 0; c < 3; ++c) sum_[std::size_t(x / factor_) * 3 + std::size_t(c)] += w * rgb[x * 3 + c];
    weight_ += w;
    if ((y_ + 1) % factor_ == 0 || y_ + 1 == height_) flush_box();
  }
  ++y_;
  return {};
}

void KeptMap::flush_box() {
  float* row = &out_.rgb[std::size_t(y_ / factor_) * std::size_t(out_.width) * 3];
  for (int x = 0; x < out_.width; ++x) {
    const int columns = std::min(factor_, width_ - x * factor_);  // the last box may be narrower
    for (int c = 0; c < 3; ++c) {
      double& s = sum_[std::size_t(x) * 3 + std::size_t(c)];
      row[x * 3 + c] = weight_ > 0.0 ? float(s / (weight_ * columns)) : 0.0f;
      s = 0.0;
    }
  }
  weight_ = 0.0;
}

HdrImage KeptMap::finish(std::vector<Warning>* warnings) {
  if (clamped_ > 0 && warnings)
    warnings->push_back(Warning{path_, "",
                                std::to_string(clamped_) + " channel values above " +
                                    radiance_text(kMaxEnvironmentRadiance) + " (or infinite) clamped to " +
                                    radiance_text(kMaxEnvironmentRadiance)});
  return std::move(out_);
}

}  // namespace flythrough
