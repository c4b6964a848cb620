// The scene renderer through OSMesa (llvmpipe): silhouettes where the camera math puts them, tone
// mapped colors equal to the C++ reference (tone_map.h), alpha modes, transparent output with
// straight alpha, face culling and the negative-scale winding flip, light range and cone windows,
// textures with KHR_texture_transform, and the default scene and sample models not coming out empty.
// Scenes are built in memory (scene_builders.h) at 64x64 to 160x90 so the suite takes seconds.
// Set FLYTHROUGH_TEST_IMAGE_DIR=/some/dir to get every rendered frame as a PNG there.
#include "render/camera_view.h"
#include "render/embedded_shaders.h"
#include "render/gl_context.h"
#include "render/render_target.h"
#include "render/scene_renderer.h"
#include "render/tone_map.h"
#include "scene/load_scene.h"
#include "scene_builders.h"

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <memory>
#include <random>
#include <set>
#include <string>
#include <vector>

namespace flythrough::test {
namespace {

constexpr double kPi = 3.14159265358979323846;

class SceneRenderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    auto r = create_offscreen_context({});  // OSMesa
    ASSERT_TRUE(r) << r.error().message();
    context_ = std::move(*r);
  }
  std::unique_ptr<GlContext> context_;
};

// Options whose output is predictable in closed form: no fill light, no default key light.
RendererOptions dark_options() {
  RendererOptions o;
  o.ambient = 0.0f;
  o.default_lighting.enabled_when_scene_has_none = false;
  return o;
}

// A color in [0, 1] as the byte the renderer writes (round to nearest).
int to_byte(float v) { return static_cast<int>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); }

Rgba8 expected_display(ToneMapper mapper, glm::vec3 linear, float exposure, int alpha = 255) {
  const glm::vec3 d = tone_map_to_srgb(mapper, linear, exposure);
  return {static_cast<std::uint8_t>(to_byte(d.x)), static_cast<std::uint8_t>(to_byte(d.y)),
          static_cast<std::uint8_t>(to_byte(d.z)), static_cast<std::uint8_t>(alpha)};
}

int max_rgb_difference(const Rgba8& a, const Rgba8& b) {
  return std::max({std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b)});
}

// ---------------------------------------------------------------------------------------------
// (1) Silhouette of a cube against the closed-form projection of its corners.

struct Point2 {
  double x, y;
};

double cross2(const Point2& o, const Point2& a, const Point2& b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

// Convex hull, counter-clockwise in a y-up frame (Andrew's monotone chain).
std::vector<Point2> convex_hull(std::vector<Point2> p) {
  std::sort(p.begin(), p.end(),
            [](const Point2& a, const Point2& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  std::vector<Point2> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross2(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross2(h[k - 2], h[k - 1], p[i - 1]) <= 0) --k;
    h[k++] = p[i - 1];
  }
  h.resize(k - 1);
  return h;
}

// Signed distance from q to the boundary of a convex CCW polygon: > 0 inside.
double signed_distance(const std::vector<Point2>& poly, const Point2& q) {
  double inside = std::numeric_limits<double>::infinity();
  double nearest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Point2& a = poly[i];
    const Point2& b = poly[(i + 1) % poly.size()];
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    inside = std::min(inside, cross2(a, b, q) / len);  // distance to the edge's line, + on the left
    const double t = std::clamp(((q.x - a.x) * (b.x - a.x) + (q.y - a.y) * (b.y - a.y)) / (len * len), 0.0, 1.0);
    nearest = std::min(nearest, std::hypot(q.x - (a.x + t * (b.x - a.x)), q.y - (a.y + t * (b.y - a.y))));
  }
  return inside >= 0 ? inside : -nearest;
}

struct SilhouettePose {
  const char* name;
  glm::dvec3 eye, forward, right, up;  // an orthonormal camera frame, written out by hand
};

TEST_F(SceneRenderTest, CubeSilhouetteMatchesClosedFormProjection) {
  const int width = 160, height = 90;
  const double fov_y_deg = 50.0;
  const glm::dvec3 center(0.3, -0.2, -2.0);
  Scene scene;
  add_draw(scene, add_primitive(scene, make_cube(0.5f), add_material(scene, emissive_material({1, 1, 1}))),
           glm::translate(glm::mat4(1.0f), glm::vec3(center)));
  // Off-axis views, so three faces show and the outline is a hexagon, not the front square.
  const SilhouettePose poses[] = {
      {"looking -Z", {0.9, 0.7, 2.5}, {0, 0, -1}, {1, 0, 0}, {0, 1, 0}},
      {"looking -X", {3.0, 0.5, -1.4}, {-1, 0, 0}, {0, 0, -1}, {0, 1, 0}},
  };
  for (const SilhouettePose& pose : poses) {
    for (bool reversed : {true, false}) {
      SCOPED_TRACE(std::string(pose.name) + (reversed ? ", reversed-Z" : ", standard depth"));
      RendererOptions options = dark_options();
      options.transparent = true;  // coverage is alpha: 0 or 255 without MSAA
      options.reversed_z = reversed;
      const ViewCamera camera{pose.eye, pose.forward, pose.up, fov_y_deg};
      const Frame frame = render_scene(*context_, scene, options, camera, width, height, 0,
                                       std::string("silhouette_") + (pose.forward.x < 0 ? "x" : "z"));
      ASSERT_TRUE(frame.ok()) << frame.error;

      // Pinhole projection in pixels (x right, y up from the bottom row): f = 1 / tan(fov_y / 2).
      const double f = 1.0 / std::tan(fov_y_deg * kPi / 360.0);
      std::vector<Point2> corners;
      for (int c = 0; c < 8; ++c) {
        const glm::dvec3 p = center + 0.5 * glm::dvec3((c & 1) ? 1 : -1, (c & 2) ? 1 : -1, (c & 4) ? 1 : -1);
        const glm::dvec3 d = p - pose.eye;
        const double depth = glm::dot(d, pose.forward);
        ASSERT_GT(depth, 0.0);
        corners.push_back({width / 2.0 * (1.0 + f * height / width * glm::dot(d, pose.right) / depth),
                           height / 2.0 * (1.0 + f * glm::dot(d, pose.up) / depth)});
      }
      const std::vector<Point2> hull = convex_hull(corners);
      ASSERT_GE(hull.size(), 6u) << "the pose must show three faces";
      int covered = 0, expected_covered = 0, disagreements_far_from_edge = 0;
      for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
          // Row y of the image (top first) is pixel row height - 1 - y from the bottom.
          const double d = signed_distance(hull, {x + 0.5, height - 1 - y + 0.5});
          const bool is_covered = frame.at(x, y).a >= 128;
          covered += is_covered;
          expected_covered += d > 0;
          // Tolerance 1 px: rasterization covers a pixel whose center is inside; only pixels
          // within a pixel of the outline may go either way (rounding of clip coordinates).
          if (is_covered != (d > 0) && std::abs(d) > 1.0) {
            ++disagreements_far_from_edge;
            if (disagreements_far_from_edge <= 5) {
              ADD_FAILURE() << "pixel (" << x << ", " << y << ") covered=" << is_covered << " but is " << d
                            << " px from the outline";
            }
          }
        }
      }
      EXPECT_EQ(disagreements_far_from_edge, 0);
      EXPECT_GT(expected_covered, 500) << "the cube must fill a good part of the frame";
      EXPECT_GT(covered, 500);
    }
  }
}

// ---------------------------------------------------------------------------------------------
// (2) Emission through the tone mapper, and the background color.

TEST_F(SceneRenderTest, EmissiveQuadIsToneMappedRedOverTheBackground) {
  Scene scene;
  // Emission (1, 0, 0) as factor 0.25 times KHR_materials_emissive_strength 4.
  Material red = emissive_material({0.25f, 0, 0});
  red.emissive_strength = 4.0f;
  add_draw(scene, add_primitive(scene, make_quad({1, 1}), add_material(scene, red)),
           glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, -3)));
  const ViewCamera camera{{0, 0, 0}, {0, 0, -1}, {0, 1, 0}, 60.0};
  struct Case {
    ToneMapper mapper;
    float exposure;
    const char* name;
  };
  for (const Case& c : {Case{ToneMapper::PbrNeutral, 1.0f, "neutral"},
                        Case{ToneMapper::PbrNeutral, 0.5f, "neutral_half"}, Case{ToneMapper::Aces, 1.0f, "aces"},
                        Case{ToneMapper::None, 1.0f, "none"}, Case{ToneMapper::Agx, 1.0f, "agx"}}) {
    SCOPED_TRACE(c.name);
    RendererOptions options = dark_options();
    options.background_srgb = {0.2f, 0.4f, 0.6f};
    options.tone_mapper = c.mapper;
    options.exposure = c.exposure;
    const Frame frame = render_scene(*context_, scene, options, camera, 64, 64, 0, std::string("emissive_") + c.name);
    ASSERT_TRUE(frame.ok()) << frame.error;
    const Rgba8 center = frame.at(32, 32);
    // 2 codes: half-float storage of the HDR value (~0.05 % relative) plus 8-bit rounding.
    EXPECT_LE(max_rgb_difference(center, expected_display(c.mapper, {1, 0, 0}, c.exposure)), 2)
        << to_string(center) << " vs reference " << to_string(expected_display(c.mapper, {1, 0, 0}, c.exposure));
    EXPECT_GT(center.r, 150) << to_string(center);
    // PBR Neutral desaturates a saturated 1.0 a little (G = B = sRGB(0.0156) = 34 codes); AgX
    // desaturates more by design (its own test: tone_map_agx_test.cpp).
    if (c.mapper != ToneMapper::Agx) {
      EXPECT_LE(center.g, 40) << to_string(center);
      EXPECT_LE(center.b, 40) << to_string(center);
    }
    EXPECT_EQ(center.a, 255);
    // The background is the requested display color exactly (to 8-bit rounding: 1 code).
    const Rgba8 corner = frame.at(0, 0);
    EXPECT_LE(max_rgb_difference(corner, {51, 102, 153, 255}), 1) << to_string(corner);
    EXPECT_EQ(corner.a, 255);
  }
}

// ---------------------------------------------------------------------------------------------
// (3) Alpha MASK cuts where the texture's alpha is below the cutoff.

TEST_F(SceneRenderTest, AlphaMaskCutsWhereTheTextureSays) {
  Scene scene;
  Sampler nearest;
  nearest.min_filter = Filter::Nearest;
  nearest.mag_filter = Filter::Nearest;
  nearest.wrap_s = nearest.wrap_t = Wrap::ClampToEdge;
  // 2x1: left texel opaque white, right texel white with alpha 0.
  const int tex = add_texture(scene, 2, 1, {255, 255, 255, 255, 255, 255, 255, 0}, nearest);
  Material m = matte_material({1, 1, 1});
  m.base_color_texture.texture = tex;
  m.alpha_mode = AlphaMode::Mask;
  m.alpha_cutoff = 0.5f;
  add_draw(scene, add_primitive(scene, make_quad({1, 1}), add_material(scene, m)),
           glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, -2)));
  RendererOptions options;  // default lighting: the kept half is lit white
  options.background_srgb = {0, 0, 1};
  const ViewCamera camera{{0, 0, 0}, {0, 0, -1}, {0, 1, 0}, 60.0};
  const Frame frame = render_scene(*context_, scene, options, camera, 64, 64, 0, "alpha_mask");
  ASSERT_TRUE(frame.ok()) << frame.error;
  // The quad spans x = 4.3 .. 59.7 px, its texel boundary at x = 32: sample 10 px either side.
  for (int y : {16, 32, 48}) {
    const Rgba8 kept = frame.at(22, y);
    const Rgba8 cut = frame.at(42, y);
    EXPECT_GT(kept.r, 100) << "opaque half drawn: " << to_string(kept);
    EXPECT_LT(kept.b, 255) << to_string(kept);
    EXPECT_EQ(cut, (Rgba8{0, 0, 255, 255})) << "alpha-0 half discarded: " << to_string(cut);
  }
}

// ---------------------------------------------------------------------------------------------
// (4) Transparent background: alpha is coverage and color is straight.

TEST_F(SceneRenderTest, TransparentBackgroundGivesCoverageAlphaAndStraightColor) {
  const glm::vec3 emission{0.6f, 0.3f, 0.1f};
  Scene scene;
  const int opaque_mat = add_material(scene, emissive_material(emission));
  Material glass = emissive_material(emission);
  glass.base_color_factor = {0, 0, 0, 0.5f};
  glass.alpha_mode = AlphaMode::Blend;
  const int glass_mat = add_material(scene, glass);
  // Opaque quad tilted 30 degrees about the view axis (many partly covered edge pixels), left;
  // a half-transparent one, right.
  add_draw(scene, add_primitive(scene, make_quad({0.6f, 0.6f}), opaque_mat),
           glm::rotate(glm::translate(glm::mat4(1.0f), glm::vec3(-0.8f, 0, -3)), 0.52f, glm::vec3(0, 0, 1)));
  add_draw(scene, add_primitive(scene, make_quad({0.5f, 0.5f}), glass_mat),
           glm::translate(glm::mat4(1.0f), glm::vec3(0.9f, 0, -3)));
  RendererOptions options = dark_options();
  options.transparent = true;
  options.background_srgb = {0.9f, 0.1f, 0.9f};  // must not leak into anything
  const ViewCamera camera{{0, 0, 0}, {0, 0, -1}, {0, 1, 0}, 60.0};
  const Frame frame = render_scene(*context_, scene, options, camera, 96, 64, 4, "transparent");
  ASSERT_TRUE(frame.ok()) << frame.error;
  const Rgba8 solid = expected_display(ToneMapper::PbrNeutral, emission, 1.0f);
  // Opaque quad center (x = -0.8 at depth 3 -> 0.27 of the half-width left of center).
  const Rgba8 inside = frame.at(30, 32);
  EXPECT_EQ(inside.a, 255);
  EXPECT_LE(max_rgb_difference(inside, solid), 2) << to_string(inside) << " vs " << to_string(solid);
  EXPECT_EQ(frame.at(0, 0).a, 0);
  EXPECT_EQ(frame.at(95, 63).a, 0);
  // Edge pixels: partial alpha, color still the surface's own (straight, not darkened toward 0).
  // 3 codes: the 2 above plus the alpha-weighted average of per-sample 8-bit values.
  int edge_pixels = 0;
  for (int y = 0; y < 64; ++y) {
    for (int x = 0; x < 48; ++x) {
      const Rgba8 p = frame.at(x, y);
      if (p.a == 0 || p.a == 255) continue;
      ++edge_pixels;
      EXPECT_LE(max_rgb_difference(p, solid), 3) << "(" << x << ", " << y << ") " << to_string(p);
    }
  }
  EXPECT_GT(edge_pixels, 20) << "the tilted quad's edges must be antialiased";
  // The BLEND quad over nothing: alpha 0.5 (128 +- 1), color its straight emission.
  const Rgba8 half = frame.at(65, 32);  // the BLEND quad spans x ~ 56 .. 74 px
  EXPECT_NEAR(half.a, 128, 1) << to_string(half);
  EXPECT_LE(max_rgb_difference(half, solid), 2) << to_string(half);
}

TEST_F(SceneRenderTest, BlendOverSolidBackgroundMixesInDisplaySpace) {
  const glm::vec3 emission{0.6f, 0.3f, 0.1f};
  Scene scene;
  Material glass = emissive_material(emission);
  glass.base_color_factor = {0, 0, 0, 0.5f};
  glass.alpha_mode = AlphaMode::Blend;
  add_draw(scene, add_primitive(scene, make_quad({1, 1}), add_material(scene, glass)),
           glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, -2)));
  RendererOptions options = dark_options();
  options.background_srgb = {0.2f, 0.4f, 0.6f};
  const Frame frame = render_scene(*context_, scene, options, {{0, 0, 0}, {0, 0, -1}, {0, 1, 0}, 60.0}, 32, 32);
  ASSERT_TRUE(frame.ok()) << frame.error;
  const glm::vec3 surface = tone_map_to_srgb(ToneMapper::PbrNeutral, emission, 1.0f);
  const glm::vec3 mixed = glm::mix(glm::vec3(0.2f, 0.4f, 0.6f), surface, 0.5f);
  const Rgba8 want{static_cast<std::uint8_t>(to_byte(mixed.x)), static_cast<std::uint8_t>(to_byte(mixed.y)),
                   static_cast<std::uint8_t>(to_byte(mixed.z)), 255};
  EXPECT_LE(max_rgb_difference(frame.at(16, 16), want), 2) << to_string(frame.at(16, 16)) << " vs " << to_string(want);
}

TEST_F(SceneRenderTest, BlendSurfacesAreSortedBackToFront) {
  // Two half-transparent quads, red behind green, listed nearest first: only back-to-front
  // sorting gives green over red (the other order swaps the weights of the two colors).
  Scene scene;
  auto glass = [](glm::vec3 e) {
    Material m = emissive_material(e);
    m.base_color_factor = {0, 0, 0, 0.5f};
    m.alpha_mode = AlphaMode::Blend;
    return m;
  };
  const int quad_green = add_primitive(scene, make_quad({1, 1}), add_material(scene, glass({0, 0.5f, 0})));
  const int quad_red = add_primitive(scene, make_quad({1, 1}), add_material(scene, glass({0.5f, 0, 0})));
  add_draw(scene, quad_green, glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, -2)));  // nearer, listed first
  add_draw(scene, quad_red, glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, -3)));
  RendererOptions options = dark_options();
  options.transparent = true;
  options.tone_mapper = ToneMapper::None;
  const Frame frame =
      render_scene(*context_, scene, options, {{0, 0, 0}, {0, 0, -1}, {0, 1, 0}, 60.0}, 32, 32, 0, "blend_order");
  ASSERT_TRUE(frame.ok()) << frame.error;
  // Premultiplied "over" in display space (fragments are tone mapped before blending): green's
  // display value g = sRGB(0.5) at alpha 0.5 over red's r = sRGB(0.5) at alpha 0.5 gives
  // (0.5 * r * 0.5, 0.5 * g, 0) premultiplied, alpha 0.75; straight color = that / 0.75.
  const float e = srgb_encode(0.5f);
  const Rgba8 want{static_cast<std::uint8_t>(to_byte(0.25f * e / 0.75f)),
                   static_cast<std::uint8_t>(to_byte(0.5f * e / 0.75f)), 0, static_cast<std::uint8_t>(to_byte(0.75f))};
  const Rgba8 got = frame.at(16, 16);
  // 2 codes as above; alpha 1 code.
  EXPECT_LE(max_rgb_difference(got, want), 2) << to_string(got) << " vs " << to_string(want);
  EXPECT_NEAR(got.a, want.a, 1);
}

// ---------------------------------------------------------------------------------------------
// (5) Back faces: culled when single-sided, lit as fronts when double-sided.

TEST_F(SceneRenderTest, DoubleSidedShowsAndLightsBackFacesSingleSidedCullsThem) {
  auto scene_with = [](bool double_sided) {
    Scene scene;
    Material m = matte_material({0.8f, 0.8f, 0.8f});
    m.double_sided = double_sided;
    add_draw(scene, add_primitive(scene, make_quad({1, 1}), add_material(scene, m)),
             glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, -2)));
    return scene;
  };
  // The key light travels from the camera toward the face it sees: a flipped normal is lit fully,
  // an unflipped one (facing away) would be black with ambient 0.
  RendererOptions from_back = dark_options();
  from_back.background_srgb = {0, 0, 1};
  from_back.default_lighting.enabled_when_scene_has_none = true;
  from_back.default_lighting.key_direction = {0, 0, 1};
  RendererOptions from_front = from_back;
  from_front.default_lighting.key_direction = {0, 0, -1};
  const ViewCamera behind{{0, 0, -4}, {0, 0, 1}, {0, 1, 0}, 60.0};
  const ViewCamera in_front{{0, 0, 0}, {0, 0, -1}, {0, 1, 0}, 60.0};

  const Frame single = render_scene(*context_, scene_with(false), from_back, behind, 32, 32, 0, "single_sided_back");
  ASSERT_TRUE(single.ok()) << single.error;
  for (int y = 0; y < 32; ++y) {
    for (int x = 0; x < 32; ++x) ASSERT_EQ(single.at(x, y), (Rgba8{0, 0, 255, 255})) << "(" << x << ", " << y << ")";
  }
  EXPECT_EQ(single.stats.draw_calls, 1u) << "culled by the GPU, not skipped";

  const Frame back = render_scene(*context_, scene_with(true), from_back, behind, 32, 32, 0, "double_sided_back");
  const Frame front = render_scene(*context_, scene_with(true), from_front, in_front, 32, 32, 0, "double_sided_front");
  ASSERT_TRUE(back.ok()) << back.error;
  ASSERT_TRUE(front.ok()) << front.error;
  const Rgba8 b = back.at(16, 16), f = front.at(16, 16);
  EXPECT_GT(b.r, 100) << "the back face is lit: " << to_string(b);
  // Mirror-symmetric setups: the same shading (2 codes of float rounding).
  EXPECT_LE(max_rgb_difference(b, f), 2) << to_string(b) << " vs " << to_string(f);
}

// ---------------------------------------------------------------------------------------------
// (6) A mirrored (negative-scale) draw winds clockwise and must still show its outside.

TEST_F(SceneRenderTest, NegativeScaleDrawLooksLikeTheUnmirroredOne) {
  const glm::mat4 place =
      glm::rotate(glm::rotate(glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, -3)), 0.6f, glm::vec3(0, 1, 0)), 0.4f,
                  glm::vec3(1, 0, 0));
  auto scene_with = [&](const glm::mat4& world, bool force_ccw) {
    Scene scene;
    add_draw(scene,
             add_primitive(scene, make_cube(0.5f), add_material(scene, matte_material({0.8f, 0.5f, 0.3f}, 0.5f))),
             world);
    if (force_ccw) scene.draws[0].flips_winding = false;
    return scene;
  };
  RendererOptions options;  // default key light from the side and fill: faces differ in shade
  options.background_srgb = {0, 0, 1};
  const ViewCamera camera{{0, 0, 0}, {0, 0, -1}, {0, 1, 0}, 45.0};
  const glm::mat4 mirrored = glm::scale(place, glm::vec3(-1, 1, 1));  // the same cube, mirrored in x
  const Frame plain = render_scene(*context_, scene_with(place, false), options, camera, 64, 64, 0, "cube_plain");
  const Frame flipped =
      render_scene(*context_, scene_with(mirrored, false), options, camera, 64, 64, 0, "cube_mirrored");
  const Frame wrong =
      render_scene(*context_, scene_with(mirrored, true), options, camera, 64, 64, 0, "cube_mirrored_no_flip");
  ASSERT_TRUE(plain.ok() && flipped.ok() && wrong.ok()) << plain.error << flipped.error << wrong.error;
  int max_diff = 0, wrong_diff = 0, covered = 0;
  for (int y = 0; y < 64; ++y) {
    for (int x = 0; x < 64; ++x) {
      max_diff = std::max(max_diff, max_rgb_difference(plain.at(x, y), flipped.at(x, y)));
      wrong_diff = std::max(wrong_diff, max_rgb_difference(plain.at(x, y), wrong.at(x, y)));
      covered += plain.at(x, y).b != 255;
    }
  }
  EXPECT_GT(covered, 400);
  // 2 codes: the mirrored normals go through a different matrix product (float rounding).
  EXPECT_LE(max_diff, 2) << "mirrored cube differs from the plain one";
  EXPECT_GT(wrong_diff, 20) << "without the winding flip the test must see the inside faces";
}

// ---------------------------------------------------------------------------------------------
// (7) clip_planes and the matrices: pure math.

// True when every corner in front of the eye lies between the planes (the ratio may lift near
// above corners nearer than far / ratio).
void expect_contains(const Aabb& box, const ViewCamera& camera, const ClipPlanes& clip, double ratio) {
  const glm::dvec3 f = glm::normalize(camera.forward);
  EXPECT_GT(clip.near_plane, 0.0);
  EXPECT_GT(clip.far_plane, clip.near_plane);
  EXPECT_LE(clip.far_plane / clip.near_plane, ratio * (1 + 1e-12));
  for (int c = 0; c < 8; ++c) {
    const glm::dvec3 p((c & 1) ? box.max.x : box.min.x, (c & 2) ? box.max.y : box.min.y,
                       (c & 4) ? box.max.z : box.min.z);
    const double depth = glm::dot(p - camera.position, f);
    EXPECT_LE(depth, clip.far_plane) << "corner " << c << " beyond far";
    if (depth > 0 && clip.near_plane > clip.far_plane / ratio * (1 + 1e-9)) {
      EXPECT_GE(depth, clip.near_plane) << "corner " << c << " before near";
    }
  }
}

Aabb box(glm::vec3 lo, glm::vec3 hi) {
  Aabb b;
  b.add(lo);
  b.add(hi);
  return b;
}

TEST(ClipPlanes, CameraInsideTheBoundsUsesTheDepthRatio) {
  const Aabb terrain = box({-100, 0, -100}, {100, 10, 100});
  const ViewCamera camera{{0, 2, 0}, {0, 0, -1}, {0, 1, 0}, 60};
  const ClipPlanes clip = clip_planes(terrain, camera);
  EXPECT_DOUBLE_EQ(clip.far_plane, 100 * 1.01);
  EXPECT_DOUBLE_EQ(clip.near_plane, clip.far_plane / kDepth24FarOverNear);
  expect_contains(terrain, camera, clip, kDepth24FarOverNear);
}

TEST(ClipPlanes, CameraOutsideGetsTightPlanes) {
  const Aabb cube = box({-1, -1, -1}, {1, 1, 1});
  const ViewCamera camera{{0, 0, 10}, {0, 0, -1}, {0, 1, 0}, 60};
  const ClipPlanes clip = clip_planes(cube, camera);
  EXPECT_DOUBLE_EQ(clip.near_plane, 9 * 0.9);
  EXPECT_DOUBLE_EQ(clip.far_plane, 11 * 1.01);
  expect_contains(cube, camera, clip, kDepth24FarOverNear);
}

TEST(ClipPlanes, FarAwayModelKeepsPrecision) {
  const Aabb cube = box({-1, -1, -1}, {1, 1, 1});
  const ViewCamera camera{{0, 0, 1e6}, {0, 0, -1}, {0, 1, 0}, 1};
  const ClipPlanes clip = clip_planes(cube, camera);
  EXPECT_NEAR(clip.near_plane, (1e6 - 1) * 0.9, 1e-6);
  EXPECT_NEAR(clip.far_plane, (1e6 + 1) * 1.01, 1e-6);
  EXPECT_LT(clip.far_plane / clip.near_plane, 1.2);
}

TEST(ClipPlanes, TinyModelCloseUp) {
  const Aabb grain = box({-5e-4f, -5e-4f, -5e-4f}, {5e-4f, 5e-4f, 5e-4f});
  const ViewCamera camera{{0, 0, 5e-3}, {0, 0, -1}, {0, 1, 0}, 30};
  const ClipPlanes clip = clip_planes(grain, camera);
  EXPECT_NEAR(clip.near_plane, 4.5e-3 * 0.9, 1e-9);
  EXPECT_NEAR(clip.far_plane, 5.5e-3 * 1.01, 1e-9);
  expect_contains(grain, camera, clip, kDepth24FarOverNear);
}

TEST(ClipPlanes, HugeTerrainWithReversedZ) {
  const Aabb terrain = box({-5e4f, -100, -5e4f}, {5e4f, 900, 5e4f});
  const ViewCamera camera{{0, 50, 0}, {1, -0.2, 0.3}, {0, 1, 0}, 60};
  for (double ratio : {kDepth24FarOverNear, kReversedZFarOverNear}) {
    const ClipPlanes clip = clip_planes(terrain, camera, {.max_far_over_near = ratio});
    expect_contains(terrain, camera, clip, ratio);
    EXPECT_NEAR(clip.far_plane / clip.near_plane, ratio, ratio * 1e-12);
  }
  // Reversed-Z brings near down to centimeters at a 70 km far plane.
  EXPECT_LT(clip_planes(terrain, camera, {.max_far_over_near = kReversedZFarOverNear}).near_plane, 0.1);
}

TEST(ClipPlanes, DegenerateCasesStayValid) {
  const ViewCamera camera{{0, 0, 0}, {0, 0, -1}, {0, 1, 0}, 60};
  const ClipPlanes empty = clip_planes(Aabb{}, camera);
  EXPECT_DOUBLE_EQ(empty.near_plane, 0.1);
  EXPECT_DOUBLE_EQ(empty.far_plane, 1000.0);
  const ClipPlanes behind = clip_planes(box({-1, -1, 5}, {1, 1, 7}), camera);
  EXPECT_GT(behind.near_plane, 0.0);
  EXPECT_GT(behind.far_plane, behind.near_plane);
  const ClipPlanes point = clip_planes(box({0, 0, 0}, {0, 0, 0}), camera);
  EXPECT_GT(point.near_plane, 0.0);
  EXPECT_GT(point.far_plane, point.near_plane);
  const ClipPlanes zero_forward = clip_planes(box({-1, -1, -3}, {1, 1, -2}), {{0, 0, 0}, {0, 0, 0}, {0, 1, 0}, 60});
  EXPECT_DOUBLE_EQ(zero_forward.near_plane, 2 * 0.9) << "a zero forward looks down -Z";
}

TEST(ClipPlanes, RandomBoxesAndCamerasAreContained) {
  std::mt19937 rng(1234);  // fixed seed: reproducible inputs
  std::uniform_real_distribution<float> coord(-50, 50), extent(0.001f, 40);
  std::uniform_real_distribution<double> dir(-1, 1);
  for (int i = 0; i < 500; ++i) {
    const glm::vec3 lo(coord(rng), coord(rng), coord(rng));
    const Aabb b = box(lo, lo + glm::vec3(extent(rng), extent(rng), extent(rng)));
    ViewCamera camera{{coord(rng), coord(rng), coord(rng)}, {dir(rng), dir(rng), dir(rng)}, {0, 1, 0}, 60};
    if (glm::length(camera.forward) < 1e-3) continue;
    SCOPED_TRACE("case " + std::to_string(i));
    expect_contains(b, camera, clip_planes(b, camera), kDepth24FarOverNear);
  }
}

TEST(CameraMatrices, ViewAndProjectionMapTheFrustum) {
  const ViewCamera camera{{1, 2, 3}, {0, 0, -2}, {0, 5, 0}, 90};
  const glm::dmat4 view = view_matrix(camera);
  const glm::dvec4 eye = view * glm::dvec4(1, 2, 3, 1);
  EXPECT_NEAR(glm::length(glm::dvec3(eye)), 0.0, 1e-12);
  const glm::dvec4 ahead = view * glm::dvec4(1, 2, 2, 1);
  EXPECT_NEAR(ahead.z, -1.0, 1e-12);
  const glm::dvec4 above = view * glm::dvec4(1, 3, 3, 1);
  EXPECT_NEAR(above.y, 1.0, 1e-12);
  const glm::dvec4 right = view * glm::dvec4(2, 2, 3, 1);
  EXPECT_NEAR(right.x, 1.0, 1e-12);

  const ClipPlanes clip{0.5, 100};
  const glm::dmat4 p = projection_matrix(90, 2.0, clip);
  auto ndc = [](const glm::dmat4& m, glm::dvec3 v) {
    const glm::dvec4 c = m * glm::dvec4(v, 1);
    return glm::dvec3(c) / c.w;
  };
  EXPECT_NEAR(ndc(p, {0, 0, -0.5}).z, -1.0, 1e-12);
  EXPECT_NEAR(ndc(p, {0, 0, -100}).z, 1.0, 1e-12);
  // 90 degrees vertical: the top edge at y = -z; aspect 2: the right edge at x = -2 z.
  EXPECT_NEAR(ndc(p, {0, 3, -3}).y, 1.0, 1e-12);
  EXPECT_NEAR(ndc(p, {6, 0, -3}).x, 1.0, 1e-12);
  const glm::dmat4 r = projection_matrix_reversed_z(90, 2.0, clip);
  EXPECT_NEAR(ndc(r, {0, 0, -0.5}).z, 1.0, 1e-12);
  EXPECT_NEAR(ndc(r, {0, 0, -100}).z, 0.0, 1e-12);
  EXPECT_NEAR(ndc(r, {6, 3, -3}).x, 1.0, 1e-12);
}

TEST(CameraMatrices, UpParallelToForwardStillGivesARotation) {
  const glm::dmat4 view = view_matrix({{0, 0, 0}, {0, -1, 0}, {0, 1, 0}, 60});
  const glm::dmat3 r(view);
  const glm::dmat3 should_be_identity = glm::transpose(r) * r;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(should_be_identity[i][j], i == j ? 1.0 : 0.0, 1e-12);
  }
  EXPECT_NEAR((view * glm::dvec4(0, -1, 0, 1)).z, -1.0, 1e-12);
}

// ---------------------------------------------------------------------------------------------
// Tone mapping reference and the embedded shaders.

TEST(ToneMap, PbrNeutralIsIdentityBelowItsKneeAndBoundedAbove) {
  // Below 0.76 (after the toe offset, which is 0 when a channel is 0) colors pass unchanged.
  const glm::vec3 dim = tone_map(ToneMapper::PbrNeutral, {0.7f, 0.3f, 0.0f});
  EXPECT_FLOAT_EQ(dim.x, 0.7f);
  EXPECT_FLOAT_EQ(dim.y, 0.3f);
  EXPECT_FLOAT_EQ(dim.z, 0.0f);
  float last = 0.0f;
  for (float v = 0.01f; v < 1000.0f; v *= 1.5f) {
    const float out = tone_map(ToneMapper::PbrNeutral, glm::vec3(v)).x;
    EXPECT_GE(out, last) << v;
    EXPECT_LE(out, 1.0f) << v;
    last = out;
  }
  EXPECT_GT(last, 0.99f) << "very bright grays approach white";
}

TEST(ToneMap, AcesIsMonotonicAndSrgbRoundTrips) {
  float last = -1.0f;
  for (float v = 0.0f; v < 100.0f; v = v * 1.5f + 0.01f) {
    const float out = tone_map(ToneMapper::Aces, glm::vec3(v)).x;
    EXPECT_GE(out, last) << v;
    last = out;
  }
  EXPECT_NEAR(tone_map(ToneMapper::Aces, glm::vec3(0.18f)).x, 0.18f, 0.06f) << "mid gray stays mid gray";
  for (int code = 0; code <= 255; ++code) {
    const float e = code / 255.0f;
    EXPECT_NEAR(srgb_encode(srgb_decode(e)), e, 1e-5f) << code;
  }
  EXPECT_NEAR(srgb_encode(0.5f), 0.735357f, 1e-5f);  // IEC 61966-2-1
}

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(EmbeddedShaders, AreTheFilesInShadersByteForByte) {
  // The build embeds shaders/ into the binary (no files needed at run time); semicolons, brackets
  // and backslashes must survive CMake's file(READ).
  const std::filesystem::path dir = FLYTHROUGH_SHADER_DIR;
  EXPECT_EQ(std::string(shaders::kPbrVert), read_text(dir / "pbr.vert"));
  EXPECT_EQ(std::string(shaders::kPbrFrag), read_text(dir / "pbr.frag"));
  EXPECT_EQ(std::string(shaders::kFullscreenVert), read_text(dir / "fullscreen.vert"));
  EXPECT_EQ(std::string(shaders::kUnpremultiplyFrag), read_text(dir / "unpremultiply.frag"));
}

// ---------------------------------------------------------------------------------------------
// Lights: the range window and the spot cone end where KHR_lights_punctual says.

// A 8 x 8 m matte floor at y = 0 seen from 5 m straight above (64 x 64 px, fov 60: 2.89 m from the
// center to the image edge, so one pixel is 0.0902 m).
Scene floor_scene(const Light& light) {
  Scene scene;
  add_draw(scene, add_primitive(scene, make_quad({4, 4}), add_material(scene, matte_material({0.8f, 0.8f, 0.8f}))),
           glm::rotate(glm::mat4(1.0f), -0.5f * float(kPi), glm::vec3(1, 0, 0)));
  scene.lights.push_back(light);
  return scene;
}
const ViewCamera kAboveFloor{{0, 5, 0}, {0, -1, 0}, {0, 0, -1}, 60};
constexpr double kFloorMetersPerPixel = 5 * 0.57735026919 / 32;

TEST_F(SceneRenderTest, LitQuadMatchesTheBrdfClosedForm) {
  // A rough white dielectric facing the camera, lit head-on (l = v = n, so h = n): with
  // roughness 1 (alpha^2 = 1) the glTF BRDF gives F = F0 = 0.04, D = 1 / pi, V = 1 / 4, so
  // radiance = E * ((1 - 0.04) * albedo / pi + 0.04 / (4 pi)), E in lux.
  const float albedo = 0.8f, illuminance = 3.0f;
  const float radiance = illuminance * ((1.0f - 0.04f) * albedo / float(kPi) + 0.04f / (4.0f * float(kPi)));
  Light sun;
  sun.type = Light::Type::Directional;
  sun.intensity = illuminance;
  sun.direction = {0, 0, -1};
  Light bulb;  // 12 cd at 2 m: 3 lux at the quad's center
  bulb.type = Light::Type::Point;
  bulb.intensity = illuminance * 4.0f;
  bulb.position = {0, 0, 0};
  for (const Light& light : {sun, bulb}) {
    SCOPED_TRACE(light.type == Light::Type::Point ? "point" : "directional");
    Scene scene;
    add_draw(scene, add_primitive(scene, make_quad({1, 1}), add_material(scene, matte_material(glm::vec3(albedo)))),
             glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, -2)));
    scene.lights.push_back(light);
    const Frame frame = render_scene(*context_, scene, dark_options(), {{0, 0, 0}, {0, 0, -1}, {0, 1, 0}, 60}, 32, 32);
    ASSERT_TRUE(frame.ok()) << frame.error;
    const Rgba8 want = expected_display(ToneMapper::PbrNeutral, glm::vec3(radiance), 1.0f);
    // 2 codes: float rounding in the shader (the pixel center is 0.03 degrees off the axis).
    EXPECT_LE(max_rgb_difference(frame.at(16, 16), want), 2)
        << to_string(frame.at(16, 16)) << " vs " << to_string(want);
  }
}

TEST_F(SceneRenderTest, PointLightRangeEndsTheLight) {
  Light light;
  light.type = Light::Type::Point;
  light.intensity = 5.0f;
  light.range = 2.0f;
  light.position = {0, 1, 0};
  RendererOptions options = dark_options();
  options.background_srgb = {0, 0, 1};
  const Frame frame = render_scene(*context_, floor_scene(light), options, kAboveFloor, 64, 64, 0, "point_range");
  ASSERT_TRUE(frame.ok()) << frame.error;
  // Lit while sqrt(1 + rho^2) < range, i.e. rho < sqrt(3) = 1.732 m = 19.2 px from the center.
  int last = 256;
  for (int dx = 0; dx <= 16; dx += 2) {
    const Rgba8 p = frame.at(32 + dx, 32);
    EXPECT_GT(p.r, 0) << dx << " px: inside the range, lit";
    EXPECT_LE(p.r, last) << "falls off with distance";
    last = p.r;
  }
  for (int dx : {22, 26, 31}) {  // rho >= 1.98 m, beyond the range's sqrt(3) m (two pixels' margin)
    EXPECT_EQ(frame.at(32 + dx, 32), (Rgba8{0, 0, 0, 255})) << dx << " px: outside the range, black";
  }
  (void)kFloorMetersPerPixel;
}

TEST_F(SceneRenderTest, SpotLightConeEndsAtTheOuterAngle) {
  Light light;
  light.type = Light::Type::Spot;
  light.intensity = 20.0f;
  light.position = {0, 2, 0};
  light.direction = {0, -1, 0};
  light.inner_cone_angle = 0.3f;
  light.outer_cone_angle = 0.5f;
  RendererOptions options = dark_options();
  options.background_srgb = {0, 0, 1};
  const Frame frame = render_scene(*context_, floor_scene(light), options, kAboveFloor, 64, 64, 0, "spot_cone");
  ASSERT_TRUE(frame.ok()) << frame.error;
  const double outer_px = 2 * std::tan(0.5) / kFloorMetersPerPixel;  // 12.1 px
  const double inner_px = 2 * std::tan(0.3) / kFloorMetersPerPixel;  // 6.9 px
  EXPECT_GT(frame.at(32, 32).r, 100);
  EXPECT_GT(frame.at(32 + static_cast<int>(inner_px) - 1, 32).r, 80) << "full strength inside the inner cone";
  // Two pixels past the outer cone: no light at all.
  for (int dx = static_cast<int>(outer_px) + 2; dx < 32; dx += 3) {
    EXPECT_EQ(frame.at(32 + dx, 32), (Rgba8{0, 0, 0, 255})) << dx << " px";
    EXPECT_EQ(frame.at(32, 32 - dx), (Rgba8{0, 0, 0, 255})) << dx << " px up";
  }
}

// ---------------------------------------------------------------------------------------------
// Textures: sRGB decoding, KHR_texture_transform, TEXCOORD_1, COLOR_0 and unlit.

TEST_F(SceneRenderTest, TextureTransformAndSecondUvSetPickTheRightTexels) {
  Scene scene;
  Sampler nearest;
  nearest.min_filter = Filter::Nearest;
  nearest.mag_filter = Filter::Nearest;
  // 2 x 1: left texel sRGB 200 red-ish, right texel sRGB 60 green-ish.
  const int tex = add_texture(scene, 2, 1, {200, 20, 20, 255, 20, 60, 20, 255}, nearest);
  Material shifted;
  shifted.unlit = true;
  shifted.base_color_texture.texture = tex;
  shifted.base_color_texture.transform = TextureTransform{{0.5f, 0.0f}, 0.0f, {1.0f, 1.0f}};  // swaps halves
  Material second_set;
  second_set.unlit = true;
  second_set.base_color_texture.texture = tex;
  second_set.base_color_texture.texcoord = 1;
  Primitive left = make_quad({0.5f, 0.5f});
  Primitive right = make_quad({0.5f, 0.5f});
  right.texcoords1.assign(4, {0.75f, 0.5f});  // every vertex samples the right texel
  add_draw(scene, add_primitive(scene, left, add_material(scene, shifted)),
           glm::translate(glm::mat4(1.0f), glm::vec3(-0.6f, 0, -2)));
  add_draw(scene, add_primitive(scene, right, add_material(scene, second_set)),
           glm::translate(glm::mat4(1.0f), glm::vec3(0.6f, 0, -2)));
  RendererOptions options = dark_options();
  const Frame frame =
      render_scene(*context_, scene, options, {{0, 0, 0}, {0, 0, -1}, {0, 1, 0}, 60}, 96, 48, 0, "texture_transform");
  ASSERT_TRUE(frame.ok()) << frame.error;
  auto shown = [](int r, int g, int b) {
    const glm::vec3 linear(srgb_decode(r / 255.0f), srgb_decode(g / 255.0f), srgb_decode(b / 255.0f));
    return expected_display(ToneMapper::PbrNeutral, linear, 1.0f);
  };
  const Rgba8 red = shown(200, 20, 20), green = shown(20, 60, 20);
  // Left quad spans x = 25 .. 46 px (its middle at 35.5): its left half now shows the right (green)
  // texel and vice versa. 2 codes as in the emissive test (the GPU's sRGB8 decoding is exact to
  // well below a code).
  EXPECT_LE(max_rgb_difference(frame.at(29, 24), green), 2)
      << to_string(frame.at(29, 24)) << " vs " << to_string(green);
  EXPECT_LE(max_rgb_difference(frame.at(42, 24), red), 2) << to_string(frame.at(42, 24)) << " vs " << to_string(red);
  // Right quad (x = 50 .. 71 px): TEXCOORD_1 puts every fragment on the right texel.
  EXPECT_LE(max_rgb_difference(frame.at(55, 24), green), 2) << to_string(frame.at(55, 24));
  EXPECT_LE(max_rgb_difference(frame.at(66, 24), green), 2) << to_string(frame.at(66, 24));
}

TEST_F(SceneRenderTest, VertexColorMultipliesBaseColor) {
  Scene scene;
  Material m;
  m.unlit = true;
  m.base_color_factor = {0.5f, 1.0f, 1.0f, 1.0f};
  Primitive quad = make_quad({1, 1});
  quad.colors0.assign(4, {1.0f, 0.4f, 0.0f, 1.0f});
  add_draw(scene, add_primitive(scene, quad, add_material(scene, m)),
           glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, -2)));
  const Frame frame = render_scene(*context_, scene, dark_options(), {{0, 0, 0}, {0, 0, -1}, {0, 1, 0}, 60}, 32, 32);
  ASSERT_TRUE(frame.ok()) << frame.error;
  const Rgba8 want = expected_display(ToneMapper::PbrNeutral, {0.5f, 0.4f, 0.0f}, 1.0f);
  EXPECT_LE(max_rgb_difference(frame.at(16, 16), want), 2) << to_string(frame.at(16, 16)) << " vs " << to_string(want);
}

// ---------------------------------------------------------------------------------------------
// Errors, culling, stats.

TEST_F(SceneRenderTest, BadSceneIndicesAreOneLineErrors) {
  Scene scene;
  scene.source = "broken.glb";
  add_primitive(scene, make_quad({1, 1}), add_material(scene, Material{}));
  DrawInstance d;
  d.primitive = 3;
  scene.draws.push_back(d);
  auto r = SceneRenderer::create(*context_, scene, {});
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().message(), "scene \"broken.glb\": draws[0]: primitive 3 is out of range (1 primitives)");

  scene.draws[0].primitive = 0;
  scene.primitives[0].indices[4] = 9;
  r = SceneRenderer::create(*context_, scene, {});
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().message(), "scene \"broken.glb\": primitives[0]: indices[4] = 9 is out of range (4 vertices)");

  scene.primitives[0].indices[4] = 1;
  scene.primitives[0].normals.pop_back();
  r = SceneRenderer::create(*context_, scene, {});
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().message(),
            "scene \"broken.glb\": primitives[0]: normals has 3 entries, expected 4 (one per position)");
}

TEST_F(SceneRenderTest, DrawsOutsideTheFrustumAreCulledAndCounted) {
  Scene scene;
  const int cube = add_primitive(scene, make_cube(0.5f), add_material(scene, matte_material({1, 1, 1})));
  add_draw(scene, cube, glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, -3)));   // in view
  add_draw(scene, cube, glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, 3)));    // behind the camera
  add_draw(scene, cube, glm::translate(glm::mat4(1.0f), glm::vec3(30, 0, -3)));  // far to the right
  const Frame frame = render_scene(*context_, scene, {}, {{0, 0, 0}, {0, 0, -1}, {0, 1, 0}, 60}, 32, 32);
  ASSERT_TRUE(frame.ok()) << frame.error;
  EXPECT_EQ(frame.stats.draw_calls, 1u);
  EXPECT_EQ(frame.stats.triangles, 12u);
  EXPECT_EQ(frame.stats.culled, 2u);
}

TEST_F(SceneRenderTest, DrawToBoundFramebufferMatchesDrawToTarget) {
  Scene scene;
  add_draw(scene, add_primitive(scene, make_cube(0.5f), add_material(scene, matte_material({0.7f, 0.6f, 0.2f}, 0.4f))),
           glm::rotate(glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, -3)), 0.7f, glm::vec3(1, 1, 0)));
  const ViewCamera camera{{0, 0, 0}, {0, 0, -1}, {0, 1, 0}, 50};
  auto renderer = SceneRenderer::create(*context_, scene, {});
  ASSERT_TRUE(renderer) << renderer.error().message();
  auto a = RenderTarget::create(*context_, {.width = 48, .height = 40});
  auto b = RenderTarget::create(*context_, {.width = 48, .height = 40});
  ASSERT_TRUE(a && b);
  const Status drawn = renderer->draw(*a, camera);
  ASSERT_TRUE(drawn) << drawn.error().message();
  b->bind();
  const Status bound = renderer->draw_to_bound_framebuffer(48, 40, camera);
  ASSERT_TRUE(bound) << bound.error().message();
  auto pa = a->read_rgba8();
  auto pb = b->read_rgba8();
  ASSERT_TRUE(pa && pb);
  EXPECT_TRUE(*pa == *pb) << "one drawing path for targets and bound framebuffers";
  const Status empty = renderer->draw_to_bound_framebuffer(0, 40, camera);
  ASSERT_FALSE(empty);
  EXPECT_EQ(empty.error().message(), "renderer: framebuffer size 0x40 is not positive");
}

// ---------------------------------------------------------------------------------------------
// (8) The default scene and sample models: loaded, drawn, not empty, plausibly exposed.

struct ImageSummary {
  double covered = 0;      // share of pixels that are not the background color
  std::size_t colors = 0;  // distinct colors at 5 bits per channel
  double mean_luma = 0;    // of the covered pixels, 0..255
  double saturated = 0;    // share of covered pixels with a channel at 255 in all three (white)
};

ImageSummary summarize(const Frame& frame, Rgba8 background) {
  ImageSummary s;
  std::set<int> colors;
  std::size_t covered = 0, white = 0;
  double luma = 0;
  for (int y = 0; y < frame.height; ++y) {
    for (int x = 0; x < frame.width; ++x) {
      const Rgba8 p = frame.at(x, y);
      colors.insert((p.r >> 3) << 10 | (p.g >> 3) << 5 | (p.b >> 3));
      if (max_rgb_difference(p, background) <= 1) continue;
      ++covered;
      luma += 0.2126 * p.r + 0.7152 * p.g + 0.0722 * p.b;
      white += p.r == 255 && p.g == 255 && p.b == 255;
    }
  }
  const double n = double(frame.width) * frame.height;
  s.covered = covered / n;
  s.colors = colors.size();
  s.mean_luma = covered ? luma / covered : 0;
  s.saturated = covered ? double(white) / covered : 0;
  return s;
}

ViewCamera look_at(glm::dvec3 eye, glm::dvec3 target, double fov = 60) { return {eye, target - eye, {0, 1, 0}, fov}; }

TEST_F(SceneRenderTest, DefaultSceneIsDrawnFromSeveralPoses) {
  Result<Scene> loaded = load_scene(FLYTHROUGH_DEFAULT_SCENE);
  ASSERT_TRUE(loaded) << loaded.error().message();
  const RendererOptions options;  // the defaults are what `flythrough render` uses
  auto renderer = SceneRenderer::create(*context_, *loaded, options);
  ASSERT_TRUE(renderer) << renderer.error().message();
  EXPECT_TRUE(renderer->warnings().empty()) << renderer->warnings().front();
  auto target = RenderTarget::create(*context_, {.width = 160, .height = 90, .samples = 4});
  ASSERT_TRUE(target) << target.error().message();
  struct Pose {
    const char* name;
    ViewCamera camera;
    double min_covered;  // share of the frame that must be scene, not sky
  };
  const Pose poses[] = {
      // The start of the course, eye height, looking north along it: the lower half is ground.
      {"default_start", look_at({0, 1.7, 27}, {0, 1.5, 0}), 0.45},
      // High over the south-east corner, looking down at the whole course: sky only above the
      // horizon, a quarter of the frame.
      {"default_overview", look_at({16, 12, 26}, {0, 0, 0}), 0.6},
      // The sphere showcase under the spot light, from the slalom: the horizon is near mid-frame.
      {"default_showcase", look_at({-1.0, 1.6, 6.5}, {-4.8, 1.0, 4.0}, 55), 0.5},
      // The glass pane and the banner, then the tower.
      {"default_glass", look_at({0.5, 1.8, 2.0}, {0, 3, -12}), 0.45},
  };
  const glm::vec3 bg = options.background_srgb;
  const Rgba8 background{static_cast<std::uint8_t>(to_byte(bg.x)), static_cast<std::uint8_t>(to_byte(bg.y)),
                         static_cast<std::uint8_t>(to_byte(bg.z)), 255};
  for (const Pose& pose : poses) {
    SCOPED_TRACE(pose.name);
    const Status drawn = renderer->draw(*target, pose.camera);
    ASSERT_TRUE(drawn) << drawn.error().message();
    Frame frame;
    frame.width = 160;
    frame.height = 90;
    auto pixels = target->read_rgba8();
    ASSERT_TRUE(pixels) << pixels.error().message();
    frame.rgba = std::move(*pixels);
    maybe_save(frame, pose.name);
    const ImageSummary s = summarize(frame, background);
    EXPECT_GE(s.covered, pose.min_covered);
    EXPECT_GT(s.colors, 150u) << "textures and shading, not flat color";
    // Daylight exposure: the mean is mid-gray-ish, neither dark nor blown out.
    EXPECT_GT(s.mean_luma, 50) << "too dark";
    EXPECT_LT(s.mean_luma, 200) << "too bright";
    EXPECT_LT(s.saturated, 0.05) << "too many pixels clipped to white";
    EXPECT_GT(renderer->last_stats().draw_calls, 5u);
  }
}

TEST_F(SceneRenderTest, SampleModelsFramedByTheirBoundsAreNotEmpty) {
  const std::filesystem::path root = FLYTHROUGH_GLTF_SAMPLES_DIR;
  if (!std::filesystem::is_directory(root)) GTEST_SKIP() << root << " not present";
  // One per feature family, to keep the suite fast (llvmpipe compiles each shader variant once, and
  // MetalRoughSpheresNoTextures alone, 1M triangles, would take a second per frame).
  const char* models[] = {
      "BoxTextured/glTF-Binary/BoxTextured.glb",                // base color texture
      "AlphaBlendModeTest/glTF-Binary/AlphaBlendModeTest.glb",  // OPAQUE, MASK, BLEND
      "NegativeScaleTest/glTF-Binary/NegativeScaleTest.glb",    // mirrored nodes
      "TextureTransformTest/glTF/TextureTransformTest.gltf",    // KHR_texture_transform
      "LightsPunctualLamp/glTF/LightsPunctualLamp.gltf",        // KHR_lights_punctual, all maps
  };
  int rendered = 0;
  for (const char* model : models) {
    const std::filesystem::path path = root / model;
    if (!std::filesystem::exists(path)) continue;
    SCOPED_TRACE(model);
    Result<Scene> loaded = load_scene(path);
    ASSERT_TRUE(loaded) << loaded.error().message();
    const Aabb& b = loaded->bounds;
    ASSERT_FALSE(b.empty());
    // Framed: the bounding sphere fits the vertical field of view, seen from +Z and a little above.
    const double fov = 45;
    const glm::dvec3 center(b.center());
    const double radius = std::max(1e-6, 0.5 * double(glm::length(b.size())));
    const double distance = radius / std::sin(fov * kPi / 360.0) * 1.05;
    const glm::dvec3 eye = center + distance * glm::normalize(glm::dvec3(0.0, 0.25, 1.0));
    RendererOptions options;
    const std::string name = std::filesystem::path(model).stem().string();
    const Frame frame =
        render_scene(*context_, *loaded, options, look_at(eye, center, fov), 96, 96, 0, "sample_" + name);
    ASSERT_TRUE(frame.ok()) << frame.error;
    const ImageSummary s = summarize(frame, {128, 128, 128, 255});
    EXPECT_GT(s.covered, 0.05) << "the model is on screen";
    EXPECT_GT(s.colors, 3u) << "background and more than two flat shades";
    ++rendered;
  }
  EXPECT_GT(rendered, 0);
}

}  // namespace
}  // namespace flythrough::test
