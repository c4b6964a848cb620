#include "interop/camera_track.h"

#include "pathfile/path_file.h"

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>

#include <algorithm>
#include <cmath>

namespace flythrough {

dquat rotation_of(const CameraFrame& frame) {
  const glm::dmat3 m(frame.right(), frame.up, -frame.forward);  // columns
  dquat q = glm::normalize(glm::quat_cast(m));
  if (q.w < 0) q = -q;
  return q;
}

CameraFrame frame_of(const dquat& rotation) {
  const dquat q = glm::normalize(rotation);
  return {q * dvec3(0, 0, -1), q * dvec3(0, 1, 0)};
}

CameraTrack bake_track(const CameraPath& path, double fps) {
  CameraTrack track;
  track.fps = fps;
  track.closed = path.closed();
  track.duration = path.duration();
  for (const double t : frame_times(path.duration(), fps, path.closed())) {
    const CameraSample c = path.at(t);
    CameraKey key{t, c.position, rotation_of(c.frame), c.fov_deg};
    if (!track.keys.empty() && glm::dot(key.rotation, track.keys.back().rotation) < 0) key.rotation = -key.rotation;
    track.keys.push_back(key);
  }
  if (!track.closed) track.duration = track.keys.back().t;
  return track;
}

std::vector<double> knot_times(const CameraPath& path) {
  const PathSpec& spec = path.spec();
  if (spec.timing.mode == TimingMode::KnotTimes) return spec.timing.times;
  const int knots = path.curve().segment_count() + 1;
  std::vector<double> times(static_cast<size_t>(knots));
  for (int i = 0; i < knots; ++i) {
    const double target = path.arc_length().s_at(i);
    double lo = 0, hi = path.duration();
    // s_at_time is non-decreasing in t; 200 halvings reach below 1e-12 s for any finite duration.
    for (int step = 0; step < 200 && hi - lo > 1e-12 * std::max(1.0, path.duration()); ++step) {
      const double mid = 0.5 * (lo + hi);
      (path.s_at_time(mid) < target ? lo : hi) = mid;
    }
    times[size_t(i)] = i == 0 ? 0 : i == knots - 1 ? path.duration() : 0.5 * (lo + hi);
  }
  return times;
}

namespace {

// Consecutive keys closer than this times the keys' extent are one place: the path format's
// duplicate-point rule (pathfile) would refuse them.
constexpr double kSamePlace = 1e-9;

Status check_track(const CameraTrack& track, const std::string& file) {
  const size_t need = track.closed ? 3 : 2;
  if (track.keys.size() < need) {
    return fail(file, "",
                "the camera has " + std::to_string(track.keys.size()) + " key(s); a path needs at least " +
                    std::to_string(need) + " (an animated camera)");
  }
  dvec3 lo = track.keys[0].position, hi = lo;
  for (const CameraKey& key : track.keys) {
    lo = glm::min(lo, key.position);
    hi = glm::max(hi, key.position);
  }
  const double extent = glm::length(hi - lo);
  for (size_t i = 0; i < track.keys.size(); ++i) {
    const CameraKey& key = track.keys[i];
    const std::string where = "key " + std::to_string(i);
    if (!std::isfinite(key.t) || !std::isfinite(glm::length(key.position)) || !std::isfinite(glm::length(key.rotation)))
      return fail(file, where, "a key time, position or rotation is not finite");
    if (!(glm::length(key.rotation) > 0)) return fail(file, where, "the rotation is zero");
    if (!(key.fov_deg > 0 && key.fov_deg < 180))
      return fail(file, where, "the vertical fov must be in (0, 180) degrees");
    if (i == 0) continue;
    if (!(key.t > track.keys[i - 1].t)) return fail(file, where, "key times must be strictly increasing");
    if (glm::length(key.position - track.keys[i - 1].position) <= kSamePlace * extent) {
      return fail(file, where,
                  "the camera stays where key " + std::to_string(i - 1) +
                      " put it; a path needs a new position at every key (moves that only turn are not paths)");
    }
  }
  if (track.closed && !(track.duration > track.keys.back().t))
    return fail(file, "", "a loop must end after its last key");
  return {};
}

}  // namespace

Result<PathSpec> path_from_track(const CameraTrack& track, const std::string& file) {
  if (Status ok = check_track(track, file); !ok) return fail(ok.error());
  PathSpec spec;
  const double t0 = track.keys.front().t;  // a path starts at 0: later starts are shifted
  spec.duration = (track.closed ? track.duration : track.keys.back().t) - t0;
  spec.fps = track.fps;
  spec.curve.type = TangentRule::Centripetal;  // no cusps or loops between unevenly spaced keys
  spec.curve.closed = track.closed;
  spec.timing.mode = TimingMode::KnotTimes;
  spec.orientation.mode = OrientationMode::Keyed;
  bool same_fov = true;
  for (const CameraKey& key : track.keys) {
    spec.curve.points.push_back(KnotSpec{key.position, {}, {}});
    spec.timing.times.push_back(key.t - t0);
    spec.orientation.rotations.push_back(glm::normalize(key.rotation));
    spec.fov_keys.push_back({key.t - t0, key.fov_deg});
    same_fov = same_fov && key.fov_deg == track.keys.front().fov_deg;
  }
  if (track.closed) spec.timing.times.push_back(spec.duration);
  spec.timing.times.back() = spec.duration;
  if (same_fov) {
    spec.fov = track.keys.front().fov_deg;
    spec.fov_keys.clear();
  }
  // The written file is what users get: it must read back (the reader's rules are the contract).
  auto parsed = parse_path(write_path_json(spec), file);
  if (!parsed)
    return fail(file, "",
                "the imported camera makes no valid path: " + parsed.error().where + ": " + parsed.error().what);
  return spec;
}

void snap_to_frame_grid(CameraTrack& track) {
  const size_t n = track.keys.size();
  if (n < 2 || track.keys.front().t != 0 || !(track.keys.back().t > 0)) return;
  const double rate = std::round((n - 1) / track.keys.back().t * 1000) / 1000;
  if (!(rate > 0)) return;
  for (size_t k = 0; k < n; ++k) {
    if (float(double(k) / rate) != float(track.keys[k].t)) return;
  }
  for (size_t k = 0; k < n; ++k) track.keys[k].t = double(k) / rate;
  track.fps = rate;
  if (!track.closed) track.duration = track.keys.back().t;
}

}  // namespace flythrough
