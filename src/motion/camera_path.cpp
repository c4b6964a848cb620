#include "motion/camera_path.h"

#include <algorithm>
#include <cmath>

namespace flythrough {

namespace {

// A NaN or infinite knot (an orbit of an overflowing box) would make every tolerance NaN.
Status check_spec(const PathSpec& spec) {
  if (!(spec.duration > 0) || !(spec.fps > 0)) return fail("", "", "CameraPath: bad duration or fps");
  const auto finite = [](const dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); };
  for (const KnotSpec& k : spec.curve.points) {
    if (!finite(k.p) || (k.in && !finite(*k.in)) || (k.out && !finite(*k.out)))
      return fail("", "", "CameraPath: a knot or tangent is not finite");
  }
  return {};
}

// Knot-times timing: the curve parameter as a function of time, knot i at times[i].
Result<MonotoneCubic> knot_time_curve(const PathSpec& spec) {
  const size_t knots = spec.curve.points.size() + (spec.curve.closed ? 1 : 0);
  if (spec.timing.times.size() != knots) return fail("", "", "CameraPath: times count");
  std::vector<double> params(knots);
  for (size_t i = 0; i < knots; ++i) params[i] = double(i);
  return MonotoneCubic::from_keys(spec.timing.times, std::move(params));
}

Result<MonotoneCubic> fov_curve(const PathSpec& spec) {
  std::vector<double> ts, degrees;
  for (const auto& key : spec.fov_keys) {
    ts.push_back(key.t);
    degrees.push_back(key.value);
  }
  return MonotoneCubic::from_keys(std::move(ts), std::move(degrees));
}

}  // namespace

Result<CameraPath> CameraPath::build(const PathSpec& spec, const MotionSettings& settings) {
  if (Status checked = check_spec(spec); !checked) return fail(checked.error());
  Result<MotionCurve> curve =
      MotionCurve::from_knots(spec.curve.points, spec.curve.type, spec.curve.closed, spec.curve.continuity);
  if (!curve) return fail(curve.error());
  CameraPath path;
  path.spec_ = spec;
  path.curve_ = std::make_shared<const MotionCurve>(std::move(*curve));
  path.arc_ = make_arc_length(*path.curve_, spec.arc_length);
  if (!(path.arc_->length() > 0) || !std::isfinite(path.arc_->length()))
    return fail("", "", "CameraPath: curve has no length");
  Result<Orientation> orientation = Orientation::build(path.curve_, path.arc_, spec.orientation, settings.frames);
  if (!orientation) return fail(orientation.error());
  path.orientation_ = std::move(*orientation);
  Result<Ease> ease = Ease::from_spec(spec.timing.ease);
  if (!ease) return fail(ease.error());
  path.ease_ = std::move(*ease);
  if (spec.timing.mode == TimingMode::KnotTimes) {
    Result<MonotoneCubic> knot_time = knot_time_curve(spec);
    if (!knot_time) return fail(knot_time.error());
    path.knot_time_ = std::move(*knot_time);
  }
  if (!spec.fov_keys.empty()) {
    Result<MonotoneCubic> fov = fov_curve(spec);
    if (!fov) return fail(fov.error());
    path.fov_ = std::move(*fov);
  }
  return path;
}

double CameraPath::s_at_time(double t) const {
  t = std::clamp(t, 0.0, spec_.duration);
  if (knot_time_) return arc_->s_at((*knot_time_)(t));
  return arc_->length() * ease_(t / spec_.duration);
}

CameraSample CameraPath::at(double t) const {
  CameraSample sample;
  sample.t = std::clamp(t, 0.0, spec_.duration);
  if (knot_time_) {
    sample.param = std::clamp((*knot_time_)(sample.t), 0.0, curve_->param_end());
    sample.s = arc_->s_at(sample.param);
  } else {
    sample.s = arc_->length() * ease_(sample.t / spec_.duration);
    sample.param = arc_->param_at(sample.s);
  }
  sample.position = curve_->position(sample.param);
  sample.frame = orientation_.frame_at(sample.s, sample.param, sample.t);
  sample.fov_deg = fov_ ? (*fov_)(sample.t) : spec_.fov;
  return sample;
}

int frame_count(double duration, double fps, bool closed) {
  const double last = std::floor(duration * fps + 1e-9);
  int count = static_cast<int>(std::min(last, 2e9)) + 1;
  if (closed && count > 1 && std::abs((count - 1) / fps - duration) <= 1e-9 * duration) --count;
  return count;
}

std::vector<double> frame_times(double duration, double fps, bool closed) {
  const int count = frame_count(duration, fps, closed);
  std::vector<double> times(static_cast<size_t>(count));
  for (int k = 0; k < count; ++k) times[size_t(k)] = k / fps;
  return times;
}

std::vector<double> step_times(double duration, int steps) {
  steps = std::max(1, steps);
  std::vector<double> times(static_cast<size_t>(steps) + 1);
  for (int k = 0; k <= steps; ++k) times[size_t(k)] = k == steps ? duration : duration * k / steps;
  return times;
}

}  // namespace flythrough
