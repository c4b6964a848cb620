// What the viewer's P overlay shows, as OverlayCanvas drawing, free of GL: the path as a curve, its
// knots (the selected one larger), tangent handles, camera frames as small axes at even time
// intervals, the look-ahead point or center of interest (Orientation::aim_point), and the current
// camera; text panels for the HUD (hud.h), the help (key_bindings.h), messages and errors.
//
//   draw_path_overlay(canvas, editor, camera_sample, {.axes_length = 0.02 * path.length()});
//   draw_panel(canvas, 10, 10, hud_lines(info), kPanelText, kPanelBackground);
#pragma once

#include "motion/camera_path.h"
#include "viewer/overlay_canvas.h"
#include "viewer/path_diagnostics.h"
#include "viewer/path_editor.h"

#include <optional>
#include <string>
#include <vector>

namespace flythrough {

inline constexpr Rgba8 kCurveColor{0, 220, 255, 255};
inline constexpr Rgba8 kKnotColor{255, 255, 255, 255};
inline constexpr Rgba8 kSelectedColor{255, 220, 0, 255};
inline constexpr Rgba8 kHandleColor{255, 140, 0, 255};
inline constexpr Rgba8 kAimColor{255, 0, 255, 255};
inline constexpr Rgba8 kCameraColor{255, 60, 60, 255};
inline constexpr Rgba8 kAxisX{235, 50, 50, 255};
inline constexpr Rgba8 kAxisY{60, 220, 60, 255};
inline constexpr Rgba8 kAxisZ{70, 120, 255, 255};
// The strokes over the curve where `check` flags frames (draw_path_overlay's `diagnostics`).
inline constexpr Rgba8 kCollisionColor{255, 32, 32, 255};
inline constexpr Rgba8 kNearClipColor{255, 128, 0, 255};
inline constexpr Rgba8 kEmptyViewColor{170, 110, 255, 255};
inline constexpr Rgba8 kOverLimitColor{255, 255, 0, 255};  // seam, jerk, angular-velocity, angular-acceleration
inline constexpr Rgba8 kPanelBackground{0, 0, 0, 160};
inline constexpr Rgba8 kPanelText{240, 240, 240, 255};
inline constexpr Rgba8 kErrorBackground{150, 0, 0, 220};
inline constexpr Rgba8 kHelpBackground{0, 0, 0, 210};

struct PathOverlayStyle {
  int curve_samples_per_segment = 32;  // polyline points per segment (even in the curve parameter)
  int frame_axes = 24;                 // camera frames drawn at t = duration * k / frame_axes
  double axes_length = 1;              // scene units; the current camera's axes are twice as long
  double line_width = 2;               // pixels (times the canvas's pixel scale)
  double knot_size = 4;                // half size of a knot's square, pixels
  double handle_size = 3;
  bool handles_for_all_knots = true;  // false: only the selected knot's
  double grid_fps = 30;               // the frame grid the diagnostics' frame numbers are on
  double finding_width = 3;           // finding strokes, times line_width
};

Rgba8 finding_color(const std::string& kind);

// `camera` is the path camera at the playback time; `show_camera` draws it (off while looking
// through it, where it would sit on the eye). `diagnostics` (optional): each run of flagged frames a
// thick stroke over the curve from half a frame before its first frame to half a frame after its last,
// in its kind's colour (collision over near-clip over empty-view over the limits), under the knots.
void draw_path_overlay(OverlayCanvas& canvas, const PathEditor& editor, const CameraSample& camera, bool show_camera,
                       const PathOverlayStyle& style, const PathDiagnostics* diagnostics = nullptr);

// Lines of text on a filled rectangle with its top-left corner at (x, y) (negative x: from the right
// edge, negative y: from the bottom edge). A tab in a line starts a second, aligned column. Returns
// the rectangle's height.
double draw_panel(OverlayCanvas& canvas, double x, double y, const std::vector<std::string>& lines, Rgba8 text,
                  Rgba8 background, double size = 2);
// The rectangle draw_panel would fill: (width, height) in pixels.
glm::dvec2 panel_size(const OverlayCanvas& canvas, const std::vector<std::string>& lines, double size = 2);

}  // namespace flythrough
