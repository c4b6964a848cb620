// OverlayRenderer: draws 2D overlay triangles (OverlayVertex: framebuffer pixels, straight-alpha
// display colors; the viewer's OverlayCanvas builds them) over whatever framebuffer is bound,
// alpha-blended, in one draw call. Through context.gl() like the rest of the GL code.
//
//   auto overlay = OverlayRenderer::create(window);
//   target.bind();
//   overlay->draw(canvas.triangles(), target.width(), target.height());
#pragma once

#include "base/error.h"
#include "render/gl_context.h"
#include "render/gl_objects.h"
#include "render/overlay_vertex.h"

#include <span>

namespace flythrough {

class OverlayRenderer {
 public:
  static Result<OverlayRenderer> create(GlContext& context);

  // Sets the viewport to width x height and draws; leaves blending off, program 0 and vertex
  // array 0 bound, as SceneRenderer leaves them.
  void draw(std::span<const OverlayVertex> triangles, int width, int height);

 private:
  OverlayRenderer(GlContext& context, GlProgram program, GlVertexArray vao, GlBuffer vbo);

  GlContext* context_;
  GlProgram program_;
  GlVertexArray vao_;
  GlBuffer vbo_;
  GLint viewport_location_ = -1;
};

}  // namespace flythrough
