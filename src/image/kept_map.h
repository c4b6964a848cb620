// KeptMap: where an environment reader puts its rows, one at a time, top first. It checks each
// texel (NaN or negative: an error naming the pixel; above kMaxEnvironmentRadiance or +inf: clamped
// and counted) and box-filters the rows down to the kept size while they arrive, so a reader holds
// the kept map plus the rows of one box, never the whole file's image (docs/lighting.md).
//
//   flythrough::KeptMap map(path, width, height, flythrough::kMaxEnvironmentWidth);
//   for (int y = 0; y < height; ++y)
//     if (flythrough::Status s = map.add_row(row_of(y)); !s) return flythrough::fail(s.error());
//   flythrough::HdrImage image = map.finish(&warnings);
#pragma once

#include "image/hdr_image.h"

#include <string>
#include <vector>

namespace flythrough {

class KeptMap {
 public:
  // A width x height source; the factor is the smallest integer that brings it within max_width x
  // max_width / 2 (1: kept as it is, texel for texel).
  KeptMap(std::string path, int width, int height, int max_width);
  int factor() const { return factor_; }
  // The next source row: width x 3 linear floats. Clamps in place.
  Status add_row(float* rgb);
  // The kept map; a warning for clamped texels goes to `warnings` when given.
  HdrImage finish(std::vector<Warning>* warnings);

 private:
  void flush_box();
  std::string path_;
  int width_, height_, factor_, y_ = 0;
  long long clamped_ = 0;
  HdrImage out_;
  std::vector<double> sum_;  // the box row being accumulated, out_.width x 3
  double weight_ = 0.0;      // its rows' summed solid-angle weights
};

}  // namespace flythrough
