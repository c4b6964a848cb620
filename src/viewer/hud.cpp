#include "viewer/hud.h"

#include <cstdio>

namespace flythrough {

namespace {

std::string format(const char* pattern, auto... values) {
  char text[256];
  std::snprintf(text, sizeof text, pattern, values...);
  return text;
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
  return lines;
}

}  // namespace flythrough
