#include "motion/frames.h"

#include "motion/interval_search.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace flythrough {

dvec3 CameraFrame::right() const { return glm::cross(forward, up); }

dvec3 rotate_about(const dvec3& v, const dvec3& axis, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return v * c + glm::cross(axis, v) * s + axis * (glm::dot(axis, v) * (1 - c));
}

std::optional<dvec3> perpendicular_unit(const dvec3& v, const dvec3& n, double tolerance) {
  const double len = glm::length(v);
  if (!(len > 0)) return std::nullopt;
  const dvec3 p = v / len - n * glm::dot(n, v / len);
  const double plen = glm::length(p);
  if (plen <= tolerance) return std::nullopt;
  return p / plen;
}

namespace {

// Signed angle from a to b about unit axis n (both projected onto the plane normal to n).
double signed_angle(const dvec3& a, const dvec3& b, const dvec3& n) {
  return std::atan2(glm::dot(glm::cross(a, b), n), glm::dot(a, b));
}

// The up of the first frame when world up is unusable: +Z, or +X if forward is along Z.
dvec3 first_frame_up(const dvec3& forward, double tolerance) {
  if (auto up = perpendicular_unit(dvec3(0, 0, 1), forward, tolerance)) return *up;
  return *perpendicular_unit(dvec3(1, 0, 0), forward, tolerance);
}

// The notes' v = w x (P' x P''), normalized; nullopt where P' and P'' are parallel or P'' = 0.
// Unit vectors are crossed, so tiny and huge curves neither underflow nor overflow.
std::optional<dvec3> frenet_up(const MotionCurve& curve, double param, double tolerance) {
  const dvec3 d1 = curve.derivative(param), d2 = curve.second_derivative(param);
  const double l1 = glm::length(d1), l2 = glm::length(d2);
  if (!(l1 > 0) || !(l2 > 0)) return std::nullopt;
  const dvec3 w = d1 / l1, b = glm::cross(w, d2 / l2);
  if (!(glm::length(b) > tolerance)) return std::nullopt;
  return glm::normalize(glm::cross(w, glm::normalize(b)));
}

// Makes (forward, up) orthonormal to rounding: the contract callers rely on.
CameraFrame orthonormal(const dvec3& forward, const dvec3& up) {
  const dvec3 f = glm::normalize(forward);
  dvec3 u = up - f * glm::dot(f, up);
  u = glm::normalize(u);
  u = glm::normalize(u - f * glm::dot(f, u));  // a second pass removes the residue of the first
  return {f, u};
}

// Roll keys in degrees over time as a curve in radians; nullopt when the path has no roll.
std::optional<MonotoneCubic> roll_curve(const std::vector<ScalarKey>& keys) {
  if (keys.empty()) return std::nullopt;
  std::vector<double> ts, angles;
  for (const auto& key : keys) {
    ts.push_back(key.t);
    angles.push_back(key.value * std::numbers::pi / 180);
  }
  return MonotoneCubic(std::move(ts), std::move(angles));
}

}  // namespace

Orientation Orientation::build(std::shared_ptr<const MotionCurve> curve,
                               std::shared_ptr<const ArcLength> arc, const OrientationSpec& spec,
                               const FrameSettings& settings) {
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
    if (spec.rotations.size() != knots) throw std::invalid_argument("Orientation: keyed needs one rotation per knot");
    for (const dquat& q : spec.rotations) o.rotations_.push_back(glm::normalize(q));
    return o;  // no table: a keyed frame is a function of param alone
  }
  switch (o.mode_) {
    case OrientationMode::Follow:
    case OrientationMode::LookAhead:
    case OrientationMode::CenterOfInterest: o.build_direct_frames(); return o;
    default: o.build_table(); break;
  }
  switch (o.mode_) {
    case OrientationMode::Frenet:
      if (!o.fill_frenet_frames()) {
        // Straight everywhere: the notes' frame does not exist, so frenet is follow.
        OrientationSpec follow = spec;
        follow.mode = OrientationMode::Follow;
        return build(o.curve_, o.arc_, follow, settings);
      }
      break;
    case OrientationMode::RotationMinimizing: o.fill_rotation_minimizing_frames(); break;
    default: break;  // keyed and the direct modes returned above
  }
  return o;
}

// The table: samples equally spaced in arc length within each segment, both ends included.
void Orientation::build_table() {
  const int per_segment = std::max(1, settings_.samples_per_segment);
  const MotionCurve& c = *curve_;
  // Exact sizes up front: growing by doubling would hold up to 3x the table while it copies.
  const std::size_t samples = std::size_t(c.segment_count()) * std::size_t(per_segment) + 1;
  table_.reserve(samples);
  table_s_.reserve(samples);
  for (int i = 0; i < c.segment_count(); ++i) {
    const double s0 = arc_->s_at(i), s1 = arc_->s_at(i + 1);
    for (int k = (i == 0 ? 0 : 1); k <= per_segment; ++k) {
      Sample sample;
      sample.s = k == per_segment ? s1 : s0 + (s1 - s0) * k / per_segment;
      sample.param = k == 0 ? i : k == per_segment ? i + 1 : arc_->param_at(sample.s);
      table_.push_back(sample);
    }
  }
  for (const auto& sample : table_) table_s_.push_back(sample.s);
}

// follow, look-ahead and center-of-interest: each sample's frame by the direct rule, falling back
// to the one before it; only sample 0 and the samples that fell back are kept.
void Orientation::build_direct_frames() {
  const double tol = settings_.parallel_tolerance;
  const MotionCurve& c = *curve_;
  knot_s_.reserve(std::size_t(c.segment_count()) + 1);
  for (int i = 0; i <= c.segment_count(); ++i) knot_s_.push_back(arc_->s_at(i));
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
  for (size_t k = 1; k < direct_sample_count(); ++k) {
    const double s = direct_sample_s(k), param = direct_sample_param(k);
    if (auto frame = direct_frame(s, param)) {
      before = *frame;
    } else {
      before = direct_or_fallback(s, param, before);
      fallback_frames_.emplace_back(k, before);
    }
  }
}

size_t Orientation::direct_sample_count() const {
  return (knot_s_.size() - 1) * size_t(std::max(1, settings_.samples_per_segment)) + 1;
}

// build_table's sample k: segment i's samples 1..per (segment 0 also has sample 0 at its start).
double Orientation::direct_sample_s(size_t k) const {
  const size_t per = size_t(std::max(1, settings_.samples_per_segment));
  const size_t i = k == 0 ? 0 : (k - 1) / per, j = k - i * per;
  const double s0 = knot_s_[i], s1 = knot_s_[std::min(i + 1, knot_s_.size() - 1)];
  return j == per ? s1 : s0 + (s1 - s0) * double(j) / double(per);
}

double Orientation::direct_sample_param(size_t k) const {
  const size_t per = size_t(std::max(1, settings_.samples_per_segment));
  const size_t i = k == 0 ? 0 : (k - 1) / per, j = k - i * per;
  return j == 0 ? double(i) : j == per ? double(i + 1) : arc_->param_at(direct_sample_s(k));
}

// last_break_at_or_before over the samples' arc lengths, which never decrease with k.
size_t Orientation::direct_sample_before(double s) const {
  size_t low = 0, count = direct_sample_count();  // find the first k with s < s_k
  while (count > 0) {
    const size_t half = count / 2;
    if (!(s < direct_sample_s(low + half))) {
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
  return *direct_frame(direct_sample_s(k), direct_sample_param(k));
}

// Raw Frenet up at each sample (invalid on straight spans), its sign made continuous, the nearest
// usable samples indexed, then the straight spans filled in. false: straight everywhere.
bool Orientation::fill_frenet_frames() {
  const double tol = settings_.parallel_tolerance;
  const MotionCurve& c = *curve_;
  auto& table = table_;
  for (auto& sample : table) {
    sample.frame.forward = c.unit_tangent(sample.param);
    const auto up = frenet_up(c, sample.param, tol);
    sample.valid = up.has_value();
    if (up) sample.frame.up = *up;
  }
  // Sign rule: v . world_up >= 0 at the first usable sample, then continuous.
  const dvec3* previous = nullptr;
  for (auto& sample : table) {
    if (!sample.valid) continue;
    const dvec3 reference = previous ? *previous : world_up_;
    if (glm::dot(sample.frame.up, reference) < 0) sample.frame.up = -sample.frame.up;
    previous = &sample.frame.up;
  }
  const long n = static_cast<long>(table.size());
  prev_valid_.assign(table.size(), -1);
  next_valid_.assign(table.size(), -1);
  for (long k = 0, last = -1; k < n; ++k) {
    if (table[size_t(k)].valid) last = k;
    prev_valid_[size_t(k)] = last;
  }
  for (long k = n - 1, next = -1; k >= 0; --k) {
    if (table[size_t(k)].valid) next = k;
    next_valid_[size_t(k)] = next;
  }
  if (prev_valid_.back() < 0) return false;
  for (size_t k = 0; k < table.size(); ++k)
    if (!table[k].valid) table[k].frame = frenet_frame(table[k].s, table[k].param, k);
  return true;
}

// Up carried from the first frame by double reflection; a closed path's seam twist measured.
void Orientation::fill_rotation_minimizing_frames() {
  const double tol = settings_.parallel_tolerance;
  const MotionCurve& c = *curve_;
  auto& table = table_;
  const dvec3 t0 = c.unit_tangent(0);
  const auto up0 = perpendicular_unit(world_up_, t0, tol);
  table[0].frame = orthonormal(t0, up0 ? *up0 : first_frame_up(t0, tol));
  for (size_t k = 1; k < table.size(); ++k)
    table[k].frame = rmf_frame(table[k].s, table[k].param, k - 1);
  if (c.closed()) {
    // The transported frame comes back twisted by some angle; undo it gradually.
    const CameraFrame& end = table.back().frame;
    const auto start_up = perpendicular_unit(table.front().frame.up, end.forward, tol);
    if (start_up) seam_twist_ = signed_angle(end.up, *start_up, end.forward);
  }
}

size_t Orientation::sample_before(double s) const {
  return last_break_at_or_before(table_s_, s);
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
    forward = glm::length(w) > 1e-12 * std::max(curve_->scale(), glm::length(*aim))
                  ? glm::normalize(w)
                  : before.forward;
  }
  auto up = perpendicular_unit(world_up_, forward, tol);
  if (!up) up = perpendicular_unit(before.up, forward, tol);
  if (!up) up = first_frame_up(forward, tol);  // forward flipped onto the previous up: rare
  return orthonormal(forward, *up);
}

CameraFrame Orientation::frenet_frame(double s, double param, size_t k) const {
  const MotionCurve& c = *curve_;
  const double tol = settings_.parallel_tolerance;
  const dvec3 forward = c.unit_tangent(param);
  if (auto frenet = frenet_up(c, param, tol)) {
    dvec3 up = *frenet;
    // Sign from the nearest usable table frame, so the frame never flips between samples.
    const long ref = next_valid_.empty() ? -1
                     : table_[k].valid ? long(k)
                     : (k + 1 < table_.size() && table_[k + 1].valid) ? long(k + 1)
                     : prev_valid_[k] >= 0 ? prev_valid_[k] : next_valid_[k];
    if (ref >= 0 && glm::dot(up, table_[size_t(ref)].frame.up) < 0) up = -up;
    return orthonormal(forward, up);
  }
  // A straight span: rotate about forward from the last good frame before to the first after.
  const long a = prev_valid_[k];
  const long bi = (k + 1 < next_valid_.size() && table_[k].s < s) ? next_valid_[k + 1] : next_valid_[k];
  auto projected = [&](long i) {
    auto up = perpendicular_unit(table_[size_t(i)].frame.up, forward, tol);
    return up ? *up : first_frame_up(forward, tol);
  };
  if (a < 0) return orthonormal(forward, projected(bi));
  if (bi < 0) return orthonormal(forward, projected(a));
  const dvec3 ua = projected(a), ub = projected(bi);
  const double sa = table_[size_t(a)].s, sb = table_[size_t(bi)].s;
  const double f = sb > sa ? std::clamp((s - sa) / (sb - sa), 0.0, 1.0) : 0.0;
  return orthonormal(forward, rotate_about(ua, forward, f * signed_angle(ua, ub, forward)));
}

// One double-reflection step (Wang, Juttler, Zheng, Liu 2008) from table sample k to s.
CameraFrame Orientation::rmf_frame(double s, double param, size_t k) const {
  const Sample& from = table_[k];
  const dvec3 x0 = curve_->position(from.param), x1 = curve_->position(param);
  const dvec3 t0 = from.frame.forward, t1 = curve_->unit_tangent(param);
  dvec3 r = from.frame.up;
  const dvec3 v1 = x1 - x0;
  const double c1 = glm::dot(v1, v1);
  if (c1 > 0) {
    const dvec3 r_l = r - (2 / c1) * glm::dot(v1, r) * v1;
    const dvec3 t_l = t0 - (2 / c1) * glm::dot(v1, t0) * v1;
    const dvec3 v2 = t1 - t_l;
    const double c2 = glm::dot(v2, v2);
    r = c2 > 0 ? r_l - (2 / c2) * glm::dot(v2, r_l) * v2 : r_l;
  }
  (void)s;
  auto up = perpendicular_unit(r, t1, settings_.parallel_tolerance);
  return orthonormal(t1, up ? *up : first_frame_up(t1, settings_.parallel_tolerance));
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
  if (!knot_s_.empty()) return direct_or_fallback(s, param, direct_sample_frame(direct_sample_before(s)));
  const size_t k = sample_before(s);
  switch (mode_) {
    case OrientationMode::Frenet: return frenet_frame(s, param, k);
    case OrientationMode::RotationMinimizing: {
      CameraFrame frame = rmf_frame(s, param, k);
      if (seam_twist_ != 0) {
        frame.up = rotate_about(frame.up, frame.forward, seam_twist_ * s / length_);
        frame = orthonormal(frame.forward, frame.up);
      }
      return frame;
    }
    default: return direct_or_fallback(s, param, table_[k].frame);  // not reached: direct modes return above
  }
}

CameraFrame Orientation::frame_at(double s, double param, double t) const {
  CameraFrame frame = unrolled_frame(s, param);
  if (roll_) {
    // Positive roll turns up toward the camera's right (the view banks right).
    const double angle = (*roll_)(t);
    frame = orthonormal(frame.forward, std::cos(angle) * frame.up + std::sin(angle) * frame.right());
  }
  return frame;
}

}  // namespace flythrough
