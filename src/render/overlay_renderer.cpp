#include "render/overlay_renderer.h"

#include <cstddef>

namespace flythrough {

namespace {

constexpr const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec2 pixel;
layout(location = 1) in vec4 color;
uniform vec2 viewport;
out vec4 v_color;
void main() {
  v_color = color;
  gl_Position = vec4(pixel.x * 2.0 / viewport.x - 1.0, 1.0 - pixel.y * 2.0 / viewport.y, 0.0, 1.0);
}
)";

constexpr const char* kFragmentShader = R"(#version 330 core
in vec4 v_color;
out vec4 frag_color;
void main() { frag_color = v_color; }
)";

}  // namespace

OverlayRenderer::OverlayRenderer(GlContext& context, GlProgram program, GlVertexArray vao, GlBuffer vbo)
    : context_(&context),
      program_(std::move(program)),
      vao_(std::move(vao)),
      vbo_(std::move(vbo)),
      viewport_location_(program_.uniform_location("viewport")) {}

Result<OverlayRenderer> OverlayRenderer::create(GlContext& context) {
  const ShaderStage stages[] = {{GL_VERTEX_SHADER, kVertexShader}, {GL_FRAGMENT_SHADER, kFragmentShader}};
  auto program = build_program(context, "overlay", stages);
  if (!program) return fail(program.error());
  GlVertexArray vao(context);
  GlBuffer vbo(context);
  const GladGLContext& gl = context.gl();
  gl.BindVertexArray(vao.id());
  gl.BindBuffer(GL_ARRAY_BUFFER, vbo.id());
  gl.EnableVertexAttribArray(0);
  gl.VertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, sizeof(OverlayVertex),
                         reinterpret_cast<const void*>(offsetof(OverlayVertex, x)));
  gl.EnableVertexAttribArray(1);
  gl.VertexAttribPointer(1, 4, GL_UNSIGNED_BYTE, GL_TRUE, sizeof(OverlayVertex),
                         reinterpret_cast<const void*>(offsetof(OverlayVertex, color)));
  gl.BindVertexArray(0);
  gl.BindBuffer(GL_ARRAY_BUFFER, 0);
  const GLenum status = gl.GetError();
  if (status != GL_NO_ERROR) return fail("", "", "overlay: vertex setup failed: " + gl_error_name(status));
  return OverlayRenderer(context, std::move(*program), std::move(vao), std::move(vbo));
}

void OverlayRenderer::draw(std::span<const OverlayVertex> triangles, int width, int height) {
  if (triangles.empty() || width <= 0 || height <= 0) return;
  if (!context_->make_current()) return;
  const GladGLContext& gl = context_->gl();
  gl.Viewport(0, 0, width, height);
  gl.Disable(GL_DEPTH_TEST);
  gl.Disable(GL_CULL_FACE);
  gl.Enable(GL_BLEND);
  // Straight alpha over the frame; destination alpha stays opaque.
  gl.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  gl.UseProgram(program_.id());
  gl.Uniform2f(viewport_location_, float(width), float(height));
  gl.BindVertexArray(vao_.id());
  gl.BindBuffer(GL_ARRAY_BUFFER, vbo_.id());
  gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(triangles.size_bytes()), triangles.data(), GL_STREAM_DRAW);
  gl.DrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(triangles.size()));
  gl.BindBuffer(GL_ARRAY_BUFFER, 0);
  gl.BindVertexArray(0);
  gl.UseProgram(0);
  gl.Disable(GL_BLEND);
}

}  // namespace flythrough
