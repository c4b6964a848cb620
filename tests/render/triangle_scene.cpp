#include "triangle_scene.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace flythrough::test {

namespace {

constexpr const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec2 position;
uniform float z;
void main() { gl_Position = vec4(position, z, 1.0); }
)";

constexpr const char* kFragmentShader = R"(#version 330 core
uniform vec4 color;
out vec4 frag_color;
void main() { frag_color = color; }
)";

constexpr std::array<float, 6> kCorners{-0.8f, -0.8f, 0.8f, -0.8f, -0.8f, 0.8f};

}  // namespace

std::string to_string(const Rgba8& p) {
  // Appended piecewise: GCC 12 warns falsely (-Wrestrict) on "literal" + std::string.
  std::string s = "(";
  s += std::to_string(p.r);
  s += ", ";
  s += std::to_string(p.g);
  s += ", ";
  s += std::to_string(p.b);
  s += ", ";
  s += std::to_string(p.a);
  s += ")";
  return s;
}

TriangleScene TriangleScene::create(GlContext& context) {
  TriangleScene scene;
  scene.context_ = &context;
  const ShaderStage stages[] = {{GL_VERTEX_SHADER, kVertexShader}, {GL_FRAGMENT_SHADER, kFragmentShader}};
  Result<GlProgram> program = build_program(context, "triangle", stages);
  if (!program) {
    scene.error = program.error().message();
    return scene;
  }
  scene.program_ = std::move(*program);
  scene.color_location_ = scene.program_.uniform_location("color");
  scene.z_location_ = scene.program_.uniform_location("z");
  const GladGLContext& gl = context.gl();
  scene.vao_ = GlVertexArray(context);
  scene.vbo_ = GlBuffer(context);
  gl.BindVertexArray(scene.vao_.id());
  gl.BindBuffer(GL_ARRAY_BUFFER, scene.vbo_.id());
  gl.BufferData(GL_ARRAY_BUFFER, sizeof kCorners, kCorners.data(), GL_STATIC_DRAW);
  gl.EnableVertexAttribArray(0);
  gl.VertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 2 * sizeof(float), nullptr);
  gl.BindVertexArray(0);
  gl.BindBuffer(GL_ARRAY_BUFFER, 0);
  return scene;
}

void TriangleScene::draw(const std::array<float, 4>& color, float z) const {
  clear();
  draw_only(color, z);
}

void TriangleScene::clear() const {
  if (!context_->make_current()) return;
  const GladGLContext& gl = context_->gl();
  gl.ClearColor(kClearColor[0], kClearColor[1], kClearColor[2], kClearColor[3]);
  gl.ClearDepth(1.0);
  gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

void TriangleScene::draw_only(const std::array<float, 4>& color, float z) const {
  if (!context_->make_current()) return;
  const GladGLContext& gl = context_->gl();
  gl.Enable(GL_DEPTH_TEST);  // also what makes the draw write depth
  gl.DepthFunc(GL_LESS);
  gl.UseProgram(program_.id());
  gl.Uniform4f(color_location_, color[0], color[1], color[2], color[3]);
  gl.Uniform1f(z_location_, z);
  gl.BindVertexArray(vao_.id());
  gl.DrawArrays(GL_TRIANGLES, 0, 3);
  gl.BindVertexArray(0);
  gl.UseProgram(0);
}

Rgba8 pixel(const std::vector<std::uint8_t>& rgba, int width, int px, int py) {
  const std::size_t i = (static_cast<std::size_t>(py) * width + px) * 4;
  return {rgba[i], rgba[i + 1], rgba[i + 2], rgba[i + 3]};
}

Rgba8 pixel_at_ndc(const std::vector<std::uint8_t>& rgba, int width, int height, double x, double y) {
  const int px = std::clamp(static_cast<int>(std::floor((x + 1.0) / 2.0 * width)), 0, width - 1);
  const int py = std::clamp(static_cast<int>(std::floor((1.0 - y) / 2.0 * height)), 0, height - 1);
  return pixel(rgba, width, px, py);
}

Rgba8 to_rgba8(const std::array<float, 4>& c) {
  auto u8 = [](float f) { return static_cast<std::uint8_t>(std::lround(std::clamp(f, 0.0f, 1.0f) * 255.0f)); };
  return {u8(c[0]), u8(c[1]), u8(c[2]), u8(c[3])};
}

int max_channel_difference(const Rgba8& a, const Rgba8& b) {
  return std::max({std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b), std::abs(a.a - b.a)});
}

}  // namespace flythrough::test
