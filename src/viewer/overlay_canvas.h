// OverlayCanvas: the overlay and HUD as a list of 2D triangles in framebuffer pixels, built on the CPU
// with no GL: lines of a given width (world lines clipped at the near plane and projected by a
// ScreenProjector), filled squares and rectangles, and text in stb_easy_font's bitmap font (Debian
// libstb-dev). OverlayRenderer (render/overlay_renderer.h) draws the list in one call.
//
//   OverlayCanvas canvas(projector, /*pixel_scale=*/1.0);
//   canvas.line3d(a, b, kCyan, 2);
//   canvas.text(10, 10, "t 12.5 s", kWhite, 2);
//   renderer.draw(canvas.triangles(), width, height);
#pragma once

#include "render/overlay_vertex.h"
#include "viewer/screen_projection.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <cstdint>
#include <string_view>
#include <vector>

namespace flythrough {

class OverlayCanvas {
 public:
  // `pixel_scale` multiplies every width, size and text scale (the window's content scale on HiDPI).
  OverlayCanvas(const ScreenProjector& projector, double pixel_scale = 1.0);

  const ScreenProjector& projector() const { return projector_; }
  double pixel_scale() const { return scale_; }
  const std::vector<OverlayVertex>& triangles() const { return triangles_; }

  void line(const glm::dvec2& a, const glm::dvec2& b, Rgba8 color, double width);
  void line3d(const glm::dvec3& a, const glm::dvec3& b, Rgba8 color, double width);
  void polyline3d(const std::vector<glm::dvec3>& points, Rgba8 color, double width, bool closed = false);
  void square(const glm::dvec2& center, double half_size, Rgba8 color);
  void square3d(const glm::dvec3& center, double half_size, Rgba8 color);  // nothing if behind
  void square_outline3d(const glm::dvec3& center, double half_size, Rgba8 color, double width);
  void cross3d(const glm::dvec3& center, double half_size, Rgba8 color, double width);
  void rect(double x0, double y0, double x1, double y1, Rgba8 color);
  // Text with its top-left corner at (x, y); `size` is pixels per font unit (a capital is 7 units
  // tall, a line 12). Printable ASCII only; other bytes show as '?'. Returns the width drawn.
  double text(double x, double y, std::string_view text, Rgba8 color, double size);

  // Width and height of text in pixels at `size` (times pixel_scale, like text()).
  double text_width(std::string_view text, double size) const;
  double line_height(double size) const { return 12 * size * scale_; }

 private:
  void quad(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c, const glm::dvec2& d, Rgba8 color);

  ScreenProjector projector_;
  double scale_;
  std::vector<OverlayVertex> triangles_;
};

}  // namespace flythrough
