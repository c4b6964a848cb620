// CameraPath: a validated PathSpec turned into camera motion, a pure function of time:
// position P(param(s(t))), the orientation frame, and the vertical fov. Built once (arc-length and
// frame tables), then queried at any time from any thread.
//
//   Result<CameraPath> path = CameraPath::build(spec);
//   if (!path) return fail(file, "(root)", path.error().what);   // what: "CameraPath: times count"
//   for (double t : frame_times(path->duration(), path->fps(), path->closed()))
//     CameraSample camera = path->at(t);
#pragma once

#include "base/error.h"
#include "motion/arc_length.h"
#include "motion/curve.h"
#include "motion/ease.h"
#include "motion/frames.h"
#include "motion/monotone_cubic.h"
#include "motion/path_spec.h"

#include <memory>
#include <optional>
#include <vector>

namespace flythrough {

struct CameraSample {
  double t = 0;      // time, seconds
  double s = 0;      // arc length travelled
  double param = 0;  // global curve parameter
  dvec3 position{0};
  CameraFrame frame;
  double fov_deg = 60;  // vertical
};

// The arc-length method is the spec's own (PathSpec::arc_length); these are the other tables.
struct MotionSettings {
  FrameSettings frames;
};

class CameraPath {
 public:
  // spec should be valid (the path parser guarantees it); what it cannot build from is an Error
  // with only `what` set ("CameraPath: curve has no length"), for the caller to place.
  static Result<CameraPath> build(const PathSpec& spec, const MotionSettings& settings = {});

  CameraSample at(double t) const;  // t clamped into [0, duration]

  double duration() const { return spec_.duration; }
  double fps() const { return spec_.fps; }
  bool closed() const { return spec_.curve.closed; }
  double length() const { return arc_->length(); }
  const PathSpec& spec() const { return spec_; }
  const MotionCurve& curve() const { return *curve_; }
  const ArcLength& arc_length() const { return *arc_; }
  const Orientation& orientation() const { return orientation_; }

  // Arc length travelled at time t (the timing curve alone).
  double s_at_time(double t) const;

 private:
  PathSpec spec_;
  std::shared_ptr<const MotionCurve> curve_;
  std::shared_ptr<const ArcLength> arc_;
  Orientation orientation_;
  Ease ease_;
  std::optional<MonotoneCubic> knot_time_;  // knot-times mode: param(t)
  std::optional<MonotoneCubic> fov_;
};

// The render frame grid: t_k = k / fps for k = 0 .. floor(duration * fps + 1e-9); a closed path
// leaves out the last frame when it falls on t = duration (it equals frame 0), so loops repeat.
std::vector<double> frame_times(double duration, double fps, bool closed);
int frame_count(double duration, double fps, bool closed);

// N + 1 times t_k = duration * k / N, both ends included (N >= 1).
std::vector<double> step_times(double duration, int steps);

}  // namespace flythrough
