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
// history is defined on a table of samples in arc length, so a frame is a pure function of s and
// t; the table itself is not kept (a few hundred bytes per knot, see "No table" below).
//
//   Result<Orientation> orientation = Orientation::build(curve, arc, spec.orientation);
//   CameraFrame frame = orientation->frame_at(s, arc->param_at(s), t);
#pragma once

#include "base/error.h"
#include "motion/arc_length.h"
#include "motion/curve.h"
#include "motion/frame_math.h"
#include "motion/monotone_cubic.h"
#include "motion/path_spec.h"

#include <memory>
#include <optional>
#include <utility>
#include <vector>

namespace flythrough {

struct FrameSettings {
  // Table samples per curve segment, equally spaced in arc length. Sets how finely the
  // frenet sign rule, the straight-span interpolation and the rotation-minimizing transport are
  // resolved; the double reflection's error falls as (spacing)^4 (Wang et al.).
  int samples_per_segment = 64;
  // sin of the angle below which two directions count as parallel (up vs forward, P' vs P'').
  double parallel_tolerance = 1e-9;
  // rotation-minimizing: the transported up is kept at every n-th sample; a frame between is
  // carried again from the one kept before it. Memory 24 / n bytes a sample, up to n - 1 extra
  // steps a query; the frames do not depend on n.
  int transport_checkpoint_spacing = 8;
};

class Orientation {
 public:
  // An Error when keyed mode has not one rotation per knot.
  static Result<Orientation> build(std::shared_ptr<const MotionCurve> curve, std::shared_ptr<const ArcLength> arc,
                                   const OrientationSpec& spec, const FrameSettings& settings = {});

  // The frame at arc length s (param = arc.param_at(s), passed in since the caller has it) and
  // time t (for roll).
  CameraFrame frame_at(double s, double param, double t) const;

  OrientationMode mode() const { return mode_; }
  double look_ahead_distance() const { return distance_; }
  // Where the camera aims at arc length s: the look-ahead point, or the center of interest.
  std::optional<dvec3> aim_point(double s) const;

 private:
  void build_direct_frames();
  bool build_frenet_signs();
  void build_rotation_minimizing_checkpoints();
  CameraFrame unrolled_frame(double s, double param) const;
  std::optional<CameraFrame> direct_frame(double s, double param) const;
  CameraFrame direct_or_fallback(double s, double param, const CameraFrame& before) const;
  // No table: sample k's arc length and parameter are recomputed from the knots' arc lengths by
  // the table's formula (samples_per_segment per segment, equally spaced in arc length), and its
  // frame from what the mode keeps, in the same operations as a table build would do them:
  //   direct modes  the direct rule, except the samples where it needed the frame before
  //                 (fallback_frames_)
  //   frenet        the raw Frenet up, negated where the sign rule flipped it (1 bit a sample);
  //                 the straight spans (runs of samples without a Frenet up) by index
  //   rotation-min  the up every transport_checkpoint_spacing samples, carried on from there
  size_t sample_count() const;
  double sample_s(size_t k) const;
  double sample_param(size_t k) const;
  size_t sample_before(double s) const;
  CameraFrame direct_sample_frame(size_t k) const;
  const std::pair<size_t, size_t>* straight_run(size_t k) const;
  long usable_at_or_before(size_t k) const;
  long usable_at_or_after(size_t k) const;
  dvec3 frenet_sample_up(size_t k) const;
  CameraFrame frenet_frame(double s, double param, size_t k) const;
  CameraFrame frenet_straight_frame(double s, const dvec3& forward, size_t k) const;
  CameraFrame rotation_minimizing_sample(size_t k, double& param) const;
  CameraFrame rotation_minimizing_frame(double s, double param, size_t k) const;
  CameraFrame keyed_frame(double param) const;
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
  std::vector<double> knot_s_;                                   // arc length at each knot (every mode but keyed)
  std::vector<std::pair<size_t, CameraFrame>> fallback_frames_;  // direct modes: sample 0 and
                                                                 // degenerate samples, by index
  std::vector<bool> frenet_flipped_;                             // frenet: the sign rule negated sample k's up
  std::vector<std::pair<size_t, size_t>> straight_runs_;         // frenet: [first, end) sample runs
  std::vector<dvec3> checkpoint_ups_;                            // rotation-minimizing: up at every spacing-th sample
  std::optional<MonotoneCubic> roll_;
  std::vector<dquat> rotations_;  // keyed: one per knot
};

}  // namespace flythrough
