// Orientation's two modes whose frames run along the path, without a frame table: frenet (the
// sign rule carries the sign of up from sample to sample) and rotation-minimizing (the double
// reflection carries up). Each keeps only what the path's history decides (a sign bit a sample;
// the up every transport_checkpoint_spacing samples) and recomputes the rest of a sample exactly
// as a table build would, in the same operations, so frames are bit for bit the table's.
#include "motion/frames.h"

#include <glm/geometric.hpp>

#include <algorithm>

namespace flythrough {

// Raw Frenet up at each sample, its sign made continuous (v . world_up >= 0 at the first usable
// sample); the sign flips and the straight spans are kept. false: straight everywhere.
bool Orientation::build_frenet_signs() {
  const double tol = settings_.parallel_tolerance;
  const size_t n = sample_count();
  constexpr size_t kNone = size_t(-1);
  frenet_flipped_.assign(n, false);
  std::optional<dvec3> previous;
  size_t run_first = kNone;
  for (size_t k = 0; k < n; ++k) {
    auto up = frenet_up(*curve_, sample_param(k), tol);
    if (!up) {
      if (run_first == kNone) run_first = k;
      continue;
    }
    if (run_first != kNone) straight_runs_.emplace_back(run_first, k);
    run_first = kNone;
    if (glm::dot(*up, previous ? *previous : world_up_) < 0) {
      up = -*up;
      frenet_flipped_[k] = true;
    }
    previous = up;
  }
  if (run_first != kNone) straight_runs_.emplace_back(run_first, n);
  return previous.has_value();
}

// The straight span holding sample k, or nullptr where k has a Frenet up.
const std::pair<size_t, size_t>* Orientation::straight_run(size_t k) const {
  auto it = std::upper_bound(straight_runs_.begin(), straight_runs_.end(), k,
                             [](size_t index, const auto& run) { return index < run.first; });
  if (it == straight_runs_.begin()) return nullptr;
  --it;
  return k < it->second ? &*it : nullptr;
}

// The nearest sample with a Frenet up at or before k (after k); -1 if none.
long Orientation::usable_at_or_before(size_t k) const {
  const auto* run = straight_run(k);
  return !run ? long(k) : run->first == 0 ? -1 : long(run->first) - 1;
}

long Orientation::usable_at_or_after(size_t k) const {
  const auto* run = straight_run(k);
  return !run ? long(k) : run->second == sample_count() ? -1 : long(run->second);
}

// A usable sample's up as the table held it: the raw Frenet up with the sign rule applied.
dvec3 Orientation::frenet_sample_up(size_t k) const {
  const dvec3 up = *frenet_up(*curve_, sample_param(k), settings_.parallel_tolerance);
  return frenet_flipped_[k] ? -up : up;
}

CameraFrame Orientation::frenet_frame(double s, double param, size_t k) const {
  const dvec3 forward = curve_->unit_tangent(param);
  auto frenet = frenet_up(*curve_, param, settings_.parallel_tolerance);
  if (!frenet) return frenet_straight_frame(s, forward, k);
  // Sign from the nearest usable sample, so the frame never flips between samples.
  const bool next_usable = k + 1 < sample_count() && !straight_run(k + 1);
  const long before = usable_at_or_before(k);
  const long ref = !straight_run(k) ? long(k)
                   : next_usable    ? long(k + 1)
                   : before >= 0    ? before
                                    : usable_at_or_after(k);
  dvec3 up = *frenet;
  if (ref >= 0 && glm::dot(up, frenet_sample_up(size_t(ref))) < 0) up = -up;
  return orthonormal(forward, up);
}

// A straight span: rotate about forward from the last good frame before to the first after.
CameraFrame Orientation::frenet_straight_frame(double s, const dvec3& forward, size_t k) const {
  const double tol = settings_.parallel_tolerance;
  const long a = usable_at_or_before(k);
  const long bi = (k + 1 < sample_count() && sample_s(k) < s) ? usable_at_or_after(k + 1) : usable_at_or_after(k);
  auto projected = [&](long i) {
    auto up = perpendicular_unit(frenet_sample_up(size_t(i)), forward, tol);
    return up ? *up : first_frame_up(forward, tol);
  };
  if (a < 0) return orthonormal(forward, projected(bi));
  if (bi < 0) return orthonormal(forward, projected(a));
  const dvec3 ua = projected(a), ub = projected(bi);
  const double sa = sample_s(size_t(a)), sb = sample_s(size_t(bi));
  const double f = sb > sa ? std::clamp((s - sa) / (sb - sa), 0.0, 1.0) : 0.0;
  return orthonormal(forward, rotate_about(ua, forward, f * signed_angle(ua, ub, forward)));
}

// Up carried from the first frame by double reflection, kept every spacing-th sample; a closed
// path's seam twist measured.
void Orientation::build_rotation_minimizing_checkpoints() {
  const double tol = settings_.parallel_tolerance;
  const size_t spacing = size_t(std::max(1, settings_.transport_checkpoint_spacing));
  const size_t n = sample_count();
  const dvec3 t0 = curve_->unit_tangent(0);
  const auto up0 = perpendicular_unit(world_up_, t0, tol);
  CameraFrame frame = orthonormal(t0, up0 ? *up0 : first_frame_up(t0, tol));
  checkpoint_ups_.reserve((n - 1) / spacing + 1);
  checkpoint_ups_.push_back(frame.up);
  double param = sample_param(0);
  for (size_t k = 1; k < n; ++k) {
    const double next = sample_param(k);
    frame = rmf_step(*curve_, frame, param, next, tol);
    param = next;
    if (k % spacing == 0) checkpoint_ups_.push_back(frame.up);
  }
  if (curve_->closed()) {
    // The transported frame comes back twisted by some angle; undo it gradually.
    const auto start_up = perpendicular_unit(checkpoint_ups_.front(), frame.forward, tol);
    if (start_up) seam_twist_ = signed_angle(frame.up, *start_up, frame.forward);
  }
}

// Sample k's frame (and its param): carried from the checkpoint at or before it. A sample's
// forward is glm::normalize of its unit tangent (orthonormal's contract), so only up is kept.
CameraFrame Orientation::rotation_minimizing_sample(size_t k, double& param) const {
  const size_t spacing = size_t(std::max(1, settings_.transport_checkpoint_spacing));
  const size_t first = k / spacing * spacing;
  param = sample_param(first);
  CameraFrame frame{glm::normalize(curve_->unit_tangent(param)), checkpoint_ups_[first / spacing]};
  for (size_t j = first + 1; j <= k; ++j) {
    const double next = sample_param(j);
    frame = rmf_step(*curve_, frame, param, next, settings_.parallel_tolerance);
    param = next;
  }
  return frame;
}

// One double-reflection step from sample k to s.
CameraFrame Orientation::rotation_minimizing_frame(double s, double param, size_t k) const {
  (void)s;
  double from_param = 0;
  const CameraFrame from = rotation_minimizing_sample(k, from_param);
  return rmf_step(*curve_, from, from_param, param, settings_.parallel_tolerance);
}

}  // namespace flythrough
