#include "app/check_report.h"

#include "app/frame_spec.h"
#include "render/camera_view.h"
#include "render/frame_view.h"

#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace flythrough {

namespace {

constexpr double kDegrees = 180 / std::numbers::pi;

std::string spec_of(const std::vector<int>& frames) { return frame_spec_text(FrameSet::of(frames)); }

std::string number(double x, const char* format = "%.4g") {
  char text[64];
  std::snprintf(text, sizeof text, format, x);
  return text;
}

void add_finding(CheckReport& report, const std::string& kind, std::vector<int> frames, const std::string& what) {
  if (frames.empty()) return;
  std::sort(frames.begin(), frames.end());
  frames.erase(std::unique(frames.begin(), frames.end()), frames.end());
  report.findings.push_back({kind, spec_of(frames), what + " at frames " + frames_text(frames), frames});
}

// Frames whose `value` exceeds `limit` (when the limit is set).
template <typename Value>
std::vector<int> frames_over(const PathCheck& check, const std::optional<double>& limit, Value value) {
  std::vector<int> frames;
  if (!limit) return frames;
  for (const FrameCheck& row : check.frames)
    if (value(row) > *limit) frames.push_back(row.frame);
  return frames;
}

// The frames nearest the jumps above the limit.
std::vector<int> seam_frames(const CheckReport& report, const std::optional<double>& limit, int last_frame) {
  std::vector<int> frames;
  if (!limit) return frames;
  for (const auto* list : {&report.knots, &report.ease_points})
    for (const MotionJump& jump : *list)
      if (jump.acceleration_jump > *limit)
        frames.push_back(std::clamp(int(std::lround(jump.time * report.fps)), 0, last_frame));
  return frames;
}

}  // namespace

std::string frames_text(const std::vector<int>& frames) {
  std::string text = spec_of(frames), out;
  for (char c : text) out += c == ',' ? std::string(", ") : std::string(1, c);
  return out;
}

std::vector<std::string> geometry_warnings(const PathCheck& check) {
  std::vector<std::string> lines;
  if (!check.collision_frames.empty())
    lines.push_back("camera passes through geometry at frames " + frames_text(check.collision_frames));
  if (!check.near_clip_frames.empty())
    lines.push_back("geometry nearer than the near plane (a cut surface shows) at frames " +
                    frames_text(check.near_clip_frames));
  return lines;
}

namespace {

CheckSettings check_settings(std::vector<int> frames, double fps, double aspect, bool full) {
  CheckSettings settings;
  settings.frames = std::move(frames);
  settings.fps = fps;
  settings.aspect = aspect;
  settings.motion = settings.coverage = full;
  // The frame target has a 24-bit depth buffer, so the renderer's planes keep far / near <= 1e4; its bounds
  // follow the pose (render/draw_pose.h), as the posed triangles' bounds do here.
  settings.near_plane = [](const CameraSample& sample, const Aabb& bounds) {
    return clip_planes(bounds, frame_view(sample), {.max_far_over_near = kDepth24FarOverNear}).near_plane;
  };
  return settings;
}

}  // namespace

Result<PathCheck> check_inputs(const LoadedInputs& inputs, std::vector<int> frames, double aspect, bool full) {
  return check_path(inputs.path, inputs.scene, &inputs.animation,
                    check_settings(std::move(frames), inputs.fps, aspect, full));
}

PathDiagnostics path_diagnostics(const CheckReport& report) {
  PathDiagnostics diagnostics;
  for (const FrameCheck& row : report.check.frames)
    diagnostics.frames.push_back({.clearance = row.clearance,
                                  .speed = glm::length(row.motion.velocity),
                                  .jerk = glm::length(row.motion.jerk),
                                  .angular_velocity = kDegrees * glm::length(row.motion.angular_velocity)});
  for (const Finding& finding : report.findings)
    diagnostics.findings.push_back({finding.kind, finding.frame_list, finding.message});
  return diagnostics;
}

PathChecker view_path_checker(AnimationSelection animation, std::optional<double> fps, double aspect,
                              CheckLimits limits) {
  return [animation = std::move(animation), fps, aspect, limits](const CameraPath& path,
                                                                 const Scene& scene) -> Result<PathDiagnostics> {
    const double rate = fps.value_or(path.fps());
    std::vector<int> frames(static_cast<std::size_t>(frame_count(path.duration(), rate, path.closed())));
    for (std::size_t k = 0; k < frames.size(); ++k) frames[k] = static_cast<int>(k);
    Result<PathCheck> check =
        check_path(path, scene, &animation, check_settings(std::move(frames), rate, aspect, true));
    if (!check) return fail(check.error());
    return path_diagnostics(make_check_report(std::move(*check), path, rate, limits));
  };
}

CheckReport make_check_report(PathCheck check, const CameraPath& path, double fps, const CheckLimits& limits) {
  CheckReport report;
  report.check = std::move(check);
  report.knots = knot_jumps(path);
  report.ease_points = ease_jumps(path);
  report.fps = fps;
  report.limits = limits;
  const PathCheck& c = report.check;
  add_finding(report, "collision", c.collision_frames, "camera passes through geometry");
  add_finding(report, "near-clip", c.near_clip_frames, "geometry nearer than the near plane (a cut surface shows)");
  std::vector<int> empty;
  for (const FrameCheck& row : c.frames)
    if (row.coverage < limits.min_coverage) empty.push_back(row.frame);
  add_finding(report, "empty-view", empty,
              "the view shows geometry on less than " + number(100 * limits.min_coverage) + "% of the frame");
  const int last = c.frames.empty() ? 0 : c.frames.back().frame;
  add_finding(report, "seam", seam_frames(report, limits.max_acceleration_jump, last),
              "acceleration jumps by more than " + number(limits.max_acceleration_jump.value_or(0)) + " units/s^2");
  add_finding(report, "jerk",
              frames_over(c, limits.max_jerk, [](const FrameCheck& r) { return glm::length(r.motion.jerk); }),
              "jerk above " + number(limits.max_jerk.value_or(0)) + " units/s^3");
  add_finding(report, "angular-velocity",
              frames_over(c, limits.max_angular_velocity,
                          [](const FrameCheck& r) { return kDegrees * glm::length(r.motion.angular_velocity); }),
              "the camera turns faster than " + number(limits.max_angular_velocity.value_or(0)) + " deg/s");
  add_finding(report, "angular-acceleration",
              frames_over(c, limits.max_angular_acceleration,
                          [](const FrameCheck& r) { return kDegrees * glm::length(r.motion.angular_acceleration); }),
              "angular acceleration above " + number(limits.max_angular_acceleration.value_or(0)) + " deg/s^2");
  return report;
}

namespace {

nlohmann::json optional_number(const std::optional<double>& x) { return x ? nlohmann::json(*x) : nlohmann::json(); }

nlohmann::json frame_json(const FrameCheck& row) {
  const MotionDerivatives& m = row.motion;
  return {{"frame", row.frame},
          {"time", row.time},
          {"position", {m.position.x, m.position.y, m.position.z}},
          {"speed", glm::length(m.velocity)},
          {"acceleration", glm::length(m.acceleration)},
          {"jerk", glm::length(m.jerk)},
          {"angular_velocity", kDegrees * glm::length(m.angular_velocity)},
          {"angular_acceleration", kDegrees * glm::length(m.angular_acceleration)},
          {"fov_rate", m.fov_rate},
          {"clearance", optional_number(row.clearance)},
          {"coverage", row.coverage}};
}

}  // namespace

std::string check_json(const CheckReport& report, const CheckNames& names) {
  nlohmann::json doc;
  doc["format"] = "flythrough-check";
  doc["version"] = 1;
  doc["scene"] = names.scene;
  doc["path"] = names.path;
  doc["fps"] = report.fps;
  doc["triangles"] = report.check.triangles;
  doc["animated"] = report.check.animated;
  const CheckLimits& l = report.limits;
  doc["limits"] = {{"max_acceleration_jump", optional_number(l.max_acceleration_jump)},
                   {"max_jerk", optional_number(l.max_jerk)},
                   {"max_angular_velocity", optional_number(l.max_angular_velocity)},
                   {"max_angular_acceleration", optional_number(l.max_angular_acceleration)},
                   {"min_coverage", l.min_coverage}};
  doc["frames"] = nlohmann::json::array();
  for (const FrameCheck& row : report.check.frames) doc["frames"].push_back(frame_json(row));
  doc["knots"] = nlohmann::json::array();
  for (const MotionJump& j : report.knots)
    doc["knots"].push_back({{"knot", j.knot},
                            {"time", j.time},
                            {"acceleration_jump", j.acceleration_jump},
                            {"angular_velocity_jump", kDegrees * j.angular_velocity_jump}});
  doc["ease_points"] = nlohmann::json::array();
  for (const MotionJump& j : report.ease_points)
    doc["ease_points"].push_back({{"kind", j.kind},
                                  {"time", j.time},
                                  {"acceleration_jump", j.acceleration_jump},
                                  {"angular_velocity_jump", kDegrees * j.angular_velocity_jump}});
  doc["findings"] = nlohmann::json::array();
  for (const Finding& f : report.findings)
    doc["findings"].push_back({{"kind", f.kind}, {"frames", f.frames}, {"message", f.message}});
  return doc.dump(1) + "\n";
}

std::string check_csv(const CheckReport& report) {
  std::string text =
      "frame,time,px,py,pz,speed,acceleration,jerk,angular_velocity,angular_acceleration,fov_rate,"
      "clearance,coverage\n";
  const auto g = [](double x) { return number(x, "%.17g"); };
  for (const FrameCheck& row : report.check.frames) {
    const MotionDerivatives& m = row.motion;
    text += std::to_string(row.frame) + "," + g(row.time) + "," + g(m.position.x) + "," + g(m.position.y) + "," +
            g(m.position.z) + "," + g(glm::length(m.velocity)) + "," + g(glm::length(m.acceleration)) + "," +
            g(glm::length(m.jerk)) + "," + g(kDegrees * glm::length(m.angular_velocity)) + "," +
            g(kDegrees * glm::length(m.angular_acceleration)) + "," + g(m.fov_rate) + "," +
            (row.clearance ? g(*row.clearance) : std::string()) + "," + g(row.coverage) + "\n";
  }
  return text;
}

}  // namespace flythrough
