// The text of the viewer's HUD (I): what it reports about playback, the camera, drawing and the
// path, as lines for draw_panel (path_overlay.h); free of GL and of the window.
//
//   HudInfo info;
//   info.t = playback.time();
//   info.camera = "path";
//   draw_panel(canvas, 10, 10, hud_lines(info), kPanelText, kPanelBackground);
#pragma once

#include "viewer/path_diagnostics.h"

#include <optional>
#include <string>
#include <vector>

namespace flythrough {

// Everything the HUD reports.
struct HudInfo {
  double t = 0, duration = 0;
  int frame = 0, frame_count = 0;
  bool on_frame = true;
  double s = 0, length = 0, param = 0;
  double speed = 0;           // ds/dt, scene units per second
  double playback_speed = 1;  // x real time
  bool playing = false, looping = false;
  std::string camera;     // "path", "free", "orbit"
  double render_fps = 0;  // frames drawn per second recently (0: not measured yet)
  double draw_ms = 0;     // CPU + GPU time of the last frame's draw
  bool shadows = false;   // shadow maps on (G)
  std::string path_name;
  bool modified = false;
  std::string ease, orientation;
  std::string arc_length;  // describe() of the method; "" for the default, which the HUD does not name
  int knots = 0;
  std::optional<int> selected;
  std::string animations;  // the scene animations that play ("Walk, Run"); empty: no line
  // `check` at this frame (path_diagnostics.h); none: not computed yet (no line, or "checking")
  std::optional<FrameDiagnostics> check;
  bool checking = false;                   // the path changed since: a new check runs
  std::vector<std::string> findings;       // the path's finding kinds, as check lists them
  std::vector<std::string> findings_here;  // the kinds at this frame
};

std::vector<std::string> hud_lines(const HudInfo& info);

}  // namespace flythrough
