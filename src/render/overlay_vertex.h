// OverlayVertex: one corner of a 2D overlay triangle (framebuffer pixels, y down, a straight-alpha
// display color), the format OverlayRenderer (overlay_renderer.h) draws and the viewer's GL-free
// OverlayCanvas builds. Plain data, no GL, so code that only builds overlays needs no GL headers.
//
//   std::vector<OverlayVertex> triangles = {{0, 0, kWhite}, {10, 0, kWhite}, {0, 10, kWhite}};
//   overlay.draw(triangles, width, height);
#pragma once

#include <cstdint>

namespace flythrough {

// A display (sRGB-encoded) color with straight alpha, as the target already holds display values.
struct Rgba8 {
  std::uint8_t r = 255, g = 255, b = 255, a = 255;
};

struct OverlayVertex {
  float x = 0, y = 0;  // framebuffer pixels, y down
  Rgba8 color;
};

}  // namespace flythrough
