#include "viewer/overlay_canvas.h"

#include <glm/geometric.hpp>

#include <cstring>
#include <string>

// stb_easy_font: every function is static; the ones we do not call would warn.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#include <stb/stb_easy_font.h>
#pragma GCC diagnostic pop

namespace flythrough {

namespace {

// The font's quads as stb_easy_font writes them: x, y, z floats, then 4 color bytes.
struct EasyFontVertex {
  float x, y, z;
  unsigned char color[4];
};
static_assert(sizeof(EasyFontVertex) == 16);

std::string printable(std::string_view text) {
  std::string s(text);
  for (char& c : s)
    if (c != '\n' && (c < 32 || c > 126)) c = '?';
  return s;
}

}  // namespace

OverlayCanvas::OverlayCanvas(const ScreenProjector& projector, double pixel_scale)
    : projector_(projector), scale_(pixel_scale > 0 ? pixel_scale : 1.0) {}

void OverlayCanvas::quad(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c, const glm::dvec2& d,
                         Rgba8 color) {
  auto v = [&](const glm::dvec2& p) { return OverlayVertex{float(p.x), float(p.y), color}; };
  triangles_.insert(triangles_.end(), {v(a), v(b), v(c), v(a), v(c), v(d)});
}

void OverlayCanvas::line(const glm::dvec2& a, const glm::dvec2& b, Rgba8 color, double width) {
  const glm::dvec2 d = b - a;
  const double length = glm::length(d);
  const double half = 0.5 * width * scale_;
  // A zero-length line still shows as a dot; a direction keeps the quad well formed.
  const glm::dvec2 along = length > 1e-9 ? d / length : glm::dvec2(1, 0);
  const glm::dvec2 across(-along.y, along.x);
  // Square caps (half a width past each end) so polylines join without gaps.
  const glm::dvec2 a0 = a - along * half, b0 = b + along * half;
  quad(a0 + across * half, b0 + across * half, b0 - across * half, a0 - across * half, color);
}

void OverlayCanvas::line3d(const glm::dvec3& a, const glm::dvec3& b, Rgba8 color, double width) {
  glm::dvec2 pa, pb;
  if (projector_.clip_segment(a, b, &pa, &pb)) line(pa, pb, color, width);
}

void OverlayCanvas::polyline3d(const std::vector<glm::dvec3>& points, Rgba8 color, double width, bool closed) {
  for (size_t i = 0; i + 1 < points.size(); ++i) line3d(points[i], points[i + 1], color, width);
  if (closed && points.size() > 2) line3d(points.back(), points.front(), color, width);
}

void OverlayCanvas::square(const glm::dvec2& c, double half_size, Rgba8 color) {
  const double h = half_size * scale_;
  quad({c.x - h, c.y - h}, {c.x + h, c.y - h}, {c.x + h, c.y + h}, {c.x - h, c.y + h}, color);
}

void OverlayCanvas::square3d(const glm::dvec3& center, double half_size, Rgba8 color) {
  if (auto p = projector_.project(center)) square(*p, half_size, color);
}

void OverlayCanvas::square_outline3d(const glm::dvec3& center, double half_size, Rgba8 color, double width) {
  const auto p = projector_.project(center);
  if (!p) return;
  const double h = half_size * scale_;
  const glm::dvec2 c = *p;
  line({c.x - h, c.y - h}, {c.x + h, c.y - h}, color, width);
  line({c.x + h, c.y - h}, {c.x + h, c.y + h}, color, width);
  line({c.x + h, c.y + h}, {c.x - h, c.y + h}, color, width);
  line({c.x - h, c.y + h}, {c.x - h, c.y - h}, color, width);
}

void OverlayCanvas::cross3d(const glm::dvec3& center, double half_size, Rgba8 color, double width) {
  const auto p = projector_.project(center);
  if (!p) return;
  const double h = half_size * scale_;
  line({p->x - h, p->y - h}, {p->x + h, p->y + h}, color, width);
  line({p->x - h, p->y + h}, {p->x + h, p->y - h}, color, width);
}

void OverlayCanvas::rect(double x0, double y0, double x1, double y1, Rgba8 color) {
  quad({x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}, color);
}

double OverlayCanvas::text_width(std::string_view text, double size) const {
  std::string s = printable(text);
  return stb_easy_font_width(s.data()) * size * scale_;
}

double OverlayCanvas::text(double x, double y, std::string_view text, Rgba8 color, double size) {
  std::string s = printable(text);
  if (s.empty()) return 0;
  // stb_easy_font's documented need is ~270 bytes per character; twice that never truncates.
  std::vector<EasyFontVertex> buffer(s.size() * 40 + 64);
  const int quads = stb_easy_font_print(0, 0, s.data(), nullptr, buffer.data(),
                                        static_cast<int>(buffer.size() * sizeof(EasyFontVertex)));
  const double k = size * scale_;
  for (int q = 0; q < quads; ++q) {
    const EasyFontVertex* v = &buffer[size_t(q) * 4];
    auto at = [&](int i) { return glm::dvec2(x + v[i].x * k, y + v[i].y * k); };
    quad(at(0), at(1), at(2), at(3), color);
  }
  return stb_easy_font_width(s.data()) * k;
}

}  // namespace flythrough
