// Image-based lighting through the renderer (OSMesa): a constant environment lights a matte quad
// with exactly albedo * L plus the split-sum specular L * (F0 * A + B) (the BRDF table's entry),
// the environment drawn as the background shows L tone mapped, rotation turns the background,
// the intensity scales the light, and radiance over the half-float maximum is white, not NaN.
// Closed forms; the C++ tone mapper is the reference.
#include "render/environment_light.h"
#include "render/environment_map.h"
#include "render/scene_renderer.h"
#include "render/tone_map.h"
#include "osmesa_fixture.h"
#include "scene_builders.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <utility>

namespace flythrough::test {
namespace {

using EnvironmentRenderTest = OsmesaContextTest;

HdrImage filled(int width, const std::function<glm::vec3(glm::vec3)>& radiance) {
  HdrImage image{width, width / 2, {}};
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const glm::vec3 c = radiance(equirect_direction({(x + 0.5f) / image.width, (y + 0.5f) / image.height}));
      image.rgb.insert(image.rgb.end(), {c.x, c.y, c.z});
    }
  return image;
}

std::shared_ptr<const PrefilteredEnvironment> prefiltered(const HdrImage& image) {
  return std::make_shared<const PrefilteredEnvironment>(prefilter_environment(image, {.width = 128, .levels = 5}));
}

int byte_of(float v) { return int(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); }

// Largest channel difference between a pixel and the display value of `linear`.
int off_by(const Rgba8& p, glm::vec3 linear) {
  const glm::vec3 d = tone_map_to_srgb(ToneMapper::PbrNeutral, linear, 1.0f);
  return std::max({std::abs(p.r - byte_of(d.x)), std::abs(p.g - byte_of(d.y)), std::abs(p.b - byte_of(d.z))});
}

// A matte quad (base color 0.8, roughness 1) facing the camera under constant radiance L = 0.5:
// diffuse 0.8 * E / pi = 0.8 L, specular L (0.04 A + B) with (A, B) the table's entry at
// n.v = 1, roughness 1 (its last texel: clamp to edge). Tolerance 3 codes: RGB16F storage of L and
// the table (~0.05 %), SH quadrature (~0.1 %), 8-bit rounding.
TEST_F(EnvironmentRenderTest, ConstantEnvironmentLightsAMatteQuadInClosedForm) {
  Scene scene;
  add_draw(scene, add_primitive(scene, make_quad({4, 4}), add_material(scene, matte_material(glm::vec3(0.8f)))),
           glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, -2)));
  RendererOptions options;
  options.environment = prefiltered(filled(128, [](glm::vec3) { return glm::vec3(0.5f); }));
  const ViewCamera camera{{0, 0, 0}, {0, 0, -1}, {0, 1, 0}, 30.0};
  const Frame frame = render_scene(*context_, scene, options, camera, 32, 32, 0, "environment_constant");
  ASSERT_TRUE(frame.ok()) << frame.error;
  const float last = (kBrdfTableSize - 0.5f) / kBrdfTableSize;
  const glm::vec2 ab = integrate_specular_brdf(last, last, kBrdfTableSamples);
  const glm::vec3 expected(0.5f * (0.8f + 0.04f * ab.x + ab.y));
  EXPECT_LE(off_by(frame.at(16, 16), expected), 3) << "center " << int(frame.at(16, 16).r);
  // Half the intensity, half the light.
  options.environment_options.intensity = 0.5f;
  const Frame dim = render_scene(*context_, scene, options, camera, 32, 32);
  ASSERT_TRUE(dim.ok()) << dim.error;
  EXPECT_LE(off_by(dim.at(16, 16), expected * 0.5f), 3);
}

// The environment as the background: +X red, everything else black. Looking down +X the center
// is red; with the environment turned 90 degrees (+X's light now comes from -Z), looking down -Z
// shows it. Tolerance: red over 200 where the red is, 0 where it is not; green up to 40 (PBR
// Neutral desaturates a saturated 1.0 to G = sRGB(0.0156) = 34).
TEST_F(EnvironmentRenderTest, BackgroundShowsTheEnvironmentTurnedByTheRotation) {
  Scene scene;  // nothing to draw: only the background
  RendererOptions options;
  options.environment =
      prefiltered(filled(256, [](glm::vec3 d) { return glm::vec3(d.x > 0.9f ? 1.0f : 0.0f, 0.0f, 0.0f); }));
  options.environment_options.background = EnvironmentBackground::Environment;
  const ViewCamera toward_x{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 20.0};
  const ViewCamera toward_minus_z{{0, 0, 0}, {0, 0, -1}, {0, 1, 0}, 20.0};
  const Frame plain = render_scene(*context_, scene, options, toward_x, 32, 32, 0, "environment_background");
  ASSERT_TRUE(plain.ok()) << plain.error;
  EXPECT_GT(plain.at(16, 16).r, 200);
  EXPECT_LE(plain.at(16, 16).g, 40);
  const Frame away = render_scene(*context_, scene, options, toward_minus_z, 32, 32);
  EXPECT_EQ(away.at(16, 16).r, 0);
  options.environment_options.rotation_deg = 90.0f;
  const Frame turned = render_scene(*context_, scene, options, toward_minus_z, 32, 32, 0, "environment_turned");
  ASSERT_TRUE(turned.ok()) << turned.error;
  EXPECT_GT(turned.at(16, 16).r, 200);
}

// A captured sun is brighter than a half float (65504): such texels must show as the brightest
// white, not as +inf, which the tone mapper turns into a black NaN. A constant 1e5 environment:
// the background and a mirror-like quad reflecting it are white (PBR Neutral maps 65504 to 255).
TEST_F(EnvironmentRenderTest, RadianceOverTheHalfFloatMaximumStaysWhite) {
  Scene scene;
  Material mirror = matte_material(glm::vec3(1.0f), 0.0f);
  mirror.metallic_factor = 1.0f;
  add_draw(scene, add_primitive(scene, make_quad({1, 1}), add_material(scene, mirror)),
           glm::translate(glm::mat4(1.0f), glm::vec3(0.5f, 0, -2)));
  RendererOptions options;
  options.environment = prefiltered(filled(128, [](glm::vec3) { return glm::vec3(1e5f); }));
  options.environment_options.background = EnvironmentBackground::Environment;
  const ViewCamera camera{{0, 0, 0}, {0, 0, -1}, {0, 1, 0}, 40.0};
  const Frame frame = render_scene(*context_, scene, options, camera, 32, 32, 0, "environment_sun");
  ASSERT_TRUE(frame.ok()) << frame.error;
  for (const auto& [x, y] : {std::pair{4, 16}, std::pair{24, 16}}) {  // background, the mirror quad
    const Rgba8 p = frame.at(x, y);
    EXPECT_EQ(std::min({p.r, p.g, p.b}), 255)
        << x << "," << y << ": " << int(p.r) << " " << int(p.g) << " " << int(p.b);
  }
}

// The environment's sun casts a shadow. A matte floor (y = 0) and a cube floating over its middle,
// a sky of 0.1 with a 1-degree sun of 1e3 at the zenith (irradiance 0.96, three times the sky's); the camera looks down at the floor's
// middle, where the cube's shadow falls (the cube itself hides another part of the floor).
// Extracted (threshold 10): the shadowed middle is lit by the clamped map alone, so it matches a
// render of the clamped map with no sun; the lit floor to the left matches the unextracted map's
// (the sun in the maps, no shadow). Tolerances: 2 codes in the shadow (the PCF kernel's edge is
// 0.25 units away); 4 codes on the lit floor (a delta light against the 1-degree disc blurred into
// the irradiance map's 5.6-degree texels and the GGX chain: 1-2 codes measured).
TEST_F(EnvironmentRenderTest, TheExtractedSunCastsAShadowAndLightsAsTheMapDid) {
  const glm::vec3 sun_direction = glm::normalize(glm::vec3(0.5f, 1.0f, 0.0f));
  Scene scene;
  const int matte = add_material(scene, matte_material(glm::vec3(0.8f)));
  add_draw(scene, add_primitive(scene, make_quad({3, 3}), matte),
           glm::rotate(glm::mat4(1.0f), glm::radians(-90.0f), glm::vec3(1, 0, 0)));
  add_draw(scene, add_primitive(scene, make_cube(0.25f), matte), glm::translate(glm::mat4(1.0f), glm::vec3(0, 1, 0)));
  const auto sky = [&](float sun) {
    return filled(512, [&](glm::vec3 d) {
      return glm::vec3(glm::dot(d, sun_direction) > std::cos(glm::radians(1.0f)) ? sun : 0.1f);
    });
  };
  RendererOptions options;
  options.environment = std::make_shared<const PrefilteredEnvironment>(
      prefilter_environment(sky(1e3f), {.width = 128, .levels = 5, .sun_threshold = 10.0f}));
  ASSERT_TRUE(options.environment->sun.has_value());
  const ViewCamera camera{{0, 4, 3}, glm::normalize(glm::vec3(0, -4, -3)), {0, 1, 0}, 40.0};
  options.shadows.enabled = true;
  const Frame with_sun = render_scene(*context_, scene, options, camera, 64, 64, 0, "environment_sun_shadow");
  ASSERT_TRUE(with_sun.ok()) << with_sun.error;
  options.environment = prefiltered(sky(10.0f));  // the clamped map, no sun
  const Frame clamped = render_scene(*context_, scene, options, camera, 64, 64);
  options.environment = prefiltered(sky(1e3f));  // the sun left in the maps
  const Frame kept = render_scene(*context_, scene, options, camera, 64, 64, 0, "environment_sun_kept");
  ASSERT_TRUE(clamped.ok() && kept.ok()) << clamped.error << kept.error;
  const auto channel_gap = [](Rgba8 a, Rgba8 b) {
    return std::max({std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b)});
  };
  const Rgba8 shadow = with_sun.at(23, 32), lit = with_sun.at(44, 32);
  EXPECT_LE(channel_gap(shadow, clamped.at(23, 32)), 2) << int(shadow.r) << " vs " << int(clamped.at(23, 32).r);
  EXPECT_LE(channel_gap(lit, kept.at(44, 32)), 4) << int(lit.r) << " vs " << int(kept.at(44, 32).r);
  EXPECT_GT(lit.r, shadow.r + 60) << "lit " << int(lit.r) << ", shadow " << int(shadow.r);
  EXPECT_GT(kept.at(23, 32).r, shadow.r + 60);  // the sun left in the maps casts no shadow
}

// A sun straight overhead lights the floor around the cube's shadow. Surfaces the light meets
// head-on get no slope bias, and before shadows.glsl's lightward offset rows of this floor came
// out shadowed (stripes of 58 where 111 is lit). The scene above with a 3e3 sun (0.7 degrees: the
// 512 x 256 map's top row) at the zenith: outside the region of the cube and its shadow
// (x 20..44, y 14..40), every pixel matches the frame of the sun kept in the maps, which casts no
// shadow, within the 4 codes above; under the cube it is dark.
TEST_F(EnvironmentRenderTest, ASunAtTheZenithLightsTheFloor) {
  Scene scene;
  const int matte = add_material(scene, matte_material(glm::vec3(0.8f)));
  add_draw(scene, add_primitive(scene, make_quad({3, 3}), matte),
           glm::rotate(glm::mat4(1.0f), glm::radians(-90.0f), glm::vec3(1, 0, 0)));
  add_draw(scene, add_primitive(scene, make_cube(0.25f), matte), glm::translate(glm::mat4(1.0f), glm::vec3(0, 1, 0)));
  const HdrImage sky =
      filled(512, [](glm::vec3 d) { return glm::vec3(d.y > std::cos(glm::radians(1.0f)) ? 3e3f : 0.1f); });
  RendererOptions options;
  options.shadows.enabled = true;
  options.environment = std::make_shared<const PrefilteredEnvironment>(
      prefilter_environment(sky, {.width = 128, .levels = 5, .sun_threshold = 10.0f}));
  const ViewCamera camera{{0, 4, 3}, glm::normalize(glm::vec3(0, -4, -3)), {0, 1, 0}, 40.0};
  const Frame with_sun = render_scene(*context_, scene, options, camera, 64, 64, 0, "environment_sun_zenith");
  options.environment = prefiltered(sky);
  const Frame kept = render_scene(*context_, scene, options, camera, 64, 64);
  ASSERT_TRUE(with_sun.ok() && kept.ok()) << with_sun.error << kept.error;
  int off = 0, first_x = -1, first_y = -1;
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      if (x >= 20 && x <= 44 && y >= 14 && y <= 40) continue;
      const Rgba8 a = with_sun.at(x, y), b = kept.at(x, y);
      if (std::max({std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b)}) <= 4) continue;
      if (off++ == 0) first_x = x, first_y = y;
    }
  EXPECT_EQ(off, 0) << "first at (" << first_x << ", " << first_y << "): " << int(with_sun.at(first_x, first_y).r)
                    << " vs unshadowed " << int(kept.at(first_x, first_y).r);
  EXPECT_LT(with_sun.at(32, 32).r + 60, kept.at(32, 32).r);  // the cube's shadow, straight below it
}

// With an environment the default key light is off (it replaces it); scene lights stay.
TEST(EnvironmentLighting, ReplacesTheDefaultKeyLightOnly) {
  DefaultLighting lighting;
  EXPECT_TRUE(default_lighting_beside(lighting, false).enabled_when_scene_has_none);
  EXPECT_FALSE(default_lighting_beside(lighting, true).enabled_when_scene_has_none);
}

}  // namespace
}  // namespace flythrough::test
