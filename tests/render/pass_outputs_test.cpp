// The dataset passes (render/pass_outputs.h) against closed forms: depth along the camera's forward
// axis on a tilted plane and on a sphere, world normals (unit length, the plane's and the sphere's
// own), ids constant per object, the mask against the sphere's exact silhouette, and the linear
// color output before tone mapping. Scenes are built in memory, 96x64 pixels, through OSMesa.
#include "render/gl_context.h"
#include "render/pass_outputs.h"
#include "render/scene_renderer.h"
#include "scene_builders.h"

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <set>

namespace flythrough::test {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kWidth = 96, kHeight = 64;

// A UV sphere of radius 1 at the origin with exact unit normals: `slices` around, `stacks` pole to pole.
Primitive make_sphere(int slices, int stacks) {
  Primitive p;
  p.name = "sphere";
  for (int i = 0; i <= stacks; ++i) {
    const double theta = kPi * i / stacks;
    for (int j = 0; j <= slices; ++j) {
      const double phi = 2 * kPi * j / slices;
      const glm::vec3 n(std::sin(theta) * std::cos(phi), std::cos(theta), -std::sin(theta) * std::sin(phi));
      p.positions.push_back(n);
      p.normals.push_back(n);
    }
  }
  const auto at = [&](int i, int j) { return std::uint32_t(i * (slices + 1) + j); };
  for (int i = 0; i < stacks; ++i)
    for (int j = 0; j < slices; ++j)
      for (std::uint32_t k : {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j), at(i + 1, j + 1), at(i, j + 1)})
        p.indices.push_back(k);
  for (const glm::vec3& v : p.positions) p.bounds.add(v);
  return p;
}

// The camera ray through the center of pixel (x, y), top row first, as the rasterizer samples it:
// direction with a forward component of exactly 1, so the hit's t is its depth along forward.
struct Ray {
  glm::dvec3 origin, direction;
};
Ray pixel_ray(const ViewCamera& camera, int x, int y) {
  const glm::dvec3 f = glm::normalize(camera.forward);
  const glm::dvec3 s = glm::normalize(glm::cross(f, camera.up));
  const glm::dvec3 u = glm::cross(s, f);
  const double t = std::tan(camera.fov_y_deg * kPi / 360.0);
  const double ndc_x = 2.0 * (x + 0.5) / kWidth - 1.0, ndc_y = 1.0 - 2.0 * (y + 0.5) / kHeight;
  return {camera.position, f + s * (ndc_x * t * kWidth / kHeight) + u * (ndc_y * t)};
}

class PassOutputsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    auto r = create_offscreen_context({});  // OSMesa
    ASSERT_TRUE(r) << r.error().message();
    context_ = std::move(*r);
  }

  // Draws `scene` from `camera` with the passes asked for and reads them back.
  PassFrame render(const Scene& scene, const ViewCamera& camera, const RendererOptions& options, bool linear_color) {
    PassFrame frame;
    auto renderer = SceneRenderer::create(*context_, scene, options);
    EXPECT_TRUE(renderer) << renderer.error().message();
    if (!renderer) return frame;
    auto target = PassTarget::create(*context_, {kWidth, kHeight, 4, linear_color, true});
    EXPECT_TRUE(target) << target.error().message();
    if (!target) return frame;
    const Status drawn = target->draw(*renderer, camera);
    EXPECT_TRUE(drawn) << drawn.error().message();
    const Status read = target->read(frame);
    EXPECT_TRUE(read) << read.error().message();
    return frame;
  }

  std::unique_ptr<GlContext> context_;
};

float depth_at(const PassFrame& f, int x, int y) { return f.normal_depth.pixels[(y * kWidth + x) * 4 + 3]; }
glm::dvec3 normal_at(const PassFrame& f, int x, int y) {
  const float* n = &f.normal_depth.pixels[(y * kWidth + x) * 4];
  return {n[0], n[1], n[2]};
}
float id_at(const PassFrame& f, int x, int y) { return f.object.pixels[y * kWidth + x]; }

// A large quad in z = 0 (node 4) seen from above at a slant: every pixel hits it.
TEST_F(PassOutputsTest, PlaneDepthAndNormalMatchTheClosedForm) {
  Scene scene;
  const int material = add_material(scene, matte_material({0.8f, 0.8f, 0.8f}));
  add_draw(scene, add_primitive(scene, make_quad({50, 50}), material), glm::mat4(1.0f));
  scene.draws.back().node = 4;
  const ViewCamera camera{{0.3, -0.2, 5.0}, glm::normalize(glm::dvec3(0.1, 0.35, -1.0)), {0, 1, 0}, 50.0};
  const PassFrame f = render(scene, camera, {}, false);
  ASSERT_EQ(f.normal_depth.pixels.size(), std::size_t(kWidth * kHeight * 4));
  double worst = 0;
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      const Ray r = pixel_ray(camera, x, y);
      const double expected = -r.origin.z / r.direction.z;  // t at z = 0, = depth along forward
      worst = std::max(worst, std::abs(depth_at(f, x, y) - expected) / expected);
      // The quad's normal +Z, exactly (float normalization of (0, 0, 1)).
      EXPECT_NEAR(glm::length(normal_at(f, x, y) - glm::dvec3(0, 0, 1)), 0.0, 1e-6) << x << "," << y;
      ASSERT_EQ(id_at(f, x, y), 5.0f) << x << "," << y;  // node 4 + 1, on every pixel
    }
  }
  // 1e-4 relative (the bound): float eye-space interpolation gives ~1e-6.
  EXPECT_LT(worst, 1e-4);
}

// A sphere (node 1) alone: depth and normals against ray-sphere
// intersection, ids and mask against the exact silhouette.
TEST_F(PassOutputsTest, SphereDepthNormalsIdsAndMaskMatchTheClosedForm) {
  Scene scene;
  const int material = add_material(scene, matte_material({0.8f, 0.8f, 0.8f}));
  // 512 x 256 segments: the flat facets lie at most r (1 - cos(pi / 512)) = 1.9e-5 inside the
  // sphere, well under the 1e-4 relative bound at a depth of 3.
  add_draw(scene, add_primitive(scene, make_sphere(512, 256), material), glm::mat4(1.0f));
  scene.draws.back().node = 1;
  const ViewCamera camera{{0.2, 0.1, 4.0}, {0, 0, -1}, {0, 1, 0}, 45.0};
  const PassFrame f = render(scene, camera, {}, false);
  ASSERT_EQ(f.object.pixels.size(), std::size_t(kWidth * kHeight));
  double worst_depth = 0, worst_angle = 0, worst_length = 0;
  int inside = 0;
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      const Ray r = pixel_ray(camera, x, y);
      // |o + t d|^2 = 1: the nearer root; b^2 - a c against a c measures how far inside the rim.
      const double a = glm::dot(r.direction, r.direction), b = glm::dot(r.origin, r.direction);
      const double c = glm::dot(r.origin, r.origin) - 1.0, disc = b * b - a * c;
      const double rim = disc / (b * b);  // 0 on the silhouette, up to ~0.07 at the center here
      if (rim < -0.01) {                  // clearly outside the silhouette: background everywhere
        EXPECT_EQ(id_at(f, x, y), 0.0f) << x << "," << y;
        EXPECT_EQ(depth_at(f, x, y), 0.0f) << x << "," << y;
        continue;
      }
      if (rim < 0.01) continue;  // within a facet of the rim: either is right
      ++inside;
      EXPECT_EQ(id_at(f, x, y), 2.0f) << x << "," << y;  // node 1 + 1: constant over the object
      const double t = (-b - std::sqrt(disc)) / a;
      const glm::dvec3 exact_normal = glm::normalize(r.origin + t * r.direction);
      worst_depth = std::max(worst_depth, std::abs(depth_at(f, x, y) - t) / t);
      const glm::dvec3 n = normal_at(f, x, y);
      worst_length = std::max(worst_length, std::abs(glm::length(n) - 1.0));
      worst_angle = std::max(worst_angle, std::acos(std::min(1.0, glm::dot(n, exact_normal) / glm::length(n))));
    }
  }
  EXPECT_GT(inside, 300);         // the sphere covers a good part of the frame
  EXPECT_LT(worst_depth, 1e-4);   // the bound; facets and float interpolation stay well below
  EXPECT_LT(worst_length, 1e-5);  // normalized in float in the shader
  // Interpolated vertex normals on 512 x 256 facets: within a fraction of a facet's 0.0123 rad.
  EXPECT_LT(worst_angle, 0.01);
}

// Two cubes side by side, nodes 2 and 7, the right one nearer, overlapping in the view of two_cubes_camera().
Scene two_cubes() {
  Scene scene;
  const int material = add_material(scene, matte_material({0.8f, 0.8f, 0.8f}));
  const int cube = add_primitive(scene, make_cube(0.5f), material);
  add_draw(scene, cube, glm::translate(glm::mat4(1.0f), {-0.45f, 0, 0}));
  scene.draws.back().node = 2;
  add_draw(scene, cube, glm::translate(glm::mat4(1.0f), {0.45f, 0, 0.3f}));
  scene.draws.back().node = 7;
  return scene;
}

ViewCamera two_cubes_camera() { return {{0.1, 0.4, 3.0}, glm::normalize(glm::dvec3(0, -0.1, -1)), {0, 1, 0}, 45.0}; }

// Two objects side by side: each object's pixels hold its own id and nothing else (no blend at
// the edge where they meet, though the color frame there is 4x MSAA).
TEST_F(PassOutputsTest, IdsAreConstantPerObjectWithoutBlendedEdges) {
  const Scene scene = two_cubes();
  const ViewCamera camera = two_cubes_camera();
  const PassFrame f = render(scene, camera, {}, false);
  std::set<float> ids(f.object.pixels.begin(), f.object.pixels.end());
  EXPECT_EQ(ids, (std::set<float>{0.0f, 3.0f, 8.0f}));
  // The mask is where the pass hit geometry, and depth is 0 exactly there where it did not.
  for (int i = 0; i < kWidth * kHeight; ++i)
    EXPECT_EQ(f.object.pixels[i] > 0, f.normal_depth.pixels[i * 4 + 3] > 0) << i;
}

// --visibility's draw of one node alone (PassTarget::draw_node_alone): the two overlapping cubes
// above, node 2 drawn alone covers every pixel it shows in the full draw plus the ones node 7 hid,
// and no other id; the next full draw shows both again (the filter is reset).
TEST_F(PassOutputsTest, ANodeDrawnAloneShowsOnlyItselfUnoccluded) {
  const Scene scene = two_cubes();
  const ViewCamera camera = two_cubes_camera();
  auto renderer = SceneRenderer::create(*context_, scene, {});
  ASSERT_TRUE(renderer) << renderer.error().message();
  auto target = PassTarget::create(*context_, {kWidth, kHeight, 1, false, true});
  ASSERT_TRUE(target) << target.error().message();
  PassFrame full;
  ASSERT_TRUE(target->draw(*renderer, camera));
  ASSERT_TRUE(target->read(full));
  FloatImage alone;
  ASSERT_TRUE(target->draw_node_alone(*renderer, camera, 2, alone));
  long long shown = 0, covered = 0;
  for (int i = 0; i < kWidth * kHeight; ++i) {
    EXPECT_TRUE(alone.pixels[i] == 0.0f || alone.pixels[i] == 3.0f) << i;
    if (full.object.pixels[i] == 3.0f) {
      EXPECT_EQ(alone.pixels[i], 3.0f) << i;
    }
    shown += full.object.pixels[i] == 3.0f;
    covered += alone.pixels[i] == 3.0f;
  }
  EXPECT_GT(covered, shown);  // node 7, nearer, hides part of node 2
  PassFrame again;
  ASSERT_TRUE(target->draw(*renderer, camera));
  ASSERT_TRUE(target->read(again));
  EXPECT_EQ(again.object.pixels, full.object.pixels);
}

// Linear output: an emissive quad's radiance times exposure, no tone mapping, no sRGB; the
// background cleared to its linear value; premultiplied alpha.
TEST_F(PassOutputsTest, LinearColorIsRadianceTimesExposureBeforeToneMapping) {
  Scene scene;
  const int material = add_material(scene, emissive_material({3.0f, 0.5f, 0.125f}));
  add_draw(scene, add_primitive(scene, make_quad({0.5f, 0.5f}), material), glm::mat4(1.0f));
  RendererOptions options;
  options.ambient = 0.0f;
  options.default_lighting.enabled_when_scene_has_none = false;
  options.exposure = 2.0f;
  options.linear_output = true;
  options.background_srgb = {0.5f, 0.5f, 0.5f};
  const ViewCamera camera{{0, 0, 3.0}, {0, 0, -1}, {0, 1, 0}, 45.0};
  const PassFrame f = render(scene, camera, options, true);
  ASSERT_EQ(f.color.pixels.size(), std::size_t(kWidth * kHeight * 4));
  const float* center = &f.color.pixels[((kHeight / 2) * kWidth + kWidth / 2) * 4];
  // Half floats hold 11 significant bits: 6.0 and 1.0 exactly, 0.25 exactly.
  EXPECT_FLOAT_EQ(center[0], 6.0f);
  EXPECT_FLOAT_EQ(center[1], 1.0f);
  EXPECT_FLOAT_EQ(center[2], 0.25f);
  EXPECT_FLOAT_EQ(center[3], 1.0f);
  const float* corner = &f.color.pixels[0];
  EXPECT_NEAR(corner[0], 0.21404f, 2e-4);  // srgb_decode(0.5), half precision (2^-11 relative)
  EXPECT_FLOAT_EQ(corner[3], 1.0f);
}

TEST_F(PassOutputsTest, LinearColorNeedsALinearRenderer) {
  Scene scene;
  const int material = add_material(scene, emissive_material({1, 1, 1}));
  add_draw(scene, add_primitive(scene, make_quad({0.5f, 0.5f}), material), glm::mat4(1.0f));
  auto renderer = SceneRenderer::create(*context_, scene, {});
  ASSERT_TRUE(renderer);
  auto target = PassTarget::create(*context_, {8, 8, 1, true, false});
  ASSERT_TRUE(target);
  const Status drawn = target->draw(*renderer, ViewCamera{{0, 0, 3}, {0, 0, -1}, {0, 1, 0}, 45.0});
  ASSERT_FALSE(drawn);
  EXPECT_NE(drawn.error().what.find("linear_output"), std::string::npos);
}

}  // namespace
}  // namespace flythrough::test
