#include "viewer/path_overlay.h"

#include <algorithm>
#include <utility>

namespace flythrough {

namespace {

void draw_axes(OverlayCanvas& canvas, const dvec3& p, const CameraFrame& frame, double length, double width) {
  canvas.line3d(p, p + frame.right() * length, kAxisX, width);
  canvas.line3d(p, p + frame.up * length, kAxisY, width);
  canvas.line3d(p, p + frame.forward * length, kAxisZ, width);
}

// The kinds from the bottom stroke to the top one: the worst shows where they overlap.
int finding_rank(const std::string& kind) {
  if (kind == "collision") return 3;
  if (kind == "near-clip") return 2;
  if (kind == "empty-view") return 1;
  return 0;
}

// One stroke per run of consecutive frames of `frames`, sampled 4 times a frame along the path's motion.
void draw_runs(OverlayCanvas& canvas, const CameraPath& path, const std::vector<int>& frames, Rgba8 color,
               const PathOverlayStyle& style) {
  constexpr int kPointsPerFrame = 4;
  const double fps = style.grid_fps > 0 ? style.grid_fps : path.fps();
  for (std::size_t begin = 0; begin < frames.size();) {
    std::size_t end = begin + 1;
    while (end < frames.size() && frames[end] == frames[end - 1] + 1) ++end;
    const double t0 = std::max(0.0, (frames[begin] - 0.5) / fps);
    const double t1 = std::min(path.duration(), (frames[end - 1] + 0.5) / fps);
    const int steps = static_cast<int>(end - begin) * kPointsPerFrame;
    std::vector<dvec3> points;
    for (int k = 0; k <= steps; ++k) points.push_back(path.at(t0 + (t1 - t0) * k / steps).position);
    canvas.polyline3d(points, color, style.finding_width * style.line_width);
    begin = end;
  }
}

void draw_findings(OverlayCanvas& canvas, const CameraPath& path, const PathDiagnostics& diagnostics,
                   const PathOverlayStyle& style) {
  std::vector<const FindingFrames*> order;
  for (const FindingFrames& finding : diagnostics.findings) order.push_back(&finding);
  std::stable_sort(order.begin(), order.end(), [](const FindingFrames* a, const FindingFrames* b) {
    return finding_rank(a->kind) < finding_rank(b->kind);
  });
  for (const FindingFrames* finding : order)
    draw_runs(canvas, path, finding->frames, finding_color(finding->kind), style);
}

}  // namespace

Rgba8 finding_color(const std::string& kind) {
  constexpr Rgba8 by_rank[] = {kOverLimitColor, kEmptyViewColor, kNearClipColor, kCollisionColor};
  return by_rank[finding_rank(kind)];
}

void draw_path_overlay(OverlayCanvas& canvas, const PathEditor& editor, const CameraSample& camera, bool show_camera,
                       const PathOverlayStyle& style, const PathDiagnostics* diagnostics) {
  const CameraPath& path = editor.path();
  const MotionCurve& curve = path.curve();
  const int per_segment = std::max(1, style.curve_samples_per_segment);
  std::vector<dvec3> points;
  const int total = per_segment * curve.segment_count();
  for (int k = 0; k <= total; ++k) points.push_back(curve.position(curve.param_end() * k / total));
  canvas.polyline3d(points, kCurveColor, style.line_width);
  if (diagnostics) draw_findings(canvas, path, *diagnostics, style);

  const int frames = std::max(0, style.frame_axes);
  for (int k = 0; k <= frames && frames > 0; ++k) {
    const CameraSample sample = path.at(path.duration() * k / frames);
    draw_axes(canvas, sample.position, sample.frame, style.axes_length, 0.75 * style.line_width);
  }

  const std::optional<int> selected = editor.selection();
  for (int i = 0; i < editor.knot_count(); ++i) {
    const bool is_selected = selected && *selected == i;
    if (!style.handles_for_all_knots && !is_selected) continue;
    const dvec3 p = editor.spec().curve.points[size_t(i)].p;
    for (TangentHandle h : {TangentHandle::In, TangentHandle::Out}) {
      if (!editor.has_tangent(i, h)) continue;
      const dvec3 handle = editor.handle_position(i, h);
      const Rgba8 color = is_selected ? kHandleColor : Rgba8{kHandleColor.r, kHandleColor.g, kHandleColor.b, 130};
      canvas.line3d(p, handle, color, 0.5 * style.line_width);
      canvas.square3d(handle, style.handle_size * (is_selected ? 1.0 : 0.7), color);
    }
  }
  for (int i = 0; i < editor.knot_count(); ++i) {
    const dvec3 p = editor.spec().curve.points[size_t(i)].p;
    const bool is_selected = selected && *selected == i;
    canvas.square3d(p, style.knot_size * (is_selected ? 1.5 : 1.0), is_selected ? kSelectedColor : kKnotColor);
    if (editor.is_broken(i)) canvas.square_outline3d(p, style.knot_size * 2.2, kHandleColor, 0.5 * style.line_width);
  }

  if (auto aim = path.orientation().aim_point(camera.s)) {
    canvas.cross3d(*aim, 7, kAimColor, style.line_width);
    if (show_camera) canvas.line3d(camera.position, *aim, kAimColor, 0.5 * style.line_width);
  }
  if (show_camera) {
    draw_axes(canvas, camera.position, camera.frame, 2 * style.axes_length, 1.5 * style.line_width);
    canvas.square3d(camera.position, style.knot_size * 1.2, kCameraColor);
  }
}

namespace {

// A tab splits a line into two columns; the font is proportional, so columns are placed, not padded.
std::pair<std::string, std::string> split_columns(const std::string& line) {
  const size_t tab = line.find('\t');
  if (tab == std::string::npos) return {line, ""};
  return {line.substr(0, tab), line.substr(tab + 1)};
}

struct PanelLayout {
  double pad = 0, line = 0, first = 0, gap = 0, width = 0, height = 0;
};

PanelLayout layout_panel(const OverlayCanvas& canvas, const std::vector<std::string>& lines, double size) {
  PanelLayout p;
  p.pad = 6 * canvas.pixel_scale();
  p.line = canvas.line_height(size);
  double second = 0, whole = 0;
  for (const auto& l : lines) {
    const auto [a, b] = split_columns(l);
    if (l.find('\t') == std::string::npos) {
      whole = std::max(whole, canvas.text_width(a, size));
    } else {
      p.first = std::max(p.first, canvas.text_width(a, size));
      second = std::max(second, canvas.text_width(b, size));
    }
  }
  p.gap = p.first > 0 ? 9 * size * canvas.pixel_scale() : 0;  // about 1.5 characters
  p.width = std::max(whole, p.first + p.gap + second) + 2 * p.pad;
  p.height = p.line * double(lines.size()) + 2 * p.pad;
  return p;
}

}  // namespace

glm::dvec2 panel_size(const OverlayCanvas& canvas, const std::vector<std::string>& lines, double size) {
  if (lines.empty()) return {0, 0};
  const PanelLayout p = layout_panel(canvas, lines, size);
  return {p.width, p.height};
}

double draw_panel(OverlayCanvas& canvas, double x, double y, const std::vector<std::string>& lines, Rgba8 text,
                  Rgba8 background, double size) {
  if (lines.empty()) return 0;
  const PanelLayout p = layout_panel(canvas, lines, size);
  const double left = x < 0 ? canvas.projector().width() + x - p.width : x;
  const double top = y < 0 ? canvas.projector().height() + y - p.height : y;
  canvas.rect(left, top, left + p.width, top + p.height, background);
  // stb_easy_font draws capitals 2 units below the top of a 12-unit line.
  double row = top + p.pad + 2 * size * canvas.pixel_scale();
  for (const auto& l : lines) {
    const auto [a, b] = split_columns(l);
    canvas.text(left + p.pad, row, a, text, size);
    if (!b.empty()) canvas.text(left + p.pad + p.first + p.gap, row, b, text, size);
    row += p.line;
  }
  return p.height;
}

}  // namespace flythrough
