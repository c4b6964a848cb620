#include "viewer/hud.h"

#include <cstdio>

namespace flythrough {

namespace {

std::string format(const char* pattern, auto... values) {
  char text[256];
  std::snprintf(text, sizeof text, pattern, values...);
  return text;
}

std::string joined(const std::vector<std::string>& words) {
  std::string text;
  for (const std::string& word : words) text += (text.empty() ? "" : ", ") + word;
  return text;
}

// flythrough check's numbers at this frame and the path's findings (docs/check.md for the definitions).
void check_lines(const HudInfo& info, std::vector<std::string>& lines) {
  const std::string checking = info.checking ? "   (checking the edited path)" : "";
  if (!info.check) {
    if (info.checking) lines.push_back("check: checking the path");
    return;
  }
  const FrameDiagnostics& c = *info.check;
  const std::string clearance = c.clearance ? format("%.3f", *c.clearance) : std::string("-- (no geometry)");
  lines.push_back("clearance " + clearance +
                  format("   jerk %.3g units/s^3   turn %.1f deg/s", c.jerk, c.angular_velocity) + checking);
  std::string findings = info.findings.empty() ? "findings none" : "findings " + joined(info.findings) + "   J: next";
  if (!info.findings_here.empty()) findings += "   here: " + joined(info.findings_here);
  lines.push_back(findings);
}

}  // namespace

std::vector<std::string> hud_lines(const HudInfo& info) {
  std::vector<std::string> lines;
  lines.push_back(format("t %.3f / %.3f s   frame %d%s / %d   %s  x%g%s", info.t, info.duration, info.frame,
                         info.on_frame ? "" : "+", info.frame_count - 1, info.playing ? "playing" : "paused",
                         info.playback_speed, info.looping ? "  loop" : ""));
  lines.push_back(format("s %.3f / %.3f   u %.4f   speed %.3f units/s", info.s, info.length, info.param, info.speed));
  // No frame drawn yet (the first HUD after a camera switch or at start-up): say so rather than
  // "render 0.0 ms", which reads as a measurement.
  std::string render = info.draw_ms <= 0     ? std::string("render -- ms (not measured yet)")
                       : info.render_fps > 0 ? format("render %.1f fps (%.1f ms)", info.render_fps, info.draw_ms)
                                             : format("render %.1f ms", info.draw_ms);
  lines.push_back("camera " + info.camera + "   " + render + (info.shadows ? "   shadows" : "   no shadows"));
  std::string path_line =
      "path " + info.path_name + (info.modified ? " (modified)" : "") + "   " + std::to_string(info.knots) + " knots";
  if (info.selected) path_line += ", knot " + std::to_string(*info.selected) + " selected";
  lines.push_back(path_line);
  // The default is exact to the eye; any other method changes the motion, so it is named.
  const std::string arc = info.arc_length.empty() ? "" : "   arc length " + info.arc_length;
  lines.push_back("ease " + info.ease + "   orientation " + info.orientation + arc + "   H: help");
  if (!info.animations.empty()) lines.push_back("animation " + info.animations);
  check_lines(info, lines);
  return lines;
}

}  // namespace flythrough
