// A tiny scene the render tests draw on every backend: a clear color and one flat-colored right
// triangle with corners (-0.8,-0.8), (0.8,-0.8), (-0.8,0.8) in clip space (the lower-left half of
// the target, so a row flip or a width/height swap moves it), plus helpers to look at the result.
//
//   TriangleScene scene = TriangleScene::create(ctx);   // ASSERT_TRUE(scene.ok()) << scene.error
//   target.bind();
//   scene.draw({1.0f, 0.25f, 0.0f, 1.0f});
//   auto image = target.read_rgba8();
//   Rgba8 p = pixel_at_ndc(*image, target.width(), target.height(), 0.3, -0.6);  // inside
#pragma once

#include "render/gl_context.h"
#include "render/gl_objects.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace flythrough::test {

struct Rgba8 {
  std::uint8_t r = 0, g = 0, b = 0, a = 0;
  friend bool operator==(const Rgba8&, const Rgba8&) = default;
};

std::string to_string(const Rgba8& p);

// Clear color of every test image: exactly representable in unorm8 (0 and 1 convert exactly).
inline constexpr std::array<float, 4> kClearColor{0.0f, 0.0f, 1.0f, 1.0f};

class TriangleScene {
 public:
  static TriangleScene create(GlContext& context);
  bool ok() const { return static_cast<bool>(program_); }
  std::string error;  // why create() failed; empty when ok()

  // clear(), then draw_only(color, z).
  void draw(const std::array<float, 4>& color, float z = 0.0f) const;
  // Clears color to kClearColor and depth to 1 (the far plane).
  void clear() const;
  // Draws the triangle at clip-space depth `z` in `color`, depth-tested (GL_LESS) and depth-writing.
  void draw_only(const std::array<float, 4>& color, float z) const;

 private:
  GlContext* context_ = nullptr;
  GlProgram program_;
  GlVertexArray vao_;
  GlBuffer vbo_;
  GLint color_location_ = -1;
  GLint z_location_ = -1;
};

// The pixel of a top-row-first RGBA8 image that contains clip-space point (x, y).
Rgba8 pixel_at_ndc(const std::vector<std::uint8_t>& rgba, int width, int height, double x, double y);
Rgba8 pixel(const std::vector<std::uint8_t>& rgba, int width, int px, int py);

// Color as unorm8 bytes, rounded to nearest.
Rgba8 to_rgba8(const std::array<float, 4>& color);

// Largest per-channel difference |a - b|.
int max_channel_difference(const Rgba8& a, const Rgba8& b);

}  // namespace flythrough::test
