// The tone mapper is compiled into the PBR programs (kToneMapFeatures): one renderer whose
// options change between frames (the viewer, an API user) must recompile them and draw each
// mapper as tone_map_to_srgb, the C++ reference, says.
#include "render/gl_context.h"
#include "render/render_target.h"
#include "render/scene_renderer.h"
#include "render/tone_map.h"
#include "scene_builders.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace flythrough::test {
namespace {

int to_byte(float v) { return static_cast<int>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); }

TEST(ToneMapRender, ChangingTheMapperBetweenFramesRecompilesThePrograms) {
  auto context = create_offscreen_context({});  // OSMesa
  ASSERT_TRUE(context) << context.error().message();
  Scene scene;
  // Emission (1.6, 0.5, 0.1): bright enough that every mapper gives a different red and green.
  add_draw(scene, add_primitive(scene, make_quad({1, 1}), add_material(scene, emissive_material({1.6f, 0.5f, 0.1f}))),
           glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, -3)));
  RendererOptions options;
  options.ambient = 0.0f;
  options.default_lighting.enabled_when_scene_has_none = false;
  auto renderer = SceneRenderer::create(**context, scene, options);
  ASSERT_TRUE(renderer) << renderer.error().message();
  RenderTargetDesc desc;
  desc.width = desc.height = 32;
  auto target = RenderTarget::create(**context, desc);
  ASSERT_TRUE(target) << target.error().message();
  const ViewCamera camera{{0, 0, 0}, {0, 0, -1}, {0, 1, 0}, 60.0};
  // Back to the first at the end: a program compiled for another mapper must not linger.
  for (ToneMapper mapper :
       {ToneMapper::PbrNeutral, ToneMapper::Aces, ToneMapper::Agx, ToneMapper::None, ToneMapper::PbrNeutral}) {
    SCOPED_TRACE("tone mapper " + std::to_string(static_cast<int>(mapper)));
    options.tone_mapper = mapper;
    renderer->set_options(options);
    ASSERT_TRUE(renderer->draw(*target, camera));
    auto pixels = target->read_rgba8();
    ASSERT_TRUE(pixels) << pixels.error().message();
    const Rgba8 center = pixel(*pixels, desc.width, 16, 16);
    const glm::vec3 expected = tone_map_to_srgb(mapper, {1.6f, 0.5f, 0.1f}, 1.0f);
    // 2 codes: half-float storage of the HDR value (~0.05% relative) plus 8-bit rounding, as the
    // emissive test of scene_render_test.cpp; the mappers differ here by 20 codes or more.
    EXPECT_LE(std::abs(center.r - to_byte(expected.x)), 2) << to_string(center);
    EXPECT_LE(std::abs(center.g - to_byte(expected.y)), 2) << to_string(center);
    EXPECT_LE(std::abs(center.b - to_byte(expected.z)), 2) << to_string(center);
  }
}

}  // namespace
}  // namespace flythrough::test
