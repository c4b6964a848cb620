// check_summary (check_report.h): the human summary of a check, on stdout.
#include "app/check_report.h"

#include <glm/geometric.hpp>

#include <cstdio>
#include <functional>
#include <numbers>

namespace flythrough {

namespace {

constexpr double kDegrees = 180 / std::numbers::pi;

struct Extreme {
  double value = 0;
  int frame = -1;
};

Extreme extreme(const PathCheck& check, const std::function<std::optional<double>(const FrameCheck&)>& value,
                bool largest) {
  Extreme e;
  for (const FrameCheck& row : check.frames) {
    const std::optional<double> v = value(row);
    if (v && (e.frame < 0 || (largest ? *v > e.value : *v < e.value))) e = {*v, row.frame};
  }
  return e;
}

std::string line(const char* name, const Extreme& e, const char* unit, bool largest) {
  char text[160];
  if (e.frame < 0) {
    std::snprintf(text, sizeof text, "  %s: none\n", name);
    return text;
  }
  std::snprintf(text, sizeof text, "  %s: %s %.4g %s at frame %d\n", name, largest ? "max" : "min", e.value, unit,
                e.frame);
  return text;
}

std::string jumps_line(const char* name, const std::vector<MotionJump>& jumps) {
  if (jumps.empty()) return "";
  const MotionJump* worst = &jumps.front();
  for (const MotionJump& j : jumps)
    if (j.acceleration_jump > worst->acceleration_jump) worst = &j;
  char text[200];
  if (worst->knot >= 0)
    std::snprintf(text, sizeof text, "  %s: %zu, largest acceleration jump %.4g units/s^2 (knot %d at t = %.4g s)\n",
                  name, jumps.size(), worst->acceleration_jump, worst->knot, worst->time);
  else
    std::snprintf(text, sizeof text, "  %s: %zu, largest acceleration jump %.4g units/s^2 (%s at t = %.4g s)\n", name,
                  jumps.size(), worst->acceleration_jump, worst->kind.c_str(), worst->time);
  return text;
}

}  // namespace

std::string check_summary(const CheckReport& report, const CheckNames& names) {
  const PathCheck& c = report.check;
  char head[400];
  std::snprintf(head, sizeof head, "flythrough check: %s, %s: %zu frames at %.6g fps, %zu triangles (%s)\n",
                names.scene.c_str(), names.path.c_str(), c.frames.size(), report.fps, c.triangles,
                c.animated ? "posed per frame" : "static");
  std::string text = head;
  text += line("speed",
               extreme(
                   c, [](const FrameCheck& r) { return glm::length(r.motion.velocity); }, true),
               "units/s", true);
  text += line("acceleration",
               extreme(
                   c, [](const FrameCheck& r) { return glm::length(r.motion.acceleration); }, true),
               "units/s^2", true);
  text += line("jerk",
               extreme(
                   c, [](const FrameCheck& r) { return glm::length(r.motion.jerk); }, true),
               "units/s^3", true);
  text += line("angular velocity",
               extreme(
                   c, [](const FrameCheck& r) { return kDegrees * glm::length(r.motion.angular_velocity); }, true),
               "deg/s", true);
  text += line("angular acceleration",
               extreme(
                   c, [](const FrameCheck& r) { return kDegrees * glm::length(r.motion.angular_acceleration); }, true),
               "deg/s^2", true);
  text += line("clearance",
               extreme(
                   c, [](const FrameCheck& r) { return r.clearance; }, false),
               "units", false);
  text += line("coverage",
               extreme(
                   c, [](const FrameCheck& r) { return r.coverage; }, false),
               "of the frame", false);
  text += jumps_line("inner knots", report.knots);
  text += jumps_line("ease points", report.ease_points);
  if (report.findings.empty()) return text + "no findings\n";
  for (const Finding& f : report.findings) text += f.kind + ": " + f.message + "\n";
  return text;
}

}  // namespace flythrough
