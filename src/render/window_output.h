// Window output: the two GL steps between a RenderTarget and a window's default framebuffer
// (framebuffer 0, which a windowed GlContext such as the viewer's GlfwWindow has and the offscreen
// backends do not): copying a finished frame onto it, and reading back what it shows for a screenshot.
//
//   target.resolve();
//   blit_to_default_framebuffer(target);           // the window now holds the frame (before swapping)
//   Result<Image> shot = read_default_framebuffer(window, target.width(), target.height());
//   window.swap_buffers();
#pragma once

#include "base/error.h"
#include "image/image.h"
#include "render/gl_context.h"
#include "render/render_target.h"

namespace flythrough {

// Copies the target's resolved color (current after resolve()) 1:1 into the lower-left
// width() x height() of its context's default framebuffer; leaves GL_FRAMEBUFFER = 0 bound.
void blit_to_default_framebuffer(RenderTarget& target);

// The lower-left width x height pixels of the default framebuffer's back buffer as RGB8, top row
// first. Fails with "reading the window failed: GL_..." when GL reports an error.
Result<Image> read_default_framebuffer(GlContext& context, int width, int height);

}  // namespace flythrough
