#include "motion/frames.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace flythrough {

Result<Orientation> Orientation::build(std::shared_ptr<const MotionCurve> curve, std::shared_ptr<const ArcLength> arc,
                                       const OrientationSpec& spec, const FrameSettings& settings) {
  Orientation o;
  o.curve_ = std::move(curve);
  o.arc_ = std::move(arc);
  o.mode_ = spec.mode;
  o.world_up_ = glm::normalize(spec.up);
  o.center_ = spec.center;
  o.length_ = o.arc_->length();
  o.distance_ = spec.distance.value_or(o.length_ / 20);
  o.settings_ = settings;
  o.roll_ = roll_curve(spec.roll);
  if (o.mode_ == OrientationMode::Keyed) {
    const std::size_t knots = std::size_t(o.curve_->segment_count()) + (o.curve_->closed() ? 0 : 1);
    if (spec.rotations.size() != knots) return fail("", "", "Orientation: keyed needs one rotation per knot");
    for (const dquat& q : spec.rotations) o.rotations_.push_back(glm::normalize(q));
    return o;  // no table: a keyed frame is a function of param alone
  }
  o.knot_s_.reserve(std::size_t(o.curve_->segment_count()) + 1);
  for (int i = 0; i <= o.curve_->segment_count(); ++i) o.knot_s_.push_back(o.arc_->s_at(i));
  switch (o.mode_) {
    case OrientationMode::Frenet:
      if (!o.build_frenet_signs()) {
        // Straight everywhere: the notes' frame does not exist, so frenet is follow.
        OrientationSpec follow = spec;
        follow.mode = OrientationMode::Follow;
        return build(o.curve_, o.arc_, follow, settings);
      }
      break;
    case OrientationMode::RotationMinimizing: o.build_rotation_minimizing_checkpoints(); break;
    default: o.build_direct_frames(); break;  // follow, look-ahead, center-of-interest
  }
  return o;
}

// follow, look-ahead and center-of-interest: each sample's frame by the direct rule, falling back
// to the one before it; only sample 0 and the samples that fell back are kept.
void Orientation::build_direct_frames() {
  const double tol = settings_.parallel_tolerance;
  const MotionCurve& c = *curve_;
  // No frame before the first: its fallbacks are the tangent and the fixed axes.
  const dvec3 t = c.unit_tangent(0);
  dvec3 forward = t;
  if (mode_ != OrientationMode::Follow) {
    const dvec3 w = aim_point(0).value() - c.position(0);
    if (glm::length(w) > 1e-12 * c.scale()) forward = glm::normalize(w);
  }
  const auto up = perpendicular_unit(world_up_, forward, tol);
  CameraFrame before = orthonormal(forward, up ? *up : first_frame_up(forward, tol));
  fallback_frames_.emplace_back(0, before);
  for (size_t k = 1; k < sample_count(); ++k) {
    const double s = sample_s(k), param = sample_param(k);
    if (auto frame = direct_frame(s, param)) {
      before = *frame;
    } else {
      before = direct_or_fallback(s, param, before);
      fallback_frames_.emplace_back(k, before);
    }
  }
}

size_t Orientation::sample_count() const {
  return (knot_s_.size() - 1) * size_t(std::max(1, settings_.samples_per_segment)) + 1;
}

// The table's sample k: segment i's samples 1..per (segment 0 also has sample 0 at its start).
double Orientation::sample_s(size_t k) const {
  const size_t per = size_t(std::max(1, settings_.samples_per_segment));
  const size_t i = k == 0 ? 0 : (k - 1) / per, j = k - i * per;
  const double s0 = knot_s_[i], s1 = knot_s_[std::min(i + 1, knot_s_.size() - 1)];
  return j == per ? s1 : s0 + (s1 - s0) * double(j) / double(per);
}

double Orientation::sample_param(size_t k) const {
  const size_t per = size_t(std::max(1, settings_.samples_per_segment));
  const size_t i = k == 0 ? 0 : (k - 1) / per, j = k - i * per;
  return j == 0 ? double(i) : j == per ? double(i + 1) : arc_->param_at(sample_s(k));
}

// last_break_at_or_before over the samples' arc lengths, which never decrease with k.
size_t Orientation::sample_before(double s) const {
  size_t low = 0, count = sample_count();  // find the first k with s < s_k
  while (count > 0) {
    const size_t half = count / 2;
    if (!(s < sample_s(low + half))) {
      low += half + 1;
      count -= half + 1;
    } else {
      count = half;
    }
  }
  return low == 0 ? 0 : low - 1;
}

CameraFrame Orientation::direct_sample_frame(size_t k) const {
  const auto kept = std::lower_bound(fallback_frames_.begin(), fallback_frames_.end(), k,
                                     [](const auto& entry, size_t index) { return entry.first < index; });
  if (kept != fallback_frames_.end() && kept->first == k) return kept->second;
  // Not kept: the direct rule did not need the frame before it here.
  return *direct_frame(sample_s(k), sample_param(k));
}

dvec3 Orientation::point_at(double s) const {
  if (curve_->closed()) {
    s = std::fmod(s, length_);
    if (s < 0) s += length_;
    return curve_->position(arc_->param_at(s));
  }
  if (s > length_) {
    // Past the end of an open path the aim point runs straight on along the end tangent.
    const double end = curve_->param_end();
    return curve_->position(end) + curve_->unit_tangent(end) * (s - length_);
  }
  return curve_->position(arc_->param_at(std::max(0.0, s)));
}

std::optional<dvec3> Orientation::aim_point(double s) const {
  if (mode_ == OrientationMode::CenterOfInterest) return center_;
  if (mode_ == OrientationMode::LookAhead) return point_at(s + distance_);
  return std::nullopt;
}

// follow, look-ahead and center-of-interest: the direct rule; nullopt where it is degenerate and
// needs the frame before.
std::optional<CameraFrame> Orientation::direct_frame(double s, double param) const {
  dvec3 forward = curve_->unit_tangent(param);
  if (auto aim = aim_point(s)) {
    const dvec3 w = *aim - curve_->position(param);
    if (!(glm::length(w) > 1e-12 * std::max(curve_->scale(), glm::length(*aim)))) return std::nullopt;
    forward = glm::normalize(w);
  }
  const auto up = perpendicular_unit(world_up_, forward, settings_.parallel_tolerance);
  if (!up) return std::nullopt;
  return orthonormal(forward, *up);
}

// The direct rule, falling back to the sample frame `before` s where the rule is degenerate.
CameraFrame Orientation::direct_or_fallback(double s, double param, const CameraFrame& before) const {
  if (auto frame = direct_frame(s, param)) return *frame;
  const double tol = settings_.parallel_tolerance;
  dvec3 forward = curve_->unit_tangent(param);
  if (auto aim = aim_point(s)) {
    const dvec3 w = *aim - curve_->position(param);
    // The camera sits on what it looks at: keep looking where it looked.
    forward =
        glm::length(w) > 1e-12 * std::max(curve_->scale(), glm::length(*aim)) ? glm::normalize(w) : before.forward;
  }
  auto up = perpendicular_unit(world_up_, forward, tol);
  if (!up) up = perpendicular_unit(before.up, forward, tol);
  if (!up) up = first_frame_up(forward, tol);  // forward flipped onto the previous up: rare
  return orthonormal(forward, *up);
}

CameraFrame Orientation::keyed_frame(double param) const {
  const int segments = curve_->segment_count();
  const double p = std::clamp(param, 0.0, double(segments));
  const int i = std::min(int(std::floor(p)), segments - 1);
  const double f = p - i;
  const dquat& a = rotations_[size_t(i)];
  const dquat& b = rotations_[size_t(i + 1) % rotations_.size()];
  // The ends exactly, so the knots (the keys) are reproduced to rounding of the rotation alone.
  const dquat q = f == 0 ? a : f == 1 ? b : glm::slerp(a, b, f);
  return orthonormal(q * dvec3(0, 0, -1), q * dvec3(0, 1, 0));
}

CameraFrame Orientation::unrolled_frame(double s, double param) const {
  if (mode_ == OrientationMode::Keyed) return keyed_frame(param);
  const size_t k = sample_before(s);
  switch (mode_) {
    case OrientationMode::Frenet: return frenet_frame(s, param, k);
    case OrientationMode::RotationMinimizing: {
      CameraFrame frame = rotation_minimizing_frame(s, param, k);
      if (seam_twist_ != 0) {
        frame.up = rotate_about(frame.up, frame.forward, seam_twist_ * s / length_);
        frame = orthonormal(frame.forward, frame.up);
      }
      return frame;
    }
    default: return direct_or_fallback(s, param, direct_sample_frame(k));
  }
}

CameraFrame Orientation::frame_at(double s, double param, double t) const {
  const CameraFrame frame = unrolled_frame(s, param);
  return roll_ ? rolled(frame, (*roll_)(t)) : frame;
}

}  // namespace flythrough
