// The frenet and rotation-minimizing frames as the frame table built them before Orientation
// kept no table (commit 9e81733's frames.cpp, the table parts kept as they were): every sample's
// s, param and frame stored, looked up by last_break_at_or_before. Tests compare Orientation
// against it bit for bit; it is test code only (about 5 KB a knot).
//
//   const FrameTableReference table(path.curve(), path.arc_length(), spec.orientation);
//   EXPECT_EQ(table.frame_at(s, param, t).up, path.orientation().frame_at(s, param, t).up);
#pragma once

#include "motion/camera_path.h"
#include "motion/frame_math.h"
#include "motion/interval_search.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <optional>
#include <vector>

namespace flythrough {

class FrameTableReference {
 public:
  // mode must be Frenet or RotationMinimizing; a frenet path straight everywhere has no table
  // (usable() false: Orientation is follow there).
  FrameTableReference(const MotionCurve& curve, const ArcLength& arc, const OrientationSpec& spec,
                      const FrameSettings& settings = {})
      : c_(curve),
        world_up_(glm::normalize(spec.up)),
        length_(arc.length()),
        mode_(spec.mode),
        tol_(settings.parallel_tolerance),
        roll_(roll_curve(spec.roll)) {
    const int per = std::max(1, settings.samples_per_segment);
    for (int i = 0; i < c_.segment_count(); ++i) {
      const double s0 = arc.s_at(i), s1 = arc.s_at(i + 1);
      for (int k = (i == 0 ? 0 : 1); k <= per; ++k) {
        Sample sample;
        sample.s = k == per ? s1 : s0 + (s1 - s0) * k / per;
        sample.param = k == 0 ? i : k == per ? i + 1 : arc.param_at(sample.s);
        table_.push_back(sample);
      }
    }
    for (const auto& sample : table_) table_s_.push_back(sample.s);
    if (mode_ == OrientationMode::Frenet) fill_frenet();
    else fill_rotation_minimizing();
  }

  bool usable() const { return usable_; }
  size_t size() const { return table_.size(); }
  double sample_s(size_t k) const { return table_[k].s; }

  CameraFrame frame_at(double s, double param, double t) const {
    const size_t k = last_break_at_or_before(table_s_, s);
    CameraFrame frame = mode_ == OrientationMode::Frenet ? frenet_frame(s, param, k) : rmf_frame(param, k);
    if (mode_ != OrientationMode::Frenet && seam_twist_ != 0) {
      frame.up = rotate_about(frame.up, frame.forward, seam_twist_ * s / length_);
      frame = orthonormal(frame.forward, frame.up);
    }
    return roll_ ? rolled(frame, (*roll_)(t)) : frame;
  }

 private:
  struct Sample {
    double s = 0, param = 0;
    CameraFrame frame;
    bool valid = true;
  };

  void fill_frenet() {
    for (auto& sample : table_) {
      sample.frame.forward = c_.unit_tangent(sample.param);
      const auto up = frenet_up(c_, sample.param, tol_);
      sample.valid = up.has_value();
      if (up) sample.frame.up = *up;
    }
    const dvec3* previous = nullptr;
    for (auto& sample : table_) {
      if (!sample.valid) continue;
      if (glm::dot(sample.frame.up, previous ? *previous : world_up_) < 0) sample.frame.up = -sample.frame.up;
      previous = &sample.frame.up;
    }
    const long n = long(table_.size());
    prev_valid_.assign(table_.size(), -1);
    next_valid_.assign(table_.size(), -1);
    for (long k = 0, last = -1; k < n; ++k) prev_valid_[size_t(k)] = last = table_[size_t(k)].valid ? k : last;
    for (long k = n - 1, next = -1; k >= 0; --k) next_valid_[size_t(k)] = next = table_[size_t(k)].valid ? k : next;
    usable_ = prev_valid_.back() >= 0;
  }

  void fill_rotation_minimizing() {
    const dvec3 t0 = c_.unit_tangent(0);
    const auto up0 = perpendicular_unit(world_up_, t0, tol_);
    table_[0].frame = orthonormal(t0, up0 ? *up0 : first_frame_up(t0, tol_));
    for (size_t k = 1; k < table_.size(); ++k) table_[k].frame = rmf_frame(table_[k].param, k - 1);
    if (c_.closed()) {
      const CameraFrame& end = table_.back().frame;
      const auto start_up = perpendicular_unit(table_.front().frame.up, end.forward, tol_);
      if (start_up) seam_twist_ = signed_angle(end.up, *start_up, end.forward);
    }
  }

  CameraFrame frenet_frame(double s, double param, size_t k) const {
    const dvec3 forward = c_.unit_tangent(param);
    if (auto frenet = frenet_up(c_, param, tol_)) {
      dvec3 up = *frenet;
      const long ref = table_[k].valid                                  ? long(k)
                       : (k + 1 < table_.size() && table_[k + 1].valid) ? long(k + 1)
                       : prev_valid_[k] >= 0                            ? prev_valid_[k]
                                                                        : next_valid_[k];
      if (ref >= 0 && glm::dot(up, table_[size_t(ref)].frame.up) < 0) up = -up;
      return orthonormal(forward, up);
    }
    const long a = prev_valid_[k];
    const long b = (k + 1 < next_valid_.size() && table_[k].s < s) ? next_valid_[k + 1] : next_valid_[k];
    auto projected = [&](long i) {
      auto up = perpendicular_unit(table_[size_t(i)].frame.up, forward, tol_);
      return up ? *up : first_frame_up(forward, tol_);
    };
    if (a < 0) return orthonormal(forward, projected(b));
    if (b < 0) return orthonormal(forward, projected(a));
    const dvec3 ua = projected(a), ub = projected(b);
    const double sa = table_[size_t(a)].s, sb = table_[size_t(b)].s;
    const double f = sb > sa ? std::clamp((s - sa) / (sb - sa), 0.0, 1.0) : 0.0;
    return orthonormal(forward, rotate_about(ua, forward, f * signed_angle(ua, ub, forward)));
  }

  CameraFrame rmf_frame(double param, size_t k) const {
    return rmf_step(c_, table_[k].frame, table_[k].param, param, tol_);
  }

  const MotionCurve& c_;
  dvec3 world_up_;
  double length_;
  OrientationMode mode_;
  double tol_;
  std::optional<MonotoneCubic> roll_;
  std::vector<Sample> table_;
  std::vector<double> table_s_;
  std::vector<long> prev_valid_, next_valid_;
  bool usable_ = true;
  double seam_twist_ = 0;
};

// Orientation's frame against the table's at s (param from the arc length), bit for bit: the
// number of the six components that differ (0 when identical).
inline int frame_bits_differ(const CameraFrame& a, const CameraFrame& b) {
  int differ = 0;
  for (int i = 0; i < 3; ++i) differ += (a.forward[i] != b.forward[i]) + (a.up[i] != b.up[i]);
  return differ;
}

}  // namespace flythrough
