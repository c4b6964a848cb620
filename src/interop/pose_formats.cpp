#include "interop/pose_formats.h"

#include "base/read_failure.h"
#include "interop/gltf_camera.h"
#include "interop/gltf_file.h"
#include "pathfile/json_reads.h"

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>

#include <charconv>
#include <cmath>
#include <numbers>

namespace flythrough {
namespace {

using Json = GltfJson;

using read_detail::fail_at;
using read_detail::Failure;

double degrees(double radians) { return radians * 180 / std::numbers::pi; }
double radians(double degrees) { return degrees * std::numbers::pi / 180; }

// Camera-to-world, OpenGL camera axes, row-major: rows of [right up back position].
Json c2w_rows(const CameraKey& key) {
  const CameraFrame f = frame_of(key.rotation);
  const dvec3 r = f.right(), u = f.up, b = -f.forward, p = key.position;
  return Json::array({r.x, u.x, b.x, p.x, r.y, u.y, b.y, p.y, r.z, u.z, b.z, p.z, 0.0, 0.0, 0.0, 1.0});
}

// Checked reads shared with the path-file reader (pathfile/json_reads.h).
double number(const Json& v, const std::string& where) { return json_reads::number_at(v, where); }

const Json& member(const Json& object, const char* key, const std::string& where) {
  return json_reads::at_key(object, key, where);
}

bool optional_boolean(const Json& object, const char* key, const std::string& where) {
  const Json* value = json_reads::find(object, key);
  return value && json_reads::boolean_at(*value, json_reads::child(where, key));
}

// A pose from 16 numbers of a row-major camera-to-world matrix (OpenGL camera axes).
CameraKey key_from_rows(const std::vector<double>& m, const std::string& where) {
  const dvec3 up(m[1], m[5], m[9]), back(m[2], m[6], m[10]);
  if (!(glm::length(back) > 0) || !(glm::length(glm::cross(up, back)) > 1e-9 * glm::length(up) * glm::length(back)))
    fail_at(where, "not a camera rotation (degenerate columns)");
  const dvec3 f = -glm::normalize(back);
  CameraKey key;
  key.position = {m[3], m[7], m[11]};
  key.rotation = rotation_of(CameraFrame{f, glm::normalize(up - f * glm::dot(up, f))});
  return key;
}

std::vector<double> flat16(const Json& v, const std::string& where) {
  std::vector<double> out;
  if (v.is_array() && v.size() == 4) {  // transforms.json: [[...], [...], [...], [...]]
    for (size_t r = 0; r < 4; ++r) {
      if (!v[r].is_array() || v[r].size() != 4)
        fail_at(where + "/" + std::to_string(r), "expected a row of 4 numbers, " + json_reads::got(v[r]));
      for (size_t c = 0; c < 4; ++c)
        out.push_back(number(v[r][c], where + "/" + std::to_string(r) + "/" + std::to_string(c)));
    }
    return out;
  }
  if (!v.is_array()) fail_at(where, "expected a 4x4 matrix (16 numbers, row-major), " + json_reads::got(v));
  if (v.size() != 16) fail_at(where, "expected a 4x4 matrix (16 numbers, row-major)");
  for (size_t i = 0; i < 16; ++i) out.push_back(number(v[i], where + "/" + std::to_string(i)));
  return out;
}

double fov_at(const Json& object, const std::string& where) {
  const double fov = number(member(object, "fov", where), where + "/fov");
  if (!(fov > 0 && fov < 180)) fail_at(where + "/fov", "must be in (0, 180) degrees");
  return fov;
}

template <class F>
Result<CameraTrack> guarded(const std::string& file, std::string_view text, F&& read) {
  try {
    const Json doc = parse_json_limited(text, text.size());
    if (!doc.is_object()) fail_at("(root)", "expected a JSON object");
    return read(doc);
  } catch (const Failure& f) {
    return fail(file, f.where, f.what);
  } catch (const Json::parse_error& e) {  // before Json::exception, which it is
    return fail(file, "JSON", std::string("syntax error: ") + e.what());
  } catch (const Json::exception& e) {
    return fail(file, "", e.what());
  }
}

CameraTrack nerfstudio_keyframes(const Json& doc) {
  const Json& keyframes = member(doc, "keyframes", "");
  if (!keyframes.is_array()) fail_at("/keyframes", "expected an array, " + json_reads::got(keyframes));
  const double default_transition =
      doc.contains("default_transition_sec") ? number(doc["default_transition_sec"], "/default_transition_sec") : 2.0;
  CameraTrack track;
  track.closed = optional_boolean(doc, "is_cycle", "");
  double t = 0;
  for (size_t i = 0; i < keyframes.size(); ++i) {
    const std::string where = "/keyframes/" + std::to_string(i);
    const Json& k = keyframes[i];
    json_reads::check_object(k, where);
    CameraKey key = key_from_rows(flat16(member(k, "matrix", where), where + "/matrix"), where + "/matrix");
    key.t = t;
    key.fov_deg = fov_at(k, where);
    track.keys.push_back(key);
    double transition = default_transition;
    if (optional_boolean(k, "override_transition_enabled", where) && k.contains("override_transition_sec") &&
        !k["override_transition_sec"].is_null())
      transition = number(k["override_transition_sec"], where + "/override_transition_sec");
    if (!(transition > 0)) fail_at(where, "the transition to the next keyframe must last > 0 s");
    if (i + 1 < keyframes.size() || track.closed) t += transition;
  }
  track.duration = t;
  track.fps = doc.contains("fps") ? number(doc["fps"], "/fps") : kDefaultFps;
  return track;
}

CameraTrack nerfstudio_baked(const Json& doc) {
  const Json& poses = member(doc, "camera_path", "");
  if (!poses.is_array()) fail_at("/camera_path", "expected an array, " + json_reads::got(poses));
  CameraTrack track;
  track.fps = number(member(doc, "fps", ""), "/fps");
  if (!(track.fps > 0)) fail_at("/fps", "must be > 0");
  track.closed = optional_boolean(doc, "is_cycle", "");
  for (size_t i = 0; i < poses.size(); ++i) {
    const std::string where = "/camera_path/" + std::to_string(i);
    json_reads::check_object(poses[i], where);
    CameraKey key =
        key_from_rows(flat16(member(poses[i], "camera_to_world", where), where + "/camera_to_world"), where);
    key.t = double(i) / track.fps;
    key.fov_deg = fov_at(poses[i], where);
    track.keys.push_back(key);
  }
  // A loop lasts as many frame steps as it has poses (its end frame is the first one again).
  track.duration = track.closed ? double(poses.size()) / track.fps : track.keys.empty() ? 0 : track.keys.back().t;
  return track;
}

std::string shortest(double x) {
  if (x == 0) x = 0;  // no "-0"
  char buffer[32];
  const auto end = std::to_chars(buffer, buffer + sizeof buffer, x).ptr;
  return std::string(buffer, end);
}

}  // namespace

std::string nerfstudio_camera_path(const CameraPath& path, const CameraTrack& track, int width, int height) {
  const double aspect = double(width) / height;
  const std::vector<double> times = knot_times(path);
  const size_t knots = path.spec().curve.points.size();
  Json keyframes = Json::array();
  for (size_t i = 0; i < knots; ++i) {
    const CameraSample c = path.at(times[i]);
    const bool has_next = i + 1 < times.size();
    keyframes.push_back({{"matrix", c2w_rows(CameraKey{c.t, c.position, rotation_of(c.frame), c.fov_deg})},
                         {"fov", c.fov_deg},
                         {"aspect", aspect},
                         {"override_transition_enabled", has_next},
                         {"override_transition_sec", has_next ? Json(times[i + 1] - times[i]) : Json(nullptr)}});
  }
  Json poses = Json::array();
  for (const CameraKey& key : track.keys)
    poses.push_back({{"camera_to_world", c2w_rows(key)}, {"fov", key.fov_deg}, {"aspect", aspect}});
  Json doc = {{"camera_type", "perspective"},
              {"render_height", height},
              {"render_width", width},
              {"fps", track.fps},
              // ns-render plays len(camera_path) frames over `seconds`: frames / fps keeps the rate.
              {"seconds", double(track.keys.size()) / track.fps},
              {"is_cycle", track.closed},
              {"smoothness_value", 0.0},
              {"default_fov", track.keys.front().fov_deg},
              {"default_transition_sec", path.duration() / double(path.curve().segment_count())},
              {"keyframes", std::move(keyframes)},
              {"camera_path", std::move(poses)}};
  return doc.dump(2) + "\n";
}

Result<CameraTrack> read_nerfstudio(std::string_view text, const std::string& file, bool keyframes) {
  return guarded(file, text, [&](const Json& doc) {
    if (const Json* type = json_reads::find(doc, "camera_type")) {
      const std::string& name = json_reads::string_at(*type, "/camera_type");
      if (name != "perspective") fail_at("/camera_type", "only perspective camera paths are read, got " + quoted(name));
    }
    const bool baked = !keyframes && doc.contains("camera_path");
    CameraTrack track = baked ? nerfstudio_baked(doc) : nerfstudio_keyframes(doc);
    if (baked) snap_to_frame_grid(track);
    return track;
  });
}

Result<CameraTrack> read_transforms(std::string_view text, const std::string& file) {
  return guarded(file, text, [&](const Json& doc) {
    const Json& frames = member(doc, "frames", "");
    if (!frames.is_array()) fail_at("/frames", "expected an array, " + json_reads::got(frames));
    CameraTrack track;
    auto fov_of = [](const Json& o, double fallback, const std::string& where) {
      if (o.contains("fl_y") && o.contains("h"))
        return degrees(2 * std::atan(0.5 * number(o["h"], where + "/h") / number(o["fl_y"], where + "/fl_y")));
      if (o.contains("camera_angle_x")) {
        const double ax = number(o["camera_angle_x"], where + "/camera_angle_x");
        const double aspect =
            o.contains("w") && o.contains("h") ? number(o["w"], where + "/w") / number(o["h"], where + "/h") : 1.0;
        return degrees(2 * std::atan(std::tan(0.5 * ax) / aspect));
      }
      return fallback;
    };
    const double top_fov = fov_of(doc, 60, "");
    bool timed = true;
    for (size_t i = 0; i < frames.size(); ++i) {
      const std::string where = "/frames/" + std::to_string(i);
      json_reads::check_object(frames[i], where);
      CameraKey key = key_from_rows(flat16(member(frames[i], "transform_matrix", where), where + "/transform_matrix"),
                                    where + "/transform_matrix");
      timed = timed && frames[i].contains("time");
      key.t = frames[i].contains("time") ? number(frames[i]["time"], where + "/time") : 0;
      key.fov_deg = fov_of(frames[i], top_fov, where);
      track.keys.push_back(key);
    }
    if (!timed)
      for (size_t i = 0; i < track.keys.size(); ++i) track.keys[i].t = double(i) / kDefaultFps;
    track.duration = track.keys.empty() ? 0 : track.keys.back().t;
    track.fps = kDefaultFps;
    snap_to_frame_grid(track);
    return track;
  });
}

void colmap_pose(const CameraKey& key, dquat& rotation, dvec3& translation) {
  const CameraFrame f = frame_of(key.rotation);
  // Rows of the world-to-camera rotation are the camera's X (right), Y (down), Z (forward) in world.
  const glm::dmat3 R = glm::transpose(glm::dmat3(f.right(), -f.up, f.forward));
  rotation = glm::normalize(glm::quat_cast(R));
  if (rotation.w < 0) rotation = -rotation;
  translation = -(R * key.position);
}

ColmapModel colmap_model(const CameraTrack& track, int width, int height) {
  ColmapModel model;
  bool same_fov = true;
  for (const CameraKey& key : track.keys) same_fov = same_fov && key.fov_deg == track.keys.front().fov_deg;
  model.cameras = "# Camera list with one line of data per camera:\n#   CAMERA_ID, MODEL, WIDTH, HEIGHT, PARAMS[]\n";
  model.cameras += "# Number of cameras: " + std::to_string(same_fov ? 1 : track.keys.size()) + "\n";
  model.images =
      "# Image list with two lines of data per image:\n#   IMAGE_ID, QW, QX, QY, QZ, TX, TY, TZ, CAMERA_ID, NAME\n"
      "#   POINTS2D[] as (X, Y, POINT3D_ID)\n# Number of images: " +
      std::to_string(track.keys.size()) + "\n";
  const int digits = std::max(5, int(std::to_string(std::max<size_t>(1, track.keys.size()) - 1).size()));
  for (size_t k = 0; k < track.keys.size(); ++k) {
    const CameraKey& key = track.keys[k];
    const size_t camera = same_fov ? 1 : k + 1;
    if (!same_fov || k == 0) {
      const double f = 0.5 * height / std::tan(0.5 * radians(key.fov_deg));
      model.cameras += std::to_string(camera) + " PINHOLE " + std::to_string(width) + " " + std::to_string(height) +
                       " " + shortest(f) + " " + shortest(f) + " " + shortest(width / 2.0) + " " +
                       shortest(height / 2.0) + "\n";
    }
    dquat q;
    dvec3 t;
    colmap_pose(key, q, t);
    std::string number = std::to_string(k);
    number.insert(0, size_t(std::max(0, digits - int(number.size()))), '0');
    model.images += std::to_string(k + 1) + " " + shortest(q.w) + " " + shortest(q.x) + " " + shortest(q.y) + " " +
                    shortest(q.z) + " " + shortest(t.x) + " " + shortest(t.y) + " " + shortest(t.z) + " " +
                    std::to_string(camera) + " frame_" + number + ".png\n\n";
  }
  model.points3D =
      "# 3D point list with one line of data per point:\n#   POINT3D_ID, X, Y, Z, R, G, B, ERROR, TRACK[]\n"
      "# Number of points: 0\n";
  return model;
}

}  // namespace flythrough
