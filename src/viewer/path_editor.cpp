#include "viewer/path_editor.h"

#include "pathfile/path_file.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <variant>

namespace flythrough {

namespace {

// An edit not done: the message says why.
tl::unexpected<Error> refused(std::string why) { return fail("", "", std::move(why)); }

std::string knot_label(int knot) { return "knot " + std::to_string(knot); }

// The CameraPath of a spec known to build (the constructor's precondition, an undo snapshot): a
// failure is a bug in the caller, not bad input, so it ends the command as an internal error.
CameraPath build_known_good(const PathSpec& spec, const MotionSettings& motion) {
  Result<CameraPath> path = CameraPath::build(spec, motion);
  if (!path) throw std::logic_error(path.error().what);
  return std::move(*path);
}

// Unit vectors a and b point the same way within `tolerance` (sin of the angle); zero counts as any.
bool same_direction(const dvec3& a, const dvec3& b, double tolerance) {
  const double la = glm::length(a), lb = glm::length(b);
  if (la == 0 || lb == 0) return true;
  return glm::dot(a, b) > 0 && glm::length(glm::cross(a, b)) <= tolerance * la * lb;
}

std::string format_point(const dvec3& p) {
  char text[96];
  std::snprintf(text, sizeof text, "(%.3g, %.3g, %.3g)", p.x, p.y, p.z);
  return text;
}

}  // namespace

const char* ease_name(EaseKind kind) {
  switch (kind) {
    case EaseKind::Linear: return "linear";
    case EaseKind::Sine: return "sine";
    case EaseKind::SineLineSine: return "sine-line-sine";
    case EaseKind::Parabolic: return "parabolic";
    case EaseKind::Velocity: return "velocity";
    case EaseKind::MinimumJerk: return "minimum-jerk";
  }
  return "?";
}

// A keyed path's knots are imported camera keys, each with its rotation: a new knot would have none.
constexpr const char* kKeyedInsert =
    "insert refused: the knots of a keyed path carry the imported camera's rotations; "
    "change the orientation mode first";

const char* orientation_name(OrientationMode mode) {
  switch (mode) {
    case OrientationMode::Follow: return "follow";
    case OrientationMode::Frenet: return "frenet";
    case OrientationMode::RotationMinimizing: return "rotation-minimizing";
    case OrientationMode::LookAhead: return "look-ahead";
    case OrientationMode::CenterOfInterest: return "center-of-interest";
    case OrientationMode::Keyed: return "keyed";
  }
  return "?";
}

double nearest_param(const MotionCurve& curve, const dvec3& position, int samples_per_segment) {
  const int per = std::max(2, samples_per_segment);
  const int total = per * curve.segment_count();
  auto distance2 = [&](double param) {
    const dvec3 d = curve.position(param) - position;
    return glm::dot(d, d);
  };
  double best = 0, best_d = distance2(0);
  for (int k = 1; k <= total; ++k) {
    const double param = curve.param_end() * k / total;
    const double d = distance2(param);
    if (d < best_d) best = param, best_d = d;
  }
  // Golden-section search on the bracket around the best sample (unimodal there for any sane curve).
  const double step = curve.param_end() / total;
  double a = std::max(0.0, best - step), b = std::min(curve.param_end(), best + step);
  const double ratio = (std::sqrt(5.0) - 1) / 2;
  double c = b - ratio * (b - a), d = a + ratio * (b - a);
  double fc = distance2(c), fd = distance2(d);
  for (int i = 0; i < 200 && b - a > 1e-12; ++i) {
    if (fc < fd) {
      b = d, d = c, fd = fc;
      c = b - ratio * (b - a), fc = distance2(c);
    } else {
      a = c, c = d, fc = fd;
      d = a + ratio * (b - a), fd = distance2(d);
    }
  }
  const double refined = (a + b) / 2;
  return distance2(refined) <= best_d ? refined : best;
}

PathEditor::PathEditor(PathSpec spec, const PathEditorSettings& settings)
    : settings_(settings),
      spec_(std::move(spec)),
      path_(build_known_good(spec_, settings.motion)),
      broken_(spec_.curve.points.size(), false) {}

Status PathEditor::reset(PathSpec spec) {
  Result<CameraPath> path = CameraPath::build(spec, settings_.motion);
  if (!path) return fail(path.error());  // *this untouched
  spec_ = std::move(spec);
  path_ = std::move(*path);
  ++revision_;
  broken_.assign(spec_.curve.points.size(), false);
  if (selection_ && !valid_knot(*selection_)) selection_.reset();
  undo_.clear();
  redo_.clear();
  drag_start_.reset();
  modified_ = false;
  return {};
}

std::optional<int> PathEditor::segment_out_of(int knot) const {
  if (!valid_knot(knot)) return std::nullopt;
  if (spec_.curve.closed || knot < knot_count() - 1) return knot;
  return std::nullopt;
}

std::optional<int> PathEditor::segment_into(int knot) const {
  if (!valid_knot(knot)) return std::nullopt;
  if (knot > 0) return knot - 1;
  if (spec_.curve.closed) return knot_count() - 1;
  return std::nullopt;
}

bool PathEditor::has_tangent(int knot, TangentHandle handle) const {
  return (handle == TangentHandle::In ? segment_into(knot) : segment_out_of(knot)).has_value();
}

KnotTangents PathEditor::tangents(int knot) const {
  KnotTangents t;
  if (auto s = segment_into(knot)) t.in = path_.curve().segment(*s).m1;
  if (auto s = segment_out_of(knot)) t.out = path_.curve().segment(*s).m0;
  return t;
}

dvec3 PathEditor::handle_position(int knot, TangentHandle handle) const {
  const dvec3 p = spec_.curve.points.at(size_t(knot)).p;
  const KnotTangents t = tangents(knot);
  return handle == TangentHandle::Out ? p + t.out / 3.0 : p - t.in / 3.0;
}

bool PathEditor::is_broken(int knot) const {
  if (!has_tangent(knot, TangentHandle::In) || !has_tangent(knot, TangentHandle::Out)) return false;
  const KnotTangents t = tangents(knot);
  return broken_[size_t(knot)] || !same_direction(t.in, t.out, settings_.joined_tolerance);
}

void PathEditor::select(std::optional<int> knot) { selection_ = knot && valid_knot(*knot) ? knot : std::nullopt; }

void PathEditor::select_next() { selection_ = selection_ ? (*selection_ + 1) % knot_count() : 0; }

void PathEditor::select_previous() {
  selection_ = selection_ ? (*selection_ + knot_count() - 1) % knot_count() : knot_count() - 1;
}

EditResult PathEditor::commit(PathSpec candidate, std::vector<bool> broken, std::optional<int> selection,
                              std::string what) {
  // The file format is the judge of validity: what would not load again is not accepted.
  Result<ParsedPath> parsed = parse_path(write_path_json(candidate), "edit");
  if (!parsed) return refused(what + " refused: " + parsed.error().where + ": " + parsed.error().what);
  PathSpec spec = std::move(*parsed).spec;
  Result<CameraPath> path = CameraPath::build(spec, settings_.motion);
  if (!path) return refused(what + " refused: " + path.error().what);
  if (!drag_start_) {
    undo_.push_back(snapshot());
    if (undo_.size() > size_t(std::max(1, settings_.undo_limit))) undo_.erase(undo_.begin());
  }
  redo_.clear();
  spec_ = std::move(spec);
  path_ = std::move(*path);
  ++revision_;
  broken_ = std::move(broken);
  selection_ = selection;
  modified_ = true;
  if (drag_start_) drag_changed_ = true;
  return what;
}

void PathEditor::restore(Snapshot s) {
  path_ = build_known_good(s.spec, settings_.motion);  // a snapshot was valid when taken
  ++revision_;
  spec_ = std::move(s.spec);
  broken_ = std::move(s.broken);
  selection_ = s.selection;
  modified_ = true;
}

EditResult PathEditor::move_knot(int knot, const dvec3& position) {
  if (!valid_knot(knot)) return refused("no " + knot_label(knot));
  PathSpec candidate = spec_;
  candidate.curve.points[size_t(knot)].p = position;
  return commit(std::move(candidate), broken_, knot, "moved " + knot_label(knot) + " to " + format_point(position));
}

EditResult PathEditor::translate_knot(int knot, const dvec3& delta) {
  if (!valid_knot(knot)) return refused("no " + knot_label(knot));
  return move_knot(knot, spec_.curve.points[size_t(knot)].p + delta);
}

double PathEditor::time_at_param(double param) const {
  // param(t) is non-decreasing: bisect for the first time the camera reaches `param`.
  double lo = 0, hi = spec_.duration;
  for (int i = 0; i < 200 && hi - lo > 1e-12 * spec_.duration; ++i) {
    const double mid = (lo + hi) / 2;
    (path_.at(mid).param < param ? lo : hi) = mid;
  }
  return (lo + hi) / 2;
}

EditResult PathEditor::insert_at_param(double param) {
  const MotionCurve& curve = path_.curve();
  if (!(param >= 0 && param <= curve.param_end())) return refused("insert refused: curve parameter out of range");
  const SegmentPoint at = curve.locate(param);
  const double u = at.u;
  const int n = knot_count();
  const int i = at.index, j = (at.index + 1) % n;
  if (u < settings_.min_insert_u || u > 1 - settings_.min_insert_u)
    return refused("insert refused: u = " + std::to_string(param) + " is on " + knot_label(u < 0.5 ? i : j));
  // The restriction of a cubic to [0, u] and [u, 1] is two cubics: the Hermite split is exact.
  const HermiteSegment& seg = curve.segment(i);
  const KnotTangents ti = tangents(i), tj = tangents(j);
  const dvec3 d = seg.derivative(u);
  PathSpec candidate = spec_;
  auto& points = candidate.curve.points;
  // A C2 spline is re-solved through the new knot (its shape moves a little): pinning tangents here
  // would split it at three knots (docs/viewer.md).
  const bool c2 = spec_.curve.continuity == Continuity::C2;
  if (!c2) {
    points[size_t(i)].out = u * seg.m0;
    if (has_tangent(i, TangentHandle::In)) points[size_t(i)].in = ti.in;
    points[size_t(j)].in = (1 - u) * seg.m1;
    if (has_tangent(j, TangentHandle::Out)) points[size_t(j)].out = tj.out;
  }
  if (spec_.orientation.mode == OrientationMode::Keyed) return refused(kKeyedInsert);
  KnotSpec knot = c2 ? KnotSpec{seg.position(u), {}, {}} : KnotSpec{seg.position(u), u * d, (1 - u) * d};
  const int index = i + 1;
  points.insert(points.begin() + index, knot);
  if (candidate.timing.mode == TimingMode::KnotTimes) {
    auto& times = candidate.timing.times;
    times.insert(times.begin() + index, time_at_param(param));
  }
  std::vector<bool> broken = broken_;
  broken.insert(broken.begin() + index, false);
  return commit(std::move(candidate), std::move(broken), index,
                "inserted " + knot_label(index) + " on the curve at u = " + std::to_string(param));
}

EditResult PathEditor::insert_at_point(const dvec3& position) {
  const MotionCurve& curve = path_.curve();
  const double param = nearest_param(curve, position, settings_.nearest_samples);
  const int n = knot_count();
  int index = curve.locate(param).index + 1;
  if (!spec_.curve.closed) {
    const double edge = settings_.min_insert_u;
    if (param <= edge && glm::dot(position - curve.position(0), curve.derivative(0)) < 0) index = 0;
    if (param >= curve.param_end() - edge &&
        glm::dot(position - curve.position(curve.param_end()), curve.derivative(curve.param_end())) > 0)
      index = n;
  }
  if (spec_.orientation.mode == OrientationMode::Keyed) return refused(kKeyedInsert);
  PathSpec candidate = spec_;
  candidate.curve.points.insert(candidate.curve.points.begin() + index, KnotSpec{position, {}, {}});
  if (candidate.timing.mode == TimingMode::KnotTimes) {
    if (index == 0 || index == n)
      return refused(
          "insert refused: knot-times paths take new knots only between two knots "
          "(the first time is 0, the last the duration)");
    auto& times = candidate.timing.times;
    const double t = time_at_param(param);
    if (!(t > times[size_t(index - 1)] && t < times[size_t(index)]))
      return refused("insert refused: no time between the knots' times for the new knot");
    times.insert(times.begin() + index, t);
  }
  std::vector<bool> broken = broken_;
  broken.insert(broken.begin() + index, false);
  return commit(std::move(candidate), std::move(broken), index,
                "inserted " + knot_label(index) + " at " + format_point(position));
}

EditResult PathEditor::delete_knot(int knot) {
  if (!valid_knot(knot)) return refused("no " + knot_label(knot));
  const int least = spec_.curve.closed ? 3 : 2;
  if (knot_count() <= least)
    return refused("delete refused: a" + std::string(spec_.curve.closed ? " closed" : "n open") +
                   " curve needs at least " + std::to_string(least) + " knots");
  PathSpec candidate = spec_;
  candidate.curve.points.erase(candidate.curve.points.begin() + knot);
  auto& rotations = candidate.orientation.rotations;  // keyed: each knot's own rotation goes with it
  if (candidate.orientation.mode == OrientationMode::Keyed) rotations.erase(rotations.begin() + knot);
  if (candidate.timing.mode == TimingMode::KnotTimes) {
    auto& times = candidate.timing.times;
    const bool last_of_open = !spec_.curve.closed && knot == knot_count() - 1;
    times.erase(times.begin() + knot);
    if (knot == 0) times.front() = 0;                     // the camera starts at the new first knot
    if (last_of_open) times.back() = candidate.duration;  // and ends at the new last one
  }
  std::vector<bool> broken = broken_;
  broken.erase(broken.begin() + knot);
  const int remaining = knot_count() - 1;
  return commit(std::move(candidate), std::move(broken), std::min(knot, remaining - 1), "deleted " + knot_label(knot));
}

EditResult PathEditor::set_tangent(int knot, TangentHandle handle, const dvec3& tangent) {
  if (!valid_knot(knot)) return refused("no " + knot_label(knot));
  const bool in = handle == TangentHandle::In;
  if (!has_tangent(knot, handle))
    return refused(knot_label(knot) + " ends the open curve: it has no " + (in ? "incoming" : "outgoing") + " tangent");
  PathSpec candidate = spec_;
  KnotSpec& k = candidate.curve.points[size_t(knot)];
  (in ? k.in : k.out) = tangent;
  const TangentHandle other = in ? TangentHandle::Out : TangentHandle::In;
  if (has_tangent(knot, other) && !is_broken(knot)) {
    // Joined: the other side turns along, keeping its own length (and so its segment's pacing).
    const KnotTangents t = tangents(knot);
    const double other_length = glm::length(in ? t.out : t.in);
    const double length = glm::length(tangent);
    const dvec3 turned = length > 0 ? tangent * (other_length / length) : dvec3(0);
    (in ? k.out : k.in) = turned;
  }
  return commit(std::move(candidate), broken_, knot,
                std::string("set the ") + (in ? "incoming" : "outgoing") + " tangent of " + knot_label(knot));
}

EditResult PathEditor::set_handle_position(int knot, TangentHandle handle, const dvec3& position) {
  if (!valid_knot(knot)) return refused("no " + knot_label(knot));
  const dvec3 p = spec_.curve.points[size_t(knot)].p;
  return set_tangent(knot, handle, handle == TangentHandle::Out ? 3.0 * (position - p) : 3.0 * (p - position));
}

EditResult PathEditor::toggle_broken(int knot) {
  if (!valid_knot(knot)) return refused("no " + knot_label(knot));
  if (!has_tangent(knot, TangentHandle::In) || !has_tangent(knot, TangentHandle::Out))
    return refused(knot_label(knot) + " ends the open curve: it has one tangent, nothing to break");
  const KnotTangents t = tangents(knot);
  PathSpec candidate = spec_;
  KnotSpec& k = candidate.curve.points[size_t(knot)];
  std::vector<bool> broken = broken_;
  if (is_broken(knot)) {
    const double li = glm::length(t.in), lo = glm::length(t.out);
    dvec3 direction = (li > 0 ? t.in / li : dvec3(0)) + (lo > 0 ? t.out / lo : dvec3(0));
    if (glm::length(direction) < 1e-12) direction = lo > 0 ? t.out / lo : t.in / std::max(li, 1e-300);
    direction = glm::normalize(direction);
    k.in = direction * li;
    k.out = direction * lo;
    broken[size_t(knot)] = false;
    return commit(std::move(candidate), std::move(broken), knot, "joined the tangents of " + knot_label(knot));
  }
  k.in = t.in;  // explicit, so later drags of one handle leave the other where it is
  k.out = t.out;
  broken[size_t(knot)] = true;
  return commit(std::move(candidate), std::move(broken), knot, "broke the tangents of " + knot_label(knot));
}

EditResult PathEditor::reset_tangents(int knot) {
  if (!valid_knot(knot)) return refused("no " + knot_label(knot));
  PathSpec candidate = spec_;
  candidate.curve.points[size_t(knot)].in.reset();
  candidate.curve.points[size_t(knot)].out.reset();
  std::vector<bool> broken = broken_;
  broken[size_t(knot)] = false;
  return commit(std::move(candidate), std::move(broken), knot, "reset the tangents of " + knot_label(knot));
}

EditResult PathEditor::cycle_ease() {
  if (spec_.timing.mode == TimingMode::KnotTimes)
    return refused(
        "ease refused: this path times its knots (timing mode knot-times); ease applies to arc-length timing");
  PathSpec candidate = spec_;
  EaseKind& kind = candidate.timing.ease.kind;
  switch (kind) {
    case EaseKind::Linear: kind = EaseKind::Sine; break;
    case EaseKind::Sine: kind = EaseKind::SineLineSine; break;
    case EaseKind::SineLineSine: kind = EaseKind::Parabolic; break;
    case EaseKind::Parabolic: kind = EaseKind::MinimumJerk; break;
    case EaseKind::MinimumJerk:
      kind = candidate.timing.ease.velocity.empty() ? EaseKind::Linear : EaseKind::Velocity;
      break;
    case EaseKind::Velocity: kind = EaseKind::Linear; break;
  }
  return commit(std::move(candidate), broken_, selection_, std::string("ease ") + ease_name(kind));
}

EditResult PathEditor::cycle_orientation(const dvec3& scene_center) {
  PathSpec candidate = spec_;
  OrientationMode& mode = candidate.orientation.mode;
  switch (mode) {
    case OrientationMode::Follow: mode = OrientationMode::Frenet; break;
    case OrientationMode::Frenet: mode = OrientationMode::RotationMinimizing; break;
    case OrientationMode::RotationMinimizing: mode = OrientationMode::LookAhead; break;
    case OrientationMode::LookAhead:
      mode = OrientationMode::CenterOfInterest;
      if (candidate.orientation.center == dvec3(0)) candidate.orientation.center = scene_center;
      break;
    case OrientationMode::CenterOfInterest:
    case OrientationMode::Keyed: mode = OrientationMode::Follow; break;  // keyed rotations are not made up
  }
  return commit(std::move(candidate), broken_, selection_, std::string("orientation ") + orientation_name(mode));
}

void PathEditor::begin_drag() {
  if (drag_start_) return;
  drag_start_ = snapshot();
  drag_changed_ = false;
}

void PathEditor::end_drag() {
  if (!drag_start_) return;
  if (drag_changed_) {
    undo_.push_back(std::move(*drag_start_));
    if (undo_.size() > size_t(std::max(1, settings_.undo_limit))) undo_.erase(undo_.begin());
  }
  drag_start_.reset();
  drag_changed_ = false;
}

EditResult PathEditor::undo() {
  end_drag();
  if (undo_.empty()) return refused("nothing to undo");
  redo_.push_back(snapshot());
  restore(std::move(undo_.back()));
  undo_.pop_back();
  return "undone (" + std::to_string(undo_.size()) + " more)";
}

EditResult PathEditor::redo() {
  end_drag();
  if (redo_.empty()) return refused("nothing to redo");
  undo_.push_back(snapshot());
  restore(std::move(redo_.back()));
  redo_.pop_back();
  return "redone (" + std::to_string(redo_.size()) + " more)";
}

}  // namespace flythrough
