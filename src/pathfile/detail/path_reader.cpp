#include "pathfile/detail/path_reader.h"

#include "base/error.h"
#include "pathfile/detail/animation_json.h"
#include "pathfile/detail/arc_length_json.h"
#include "pathfile/json_reads.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <optional>
#include <utility>

namespace flythrough::pathfile {
namespace {

// Bound on coordinates and the look-ahead distance: keeps differences and their squares finite
// (3 * (2e100)^2 < 1.8e308).
constexpr double kMaxCoordinate = 1e100;
// Consecutive points closer than this times the bounding-box diagonal count as duplicates.
constexpr double kDuplicateRelTolerance = 1e-12;
// The last knot time may differ from duration by this times duration (decimal round-off in files).
constexpr double kEndTimeRelTolerance = 1e-9;
// An up vector this close to unit length is kept as written, so writing and re-reading is exact.
constexpr double kUnitLengthTolerance = 1e-15;

// ---- typed reads: each checks the JSON type and fails with the value's pointer ----

// Typed reads shared with src/interop's importers (pathfile/json_reads.h).
using json_reads::boolean_at;
using json_reads::check_array;
using json_reads::check_object;
using json_reads::got;
using json_reads::number_at;
using json_reads::string_at;

const Json* member(const Json& object, const char* key) { return json_reads::find(object, key); }

void check_keys(const Json& object, const std::string& pointer, std::initializer_list<std::string_view> allowed) {
  for (const auto& [key, value] : object.items()) {
    if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
    std::string list;
    for (std::string_view name : allowed) list += (list.empty() ? "" : ", ") + std::string(name);
    fail(child(pointer, key), "unknown key " + flythrough::quoted(key) + " (allowed: " + list + ")");
  }
}

double positive_at(const Json& value, const std::string& pointer) {
  const double x = number_at(value, pointer);
  if (!(x > 0)) fail(pointer, "must be > 0, got " + number_text(x));
  return x;
}

template <class E, std::size_t N>
E enum_at(const Json& value, const std::string& pointer, const std::array<EnumName<E>, N>& table) {
  const std::string& text = string_at(value, pointer);
  std::string list;
  for (const auto& entry : table) {
    if (entry.name == text) return entry.value;
    list += (list.empty() ? "\"" : ", \"") + std::string(entry.name) + "\"";
  }
  fail(pointer, "unknown value " + flythrough::quoted(text) + " (allowed: " + list + ")");
}

dvec3 coordinates_at(const Json& value, const std::string& pointer) {
  check_array(value, pointer, "3 numbers [x, y, z]");
  if (value.size() != 3) {
    fail(pointer, "expected 3 numbers [x, y, z], got " + std::to_string(value.size()) + " elements");
  }
  dvec3 result;
  for (std::size_t i = 0; i < 3; ++i) {
    const std::string at = child(pointer, i);
    const double x = number_at(value[i], at);
    if (std::abs(x) > kMaxCoordinate) fail(at, "out of range (|x| <= 1e100), got " + number_text(x));
    result[static_cast<glm::length_t>(i)] = x;
  }
  return result;
}

// [[time, value], ...] with times strictly increasing; `pair` names the elements in messages.
std::vector<ScalarKey> keys_at(const Json& value, const std::string& pointer, std::string_view pair) {
  check_array(value, pointer, std::string(pair) + " pairs");
  std::vector<ScalarKey> keys;
  keys.reserve(value.size());
  for (std::size_t i = 0; i < value.size(); ++i) {
    const std::string at = child(pointer, i);
    const Json& element = value[i];
    if (!element.is_array() || element.size() != 2) {
      fail(at, "expected a pair " + std::string(pair) + ", got " +
                   (element.is_array() ? "an array of " + std::to_string(element.size()) + " elements"
                                       : std::string(element.type_name())));
    }
    keys.push_back({number_at(element[0], child(at, 0)), number_at(element[1], child(at, 1))});
  }
  return keys;
}

void check_increasing(const std::vector<ScalarKey>& keys, const std::string& pointer, std::string_view what) {
  for (std::size_t i = 1; i < keys.size(); ++i) {
    if (!(keys[i].t > keys[i - 1].t)) {
      fail(child(child(pointer, i), 0), std::string(what) + " must be strictly increasing: got " +
                                            number_text(keys[i].t) + " after " + number_text(keys[i - 1].t));
    }
  }
}

// Normalizes without overflow or underflow by first scaling by the largest component.
dvec3 unit_up_at(const Json& value, const std::string& pointer) {
  const dvec3 up = coordinates_at(value, pointer);
  const double largest = std::max({std::abs(up.x), std::abs(up.y), std::abs(up.z)});
  if (largest == 0) fail(pointer, "must be non-zero (the world up direction)");
  if (std::abs(glm::length(up) - 1) <= kUnitLengthTolerance) return up;
  return glm::normalize(up / largest);
}

// ---- the document ----

class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  PathSpec read(const Json& doc) {
    if (!doc.is_object()) fail("", "expected a JSON object at the top level, " + got(doc));
    check_keys(doc, "",
               {"$schema", "version", "duration", "fps", "fov", "curve", "timing", "orientation", "arc_length",
                "animation", "environment"});
    if (const Json* schema = member(doc, "$schema")) string_at(*schema, "/$schema");
    if (const Json* version = member(doc, "version")) {
      const double v = number_at(*version, "/version");
      if (v != 1) fail("/version", "unsupported version " + number_text(v) + " (this reader supports 1)");
    }
    PathSpec spec;
    const Json* duration = member(doc, "duration");
    if (!duration) fail("/duration", "missing required key (the path's length in seconds, > 0)");
    spec.duration = positive_at(*duration, "/duration");
    if (const Json* fps = member(doc, "fps")) {
      spec.fps = positive_at(*fps, "/fps");
      if (!fps_in_range(spec.fps)) fail("/fps", std::string(kFpsRangeRule) + ", got " + number_text(spec.fps));
    }
    if (const Json* fov = member(doc, "fov")) read_fov(*fov, spec);
    const Json* curve = member(doc, "curve");
    if (!curve) fail("/curve", "missing required key (an object with the curve's \"points\")");
    spec.curve = read_curve(*curve);
    if (const Json* timing = member(doc, "timing")) spec.timing = read_timing(*timing, spec);
    if (const Json* orientation = member(doc, "orientation")) {
      spec.orientation = read_orientation(*orientation, spec.curve.points.size());
    }
    if (const Json* arc_length = member(doc, "arc_length")) {
      spec.arc_length = read_arc_length(*arc_length, "/arc_length");
    }
    if (const Json* animation = member(doc, "animation")) spec.animation = read_animation(*animation, "/animation");
    if (const Json* environment = member(doc, "environment")) {
      spec.environment = string_at(*environment, "/environment");
      if (spec.environment.empty())
        fail("/environment", "expected FILE.hdr, FILE.exr (relative to this file), \"studio\" or \"none\", got \"\"");
    }
    return spec;
  }

  std::vector<Warning> take_warnings() { return std::move(warnings_); }

 private:
  void warn_unused(const std::string& pointer, std::string_view by) {
    warnings_.push_back(Warning{file_, pointer, "not used by " + std::string(by) + " (ignored)"});
  }

  // The ease parameters that `kind` does not read, in this order: k1, k2, t1, t2, velocity, join.
  void warn_unused_by_ease(const Json& value, EaseKind kind) {
    const std::string by = "ease \"" + std::string(name_of(kEaseKinds, kind)) + "\"";
    const std::pair<const char*, EaseKind> owners[] = {{"k1", EaseKind::SineLineSine},   {"k2", EaseKind::SineLineSine},
                                                       {"t1", EaseKind::Parabolic},      {"t2", EaseKind::Parabolic},
                                                       {"velocity", EaseKind::Velocity}, {"join", EaseKind::Velocity}};
    for (const auto& [key, owner] : owners) {
      if (kind != owner && member(value, key)) warn_unused(child("/timing", key), by);
    }
  }

  static void read_fov(const Json& value, PathSpec& spec) {
    const std::string pointer = "/fov";
    auto check_degrees = [](double degrees, const std::string& at) {
      if (!(degrees > 0 && degrees < 180)) fail(at, "must be in (0, 180) degrees, got " + number_text(degrees));
    };
    if (value.is_number()) {
      spec.fov = number_at(value, pointer);
      check_degrees(spec.fov, pointer);
      return;
    }
    if (!value.is_object()) {
      fail(pointer, "expected a number of degrees or {\"keys\": [[time_s, degrees], ...]}, " + got(value));
    }
    check_keys(value, pointer, {"keys"});
    const Json* keys = member(value, "keys");
    if (!keys) fail("/fov/keys", "missing required key (an array of [time_s, degrees] pairs)");
    spec.fov_keys = keys_at(*keys, "/fov/keys", "[time_s, degrees]");
    if (spec.fov_keys.empty()) fail("/fov/keys", "needs at least 1 key [time_s, degrees]");
    check_increasing(spec.fov_keys, "/fov/keys", "key times");
    for (std::size_t i = 0; i < spec.fov_keys.size(); ++i) {
      check_degrees(spec.fov_keys[i].value, child(child("/fov/keys", i), 1));
    }
  }

  static KnotSpec read_point(const Json& value, const std::string& pointer) {
    KnotSpec knot;
    if (value.is_array()) {
      knot.p = coordinates_at(value, pointer);
      return knot;
    }
    if (!value.is_object()) {
      fail(pointer, "expected a point [x, y, z] or {\"p\": [x, y, z], ...}, " + got(value));
    }
    check_keys(value, pointer, {"p", "tangent", "in", "out"});
    const Json* p = member(value, "p");
    if (!p) fail(child(pointer, "p"), "missing required key (the point's position [x, y, z])");
    knot.p = coordinates_at(*p, child(pointer, "p"));
    const Json* tangent = member(value, "tangent");
    const Json* in = member(value, "in");
    const Json* out = member(value, "out");
    if (tangent && (in || out)) {
      fail(child(pointer, "tangent"),
           "\"tangent\" sets both \"in\" and \"out\"; give either \"tangent\" or \"in\"/\"out\", not both");
    }
    if (tangent) knot.in = knot.out = coordinates_at(*tangent, child(pointer, "tangent"));
    if (in) knot.in = coordinates_at(*in, child(pointer, "in"));
    if (out) knot.out = coordinates_at(*out, child(pointer, "out"));
    return knot;
  }

  static CurveSpec read_curve(const Json& value) {
    const std::string pointer = "/curve";
    check_object(value, pointer);
    check_keys(value, pointer, {"type", "continuity", "closed", "points"});
    CurveSpec curve;
    if (const Json* type = member(value, "type")) curve.type = enum_at(*type, "/curve/type", kTangentRules);
    if (const Json* c = member(value, "continuity")) curve.continuity = enum_at(*c, "/curve/continuity", kContinuities);
    if (const Json* closed = member(value, "closed")) curve.closed = boolean_at(*closed, "/curve/closed");
    const Json* points = member(value, "points");
    const std::string at = "/curve/points";
    if (!points) fail(at, "missing required key (an array of points)");
    check_array(*points, at, "points");
    curve.points.reserve(points->size());
    for (std::size_t i = 0; i < points->size(); ++i) curve.points.push_back(read_point((*points)[i], child(at, i)));

    const std::size_t n = curve.points.size();
    const std::size_t needed = curve.closed ? 3 : 2;
    if (n < needed) {
      fail(at, std::string(curve.closed ? "a closed" : "an open") + " curve needs at least " + std::to_string(needed) +
                   " points, got " + std::to_string(n));
    }
    dvec3 lo = curve.points[0].p;
    dvec3 hi = lo;
    for (const KnotSpec& knot : curve.points) {
      lo = glm::min(lo, knot.p);
      hi = glm::max(hi, knot.p);
    }
    const double diagonal = glm::length(hi - lo);
    if (diagonal == 0) fail(at, "zero-length curve: all points are equal");
    const double tolerance = kDuplicateRelTolerance * diagonal;
    for (std::size_t i = 0; i + 1 < n; ++i) {
      if (glm::length(curve.points[i + 1].p - curve.points[i].p) <= tolerance) {
        fail(child(at, i + 1), "duplicates point " + std::to_string(i) + " (consecutive points must differ)");
      }
    }
    if (curve.closed && glm::length(curve.points[0].p - curve.points[n - 1].p) <= tolerance) {
      fail(child(at, n - 1),
           "duplicates point 0 (a closed curve returns to its first point by itself; "
           "leave out the repeated last point)");
    }
    return curve;
  }

  TimingSpec read_timing(const Json& value, const PathSpec& spec) {
    const std::string pointer = "/timing";
    check_object(value, pointer);
    check_keys(value, pointer, {"mode", "ease", "k1", "k2", "t1", "t2", "velocity", "join", "times"});
    TimingSpec timing;
    if (const Json* mode = member(value, "mode")) timing.mode = enum_at(*mode, "/timing/mode", kTimingModes);
    // Types are checked even for keys the mode ignores, so a typo in an unused value still shows.
    EaseSpec ease;
    if (const Json* kind = member(value, "ease")) ease.kind = enum_at(*kind, "/timing/ease", kEaseKinds);
    std::optional<double> k1, k2, t1, t2;
    if (const Json* v = member(value, "k1")) k1 = number_at(*v, "/timing/k1");
    if (const Json* v = member(value, "k2")) k2 = number_at(*v, "/timing/k2");
    if (const Json* v = member(value, "t1")) t1 = number_at(*v, "/timing/t1");
    if (const Json* v = member(value, "t2")) t2 = number_at(*v, "/timing/t2");
    std::optional<std::vector<ScalarKey>> velocity;
    if (const Json* v = member(value, "velocity")) velocity = keys_at(*v, "/timing/velocity", "[t, v]");
    const Json* join = member(value, "join");
    if (join) ease.join = enum_at(*join, "/timing/join", kVelocityJoins);
    std::optional<std::vector<double>> times;
    if (const Json* v = member(value, "times")) {
      check_array(*v, "/timing/times", "numbers (seconds)");
      times.emplace();
      for (std::size_t i = 0; i < v->size(); ++i) times->push_back(number_at((*v)[i], child("/timing/times", i)));
    }

    if (timing.mode == TimingMode::KnotTimes) {
      for (const char* key : {"ease", "k1", "k2", "t1", "t2", "velocity", "join"}) {
        if (member(value, key)) warn_unused(child(pointer, key), "mode \"knot-times\"");
      }
      if (!times) {
        fail("/timing/times", "missing required key (mode \"knot-times\" needs one time per point)");
      }
      timing.times = read_knot_times(*times, spec);
      return timing;
    }

    if (times) warn_unused("/timing/times", "mode \"arc-length\"");
    warn_unused_by_ease(value, ease.kind);
    const bool uses_k = ease.kind == EaseKind::SineLineSine;
    const bool uses_t = ease.kind == EaseKind::Parabolic;
    const bool uses_velocity = ease.kind == EaseKind::Velocity;

    auto check_unit = [](std::optional<double> x, const char* at) {
      if (x && !(*x > 0 && *x < 1)) fail(at, "must be in (0, 1), got " + number_text(*x));
    };
    if (uses_k) {
      check_unit(k1, "/timing/k1");
      check_unit(k2, "/timing/k2");
      ease.k1 = k1.value_or(ease.k1);
      ease.k2 = k2.value_or(ease.k2);
      if (!(ease.k1 < ease.k2)) {
        if (k2) {
          fail("/timing/k2", "must be > k1 (" + number_text(ease.k1) + "), got " + number_text(ease.k2));
        }
        fail("/timing/k1", "must be < k2 (" + number_text(ease.k2) + ", the default), got " + number_text(ease.k1));
      }
    }
    if (uses_t) {
      check_unit(t1, "/timing/t1");
      check_unit(t2, "/timing/t2");
      ease.t1 = t1.value_or(ease.t1);
      ease.t2 = t2.value_or(ease.t2);
      if (!(ease.t1 <= ease.t2)) {
        if (t2) {
          fail("/timing/t2", "must be >= t1 (" + number_text(ease.t1) + "), got " + number_text(ease.t2));
        }
        fail("/timing/t1", "must be <= t2 (" + number_text(ease.t2) + ", the default), got " + number_text(ease.t1));
      }
    }
    if (uses_velocity) {
      if (!velocity) fail("/timing/velocity", "missing required key (ease \"velocity\" needs [t, v] samples)");
      ease.velocity = read_velocity(*velocity);
    }
    timing.ease = std::move(ease);
    return timing;
  }

  static std::vector<ScalarKey> read_velocity(std::vector<ScalarKey> samples) {
    const std::string at = "/timing/velocity";
    if (samples.size() < 2) {
      fail(at, "needs at least 2 samples [t, v], got " + std::to_string(samples.size()));
    }
    if (samples.front().t != 0) {
      fail(child(child(at, 0), 0), "the first sample's t must be exactly 0, got " + number_text(samples.front().t));
    }
    check_increasing(samples, at, "t");
    if (samples.back().t != 1) {
      fail(child(child(at, samples.size() - 1), 0),
           "the last sample's t must be exactly 1, got " + number_text(samples.back().t));
    }
    bool any_positive = false;
    for (std::size_t i = 0; i < samples.size(); ++i) {
      if (samples[i].value < 0) {
        fail(child(child(at, i), 1), "must be >= 0, got " + number_text(samples[i].value));
      }
      any_positive = any_positive || samples[i].value > 0;
    }
    if (!any_positive) fail(at, "all velocities are 0; at least one must be > 0");
    return samples;
  }

  static std::vector<double> read_knot_times(std::vector<double> times, const PathSpec& spec) {
    const std::string at = "/timing/times";
    const std::size_t expected = spec.curve.points.size() + (spec.curve.closed ? 1 : 0);
    if (times.size() != expected) {
      fail(at, "expected " + std::to_string(expected) + " times (one per point" +
                   (spec.curve.closed ? ", plus one for the return to the first point of a closed curve" : "") +
                   "), got " + std::to_string(times.size()));
    }
    if (times.front() != 0) fail(child(at, 0), "the first time must be exactly 0, got " + number_text(times.front()));
    double& last = times.back();
    if (!(std::abs(last - spec.duration) <= kEndTimeRelTolerance * spec.duration)) {
      fail(child(at, times.size() - 1),
           "the last time must equal duration (" + number_text(spec.duration) + "), got " + number_text(last));
    }
    last = spec.duration;  // exact, so the path ends on its last frame time
    for (std::size_t i = 1; i < times.size(); ++i) {
      if (!(times[i] > times[i - 1])) {
        fail(child(at, i),
             "times must be strictly increasing: got " + number_text(times[i]) + " after " + number_text(times[i - 1]));
      }
    }
    return times;
  }

  // keyed: "rotations", one unit quaternion [x, y, z, w] per knot.
  static std::vector<dquat> rotations_at(const Json& value, std::size_t knots) {
    const std::string pointer = "/orientation/rotations";
    check_array(value, pointer, "quaternions [x, y, z, w], one per knot");
    if (value.size() != knots) {
      fail(pointer,
           "expected one rotation per knot (" + std::to_string(knots) + "), got " + std::to_string(value.size()));
    }
    std::vector<dquat> rotations;
    for (std::size_t i = 0; i < value.size(); ++i) {
      const std::string at = child(pointer, i);
      if (!value[i].is_array() || value[i].size() != 4)
        fail(at, "expected a quaternion [x, y, z, w], " + got(value[i]));
      double q[4];
      for (std::size_t c = 0; c < 4; ++c) q[c] = number_at(value[i][c], child(at, c));
      const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
      if (!(std::abs(norm - 1) <= 1e-6))
        fail(at, "must be a unit quaternion (length 1 to 1e-6), got length " + number_text(norm));
      rotations.push_back(dquat(q[3], q[0], q[1], q[2]));
    }
    return rotations;
  }

  OrientationSpec read_orientation(const Json& value, std::size_t knots) {
    const std::string pointer = "/orientation";
    check_object(value, pointer);
    check_keys(value, pointer, {"mode", "distance", "center", "up", "roll", "rotations"});
    OrientationSpec orientation;
    if (const Json* mode = member(value, "mode")) {
      orientation.mode = enum_at(*mode, "/orientation/mode", kOrientationModes);
    }
    const std::string by = "mode \"" + std::string(name_of(kOrientationModes, orientation.mode)) + "\"";
    if (const Json* distance = member(value, "distance")) {
      const double d = number_at(*distance, "/orientation/distance");
      if (orientation.mode == OrientationMode::LookAhead) {
        if (!(d > 0)) fail("/orientation/distance", "must be > 0 (arc length ahead), got " + number_text(d));
        if (d > kMaxCoordinate) fail("/orientation/distance", "out of range (<= 1e100), got " + number_text(d));
        orientation.distance = d;
      } else {
        warn_unused("/orientation/distance", by);
      }
    }
    const Json* center = member(value, "center");
    if (center) {
      const dvec3 c = coordinates_at(*center, "/orientation/center");
      if (orientation.mode == OrientationMode::CenterOfInterest) {
        orientation.center = c;
      } else {
        warn_unused("/orientation/center", by);
      }
    } else if (orientation.mode == OrientationMode::CenterOfInterest) {
      fail("/orientation/center",
           "missing required key (mode \"center-of-interest\" needs the point [x, y, z] to look at)");
    }
    if (const Json* up = member(value, "up")) orientation.up = unit_up_at(*up, "/orientation/up");
    if (const Json* roll = member(value, "roll")) {
      orientation.roll = keys_at(*roll, "/orientation/roll", "[time_s, degrees]");
      check_increasing(orientation.roll, "/orientation/roll", "key times");
    }
    const Json* rotations = member(value, "rotations");
    if (rotations && orientation.mode == OrientationMode::Keyed) {
      orientation.rotations = rotations_at(*rotations, knots);
    } else if (rotations) {
      warn_unused("/orientation/rotations", by);
    } else if (orientation.mode == OrientationMode::Keyed) {
      fail("/orientation/rotations", "missing required key (mode \"keyed\" needs a quaternion [x, y, z, w] per knot)");
    }
    return orientation;
  }

  std::string file_;
  std::vector<Warning> warnings_;
};

}  // namespace

PathSpec read_path_spec(const Json& doc, const std::string& file, std::vector<Warning>& warnings) {
  Reader reader(file);
  PathSpec spec = reader.read(doc);
  warnings = reader.take_warnings();
  return spec;
}

}  // namespace flythrough::pathfile
