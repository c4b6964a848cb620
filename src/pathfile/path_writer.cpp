// Path format v1 writer (docs/path-format.md): a PathSpec as JSON text that parse_path reads back to
// an equal spec, laid out for people (short values on one line).
#include "pathfile/path_file.h"

#include "pathfile/detail/animation_json.h"
#include "pathfile/detail/arc_length_json.h"
#include "pathfile/detail/path_json.h"

#include <optional>
#include <string>

namespace flythrough {
namespace {

using pathfile::Json;
using pathfile::kContinuities;
using pathfile::kEaseKinds;
using pathfile::kOrientationModes;
using pathfile::kTangentRules;
using pathfile::kTimingModes;
using pathfile::kVelocityJoins;
using pathfile::name_of;

// write_path_json puts a value on one line when it fits in this many columns.
constexpr std::size_t kLineWidth = 80;

// ---- writing ----

Json vec_json(const dvec3& v) { return Json::array({v.x, v.y, v.z}); }

Json keys_json(const std::vector<ScalarKey>& keys) {
  Json array = Json::array();
  for (const ScalarKey& key : keys) array.push_back(Json::array({key.t, key.value}));
  return array;
}

Json point_json(const KnotSpec& knot) {
  if (!knot.in && !knot.out) return vec_json(knot.p);
  Json object = Json::object();
  object["p"] = vec_json(knot.p);
  if (knot.in && knot.out && *knot.in == *knot.out) {
    object["tangent"] = vec_json(*knot.in);
  } else {
    if (knot.in) object["in"] = vec_json(*knot.in);
    if (knot.out) object["out"] = vec_json(*knot.out);
  }
  return object;
}

Json document_json(const PathSpec& spec) {
  Json doc = Json::object();
  doc["version"] = 1;
  doc["duration"] = spec.duration;
  doc["fps"] = spec.fps;
  if (spec.fov_keys.empty()) {
    doc["fov"] = spec.fov;
  } else {
    Json fov = Json::object();
    fov["keys"] = keys_json(spec.fov_keys);
    doc["fov"] = std::move(fov);
  }

  Json curve = Json::object();
  curve["type"] = name_of(kTangentRules, spec.curve.type);
  // Omitted when c1 (the default), so today's files are written as before.
  if (spec.curve.continuity != Continuity::C1) curve["continuity"] = name_of(kContinuities, spec.curve.continuity);
  curve["closed"] = spec.curve.closed;
  Json points = Json::array();
  for (const KnotSpec& knot : spec.curve.points) points.push_back(point_json(knot));
  curve["points"] = std::move(points);
  doc["curve"] = std::move(curve);

  Json timing = Json::object();
  timing["mode"] = name_of(kTimingModes, spec.timing.mode);
  if (spec.timing.mode == TimingMode::KnotTimes) {
    timing["times"] = spec.timing.times;
  } else {
    const EaseSpec& ease = spec.timing.ease;
    timing["ease"] = name_of(kEaseKinds, ease.kind);
    if (ease.kind == EaseKind::SineLineSine) {
      timing["k1"] = ease.k1;
      timing["k2"] = ease.k2;
    } else if (ease.kind == EaseKind::Parabolic) {
      timing["t1"] = ease.t1;
      timing["t2"] = ease.t2;
    } else if (ease.kind == EaseKind::Velocity) {
      timing["velocity"] = keys_json(ease.velocity);
      if (ease.join != VelocityJoin::C1) timing["join"] = name_of(kVelocityJoins, ease.join);
    }
  }
  doc["timing"] = std::move(timing);

  const OrientationSpec& o = spec.orientation;
  Json orientation = Json::object();
  orientation["mode"] = name_of(kOrientationModes, o.mode);
  if (o.mode == OrientationMode::LookAhead && o.distance) orientation["distance"] = *o.distance;
  if (o.mode == OrientationMode::CenterOfInterest) orientation["center"] = vec_json(o.center);
  orientation["up"] = vec_json(o.up);
  if (!o.roll.empty()) orientation["roll"] = keys_json(o.roll);
  if (o.mode == OrientationMode::Keyed) {
    Json rotations = Json::array();
    for (const dquat& q : o.rotations) rotations.push_back(Json::array({q.x, q.y, q.z, q.w}));
    orientation["rotations"] = std::move(rotations);
  }
  doc["orientation"] = std::move(orientation);
  if (std::optional<Json> arc_length = pathfile::arc_length_json(spec.arc_length)) doc["arc_length"] = *arc_length;
  if (spec.animation) doc["animation"] = pathfile::animation_json(*spec.animation);
  if (!spec.environment.empty()) doc["environment"] = spec.environment;
  return doc;
}

// One line, with ", " and ": " separators; scalars use nlohmann's shortest round-trip numbers.
void write_inline(const Json& value, std::string& out) {
  if (value.is_array()) {
    out += '[';
    for (std::size_t i = 0; i < value.size(); ++i) {
      if (i) out += ", ";
      write_inline(value[i], out);
    }
    out += ']';
  } else if (value.is_object()) {
    out += '{';
    bool first = true;
    for (const auto& [key, member_value] : value.items()) {
      if (!first) out += ", ";
      first = false;
      out += Json(key).dump() + ": ";
      write_inline(member_value, out);
    }
    out += '}';
  } else {
    out += value.dump();
  }
}

// A container goes on one line if it fits from `column`, else one element per line.
void write_block(const Json& value, std::size_t indent, std::size_t column, std::string& out) {
  std::string flat;
  write_inline(value, flat);
  const bool root = indent == 0;
  if (!value.is_structured() || value.empty() || (!root && column + flat.size() + 1 <= kLineWidth)) {
    out += flat;
    return;
  }
  const std::string pad(indent + 2, ' ');
  out += value.is_array() ? "[\n" : "{\n";
  std::size_t i = 0;
  for (const auto& [key, member_value] : value.items()) {
    out += pad;
    std::size_t at = pad.size();
    if (value.is_object()) {
      const std::string label = Json(key).dump() + ": ";
      out += label;
      at += label.size();
    }
    write_block(member_value, indent + 2, at, out);
    out += ++i < value.size() ? ",\n" : "\n";
  }
  out += std::string(indent, ' ') + (value.is_array() ? "]" : "}");
}

}  // namespace

std::string write_path_json(const PathSpec& spec) {
  std::string out;
  write_block(document_json(spec), 0, 0, out);
  out += '\n';
  return out;
}

}  // namespace flythrough
