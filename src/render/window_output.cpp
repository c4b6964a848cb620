#include "render/window_output.h"

#include "render/gl_objects.h"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace flythrough {

void blit_to_default_framebuffer(RenderTarget& target) {
  if (!target.context().make_current()) return;
  const GladGLContext& gl = target.context().gl();
  const int width = target.width(), height = target.height();
  gl.BindFramebuffer(GL_READ_FRAMEBUFFER, target.resolved_framebuffer());
  gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
  gl.BlitFramebuffer(0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
}

Result<Image> read_default_framebuffer(GlContext& context, int width, int height) {
  if (Status current = context.make_current(); !current)
    return fail("", "", "reading the window failed: " + current.error().message());
  const GladGLContext& gl = context.gl();
  Image image = make_image(width, height, 3);
  gl.BindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  gl.ReadBuffer(GL_BACK);
  gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
  std::vector<std::uint8_t> rows(image.pixels.size());
  gl.ReadPixels(0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, rows.data());
  const GLenum status = gl.GetError();
  if (status != GL_NO_ERROR) return fail("", "", "reading the window failed: " + gl_error_name(status));
  const std::size_t stride = std::size_t(width) * 3;
  for (int y = 0; y < height; ++y)  // GL rows start at the bottom, image rows at the top
    std::copy_n(rows.data() + std::size_t(height - 1 - y) * stride, stride,
                image.pixels.data() + std::size_t(y) * stride);
  return image;
}

}  // namespace flythrough
