// Scenes built in memory for the scene renderer's tests (no glTF files), and a one-call render of
// one into RGBA8 pixels with an optional PNG copy for a person to look at.
//
//   flythrough::Scene scene;
//   int mat = add_material(scene, emissive_material({1, 0, 0}));
//   add_draw(scene, add_primitive(scene, make_quad({1, 1}), mat), glm::mat4(1));
//   Frame frame = render_scene(ctx, scene, options, camera, 64, 64);  // ASSERT_TRUE(frame.ok()) << frame.error
//   Rgba8 center = frame.at(32, 32);
#pragma once

#include "render/gl_context.h"
#include "render/scene_renderer.h"
#include "scene/scene.h"
#include "triangle_scene.h"

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace flythrough::test {

// A quad in the XY plane at z = 0, x in [-half.x, half.x], y in [-half.y, half.y], normal +Z and
// counter-clockwise seen from +Z; TEXCOORD_0 (0, 0) at the top-left corner (-x, +y), glTF style.
Primitive make_quad(glm::vec2 half);
// The cube [-half, half]^3, 24 vertices with outward face normals, counter-clockwise from outside.
Primitive make_cube(float half);

// An unlit-looking material: black base color, no metal, the given emission.
Material emissive_material(glm::vec3 emissive);
// A white dielectric (metallic 0, roughness `roughness`).
Material matte_material(glm::vec3 base_color, float roughness = 1.0f);

int add_material(Scene& scene, const Material& material);
// Adds the primitive with `material` and returns its index.
int add_primitive(Scene& scene, Primitive primitive, int material);
// Places a primitive; flips_winding comes from the sign of the determinant.
void add_draw(Scene& scene, int primitive, const glm::mat4& world);
// A 1-image, 1-texture setup: returns the texture index.
int add_texture(Scene& scene, int width, int height, std::vector<std::uint8_t> rgba8, const Sampler& sampler);

struct Frame {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;  // top row first
  SceneRenderer::Stats stats;
  std::string error;  // set when something failed
  bool ok() const { return error.empty(); }
  Rgba8 at(int x, int y) const { return pixel(rgba, width, x, y); }
};

// Creates a renderer for `scene`, draws one frame into a new `width` x `height` target with
// `samples` MSAA and reads it back. When the environment variable FLYTHROUGH_TEST_IMAGE_DIR is
// set and `name` is not empty, also writes <dir>/<name>.png.
Frame render_scene(GlContext& context, const Scene& scene, const RendererOptions& options, const ViewCamera& camera,
                   int width, int height, int samples = 0, const std::string& name = {});

// Writes `frame` as <FLYTHROUGH_TEST_IMAGE_DIR>/<name>.png when that variable is set.
void maybe_save(const Frame& frame, const std::string& name);

}  // namespace flythrough::test
