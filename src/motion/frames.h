// Camera frames along a path: which way the camera looks (forward) and which way is up, for each
// orientation mode of the path format. right = cross(forward, up). Frames are orthonormal to 1e-12.
//
// Modes (the lecture notes' (u, v, w) is (left, up, forward) here: w = forward, v = up,
// u = up x forward = -right):
//   follow               forward = unit tangent; up = world up made perpendicular to it.
//   frenet               w = P', u = P' x P'', v = w x u (up points away from the centre of
//                        curvature); sign of v kept continuous, straight spans interpolated.
//   rotation-minimizing  up carried by the double reflection method (Wang et al. 2008); closed
//                        paths spread the seam's twist linearly in arc length.
//   center-of-interest   w = center - P, u = up x w, v = w x u.
//   look-ahead           w = P(s + distance) - P, then as center-of-interest.
//   keyed                a rotation per knot (forward = q (0,0,-1), up = q (0,1,0)), slerped the
//                        short way in the curve parameter: exact at the knots, so a path whose
//                        knots are a camera's keys (knot-times timing) reproduces it at every key.
// Degenerate cases fall back to the frame before them (see frames.cpp). Everything that needs
// history is computed once on a table in arc length, so a frame is a pure function of s and t.
//
//   Orientation orientation = Orientation::build(curve, arc, spec.orientation);
//   CameraFrame frame = orientation.frame_at(s, t);
#pragma once

#include "motion/arc_length.h"
#include "motion/curve.h"
#include "motion/monotone_cubic.h"
#include "motion/path_spec.h"

#include <memory>
#include <optional>
#include <vector>

namespace flythrough {

struct CameraFrame {
  dvec3 forward{0, 0, -1};
  dvec3 up{0, 1, 0};
  dvec3 right() const;
};

struct FrameSettings {
  // Frame-table samples per curve segment, equally spaced in arc length. Sets how finely the
  // frenet sign rule, the straight-span interpolation and the rotation-minimizing transport are
  // resolved; the double reflection's error falls as (spacing)^4 (Wang et al.).
  int samples_per_segment = 64;
  // sin of the angle below which two directions count as parallel (up vs forward, P' vs P'').
  double parallel_tolerance = 1e-9;
};

class Orientation {
 public:
  static Orientation build(std::shared_ptr<const MotionCurve> curve,
                           std::shared_ptr<const ArcLength> arc, const OrientationSpec& spec,
                           const FrameSettings& settings = {});

  // The frame at arc length s (param = arc.param_at(s), passed in since the caller has it) and
  // time t (for roll).
  CameraFrame frame_at(double s, double param, double t) const;

  OrientationMode mode() const { return mode_; }
  double look_ahead_distance() const { return distance_; }
  // Where the camera aims at arc length s: the look-ahead point, or the center of interest.
  std::optional<dvec3> aim_point(double s) const;

 private:
  struct Sample {
    double s = 0, param = 0;
    CameraFrame frame;
    bool valid = true;  // frenet: P' x P'' usable here
  };

  void build_table();
  void build_direct_frames();
  bool fill_frenet_frames();
  void fill_rotation_minimizing_frames();
  CameraFrame unrolled_frame(double s, double param) const;
  std::optional<CameraFrame> direct_frame(double s, double param) const;
  CameraFrame direct_or_fallback(double s, double param, const CameraFrame& before) const;
  // The direct modes keep no table: sample k's arc length and parameter are recomputed from the
  // knots' arc lengths by build_table's formula, and its frame by the direct rule, except where
  // the rule needed the frame before (stored in fallback_frames_): the same frames in ~1/40 of
  // the memory (8 bytes per knot instead of ~5 KB).
  size_t direct_sample_count() const;
  double direct_sample_s(size_t k) const;
  double direct_sample_param(size_t k) const;
  size_t direct_sample_before(double s) const;
  CameraFrame direct_sample_frame(size_t k) const;
  CameraFrame frenet_frame(double s, double param, size_t k) const;
  CameraFrame rmf_frame(double s, double param, size_t k) const;
  CameraFrame keyed_frame(double param) const;
  size_t sample_before(double s) const;
  dvec3 point_at(double s) const;

  std::shared_ptr<const MotionCurve> curve_;
  std::shared_ptr<const ArcLength> arc_;
  OrientationMode mode_ = OrientationMode::Follow;
  dvec3 world_up_{0, 1, 0};
  dvec3 center_{0};
  double distance_ = 0;
  double length_ = 0;
  double seam_twist_ = 0;  // rotation-minimizing on a closed path: twist spread over L
  FrameSettings settings_;
  std::vector<Sample> table_;
  std::vector<double> table_s_;
  std::vector<long> prev_valid_, next_valid_;  // frenet: nearest usable samples, -1 if none
  std::vector<double> knot_s_;  // direct modes: arc length at each knot
  std::vector<std::pair<size_t, CameraFrame>> fallback_frames_;  // direct modes: sample 0 and
                                                                 // degenerate samples, by index
  std::optional<MonotoneCubic> roll_;
  std::vector<dquat> rotations_;  // keyed: one per knot
};

// Rotates v about the unit axis by angle (radians), right-handed (Rodrigues).
dvec3 rotate_about(const dvec3& v, const dvec3& axis, double angle);

// v made perpendicular to unit n and normalized; nullopt when v is parallel to n (|sin| <= tol).
std::optional<dvec3> perpendicular_unit(const dvec3& v, const dvec3& n, double tolerance);

}  // namespace flythrough
