// Shadow maps (src/render/shadow_fit.h, shadow_maps.h): the fitting math GL-free (every caster and
// every visible receiver inside the light's clip volume, snapping that keeps the projection while the
// camera moves a little, the spot cone inside its frustum), and through OSMesa a floating cube over
// a plane whose rendered shadow covers the pixels a ray cast says it should, with no acne on the lit
// plane (it matches the shadows-off frame there).
#include "render/camera_view.h"
#include "render/shadow_fit.h"
#include "scene_builders.h"

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <memory>
#include <random>
#include <string>

namespace flythrough::test {
namespace {

// DoubleAabb is an aggregate {min, max}.
DoubleAabb box(glm::dvec3 lo, glm::dvec3 hi) { return {glm::min(lo, hi), glm::max(lo, hi)}; }

glm::dvec3 to_clip(const ShadowProjection& p, const glm::dvec3& world) {
  const glm::dvec4 c = p.projection * p.view * glm::dvec4(world, 1.0);
  return glm::dvec3(c) / c.w;
}

// 1e-9: rounding of the double matrices; the fit has margins far larger than that.
bool inside_clip(const glm::dvec3& c, double slack = 1e-9) {
  return std::abs(c.x) <= 1 + slack && std::abs(c.y) <= 1 + slack && std::abs(c.z) <= 1 + slack;
}

FrustumPlanes camera_frustum(const ViewCamera& camera, const DoubleAabb& scene, double aspect) {
  Aabb bounds;
  bounds.add(glm::vec3(scene.min));
  bounds.add(glm::vec3(scene.max));
  const ClipPlanes clip = clip_planes(bounds, camera);
  return frustum_planes(projection_matrix(camera.fov_y_deg, aspect, clip) * view_matrix(camera));
}

TEST(ShadowFit, FrustumCornersAreWhereTheProjectionPutsThem) {
  const ViewCamera camera{{1, 2, 3}, {0.3, -0.2, -1}, {0, 1, 0}, 50};
  const glm::dmat4 clip = projection_matrix(50, 1.5, {0.5, 40}) * view_matrix(camera);
  const std::array<glm::dvec3, 8> corners = frustum_corners(frustum_planes(clip));
  for (int i = 0; i < 8; ++i) {
    const glm::dvec4 c = clip * glm::dvec4(corners[i], 1.0);
    const glm::dvec3 ndc = glm::dvec3(c) / c.w;
    // 1e-6: the planes are normalized sums of matrix rows; their meeting point is exact to rounding.
    EXPECT_NEAR(ndc.x, (i & 1) ? 1 : -1, 1e-6) << i;
    EXPECT_NEAR(ndc.y, (i & 2) ? 1 : -1, 1e-6) << i;
    EXPECT_NEAR(ndc.z, (i & 4) ? 1 : -1, 1e-6) << i;
  }
}

TEST(ShadowFit, DirectionalMapHoldsEveryCornerOfTheScene) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 200; ++trial) {
    const glm::dvec3 lo(u(rng) * 100, u(rng) * 100, u(rng) * 100);
    const DoubleAabb scene = box(lo, lo + glm::dvec3(1 + 50 * (u(rng) + 1), 0.01 + 5 * (u(rng) + 1), 1 + 50 * (u(rng) + 1)));
    const glm::dvec3 d(u(rng), u(rng) - 1.05, u(rng));  // always some downward part, any slant
    const auto fit = fit_directional_shadow(scene, d, nullptr, 2048);
    ASSERT_TRUE(fit);
    for (int i = 0; i < 8; ++i) {
      const glm::dvec3 corner((i & 1) ? scene.max.x : scene.min.x, (i & 2) ? scene.max.y : scene.min.y,
                              (i & 4) ? scene.max.z : scene.min.z);
      EXPECT_TRUE(inside_clip(to_clip(*fit, corner))) << trial << " corner " << i;
    }
  }
  EXPECT_FALSE(fit_directional_shadow(DoubleAabb{}, {0, -1, 0}, nullptr, 2048));
  EXPECT_FALSE(fit_directional_shadow(box({0, 0, 0}, {1, 1, 1}), {0, 0, 0}, nullptr, 2048));
}

// A camera low over a 2 km ground sees a small part of it: the map covers what it sees (every
// visible ground point and every caster above it inside), at a small fraction of the whole.
TEST(ShadowFit, DirectionalMapFollowsTheViewOverALargeScene) {
  const DoubleAabb scene = box({-1000, 0, -1000}, {1000, 20, 1000});
  const ViewCamera camera{{0, 3, 0}, {0, -0.6, -1}, {0, 1, 0}, 50};
  const FrustumPlanes frustum = camera_frustum(camera, scene, 16.0 / 9);
  const std::array<glm::dvec3, 8> corners = frustum_corners(frustum);
  const glm::dvec3 sun(0.3, -1, 0.2);
  const auto whole = fit_directional_shadow(scene, sun, nullptr, 2048);
  const auto seen = fit_directional_shadow(scene, sun, &corners, 2048);
  ASSERT_TRUE(whole && seen);
  // The camera's view of the ground ends within ~10 m: the map's texels are over 20x smaller.
  EXPECT_LT(seen->texel_world, whole->texel_world / 20) << seen->texel_world << " vs " << whole->texel_world;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0, 1);
  int visible = 0;
  for (int i = 0; i < 2000; ++i) {
    const glm::dvec3 p(u(rng) * 40 - 20, 0, u(rng) * 40 - 20);  // ground points near the camera
    if (box_outside_frustum(frustum, box(p, p))) continue;
    ++visible;
    EXPECT_TRUE(inside_clip(to_clip(*seen, p))) << p.x << " " << p.z;
    // A caster at the top of the scene that shades p lies on the ray toward the light.
    EXPECT_TRUE(inside_clip(to_clip(*seen, p - glm::normalize(sun) * (20.0 / std::abs(glm::normalize(sun).y)))));
  }
  EXPECT_GT(visible, 100);
}

// The fitted square is snapped to a grid of 1/8 of its side: a camera moving a millimetre keeps the
// same projection, so the cached map is reused.
TEST(ShadowFit, DirectionalMapStaysPutWhileTheCameraMovesALittle) {
  const DoubleAabb scene = box({-50, 0, -50}, {50, 10, 50});
  int same = 0;
  for (int step = 0; step < 100; ++step) {
    const ViewCamera a{{0.001 * step, 4, 10}, {0, -0.5, -1}, {0, 1, 0}, 50};
    ViewCamera b = a;
    b.position.x += 0.001;
    const auto ca = frustum_corners(camera_frustum(a, scene, 16.0 / 9));
    const auto cb = frustum_corners(camera_frustum(b, scene, 16.0 / 9));
    const auto fa = fit_directional_shadow(scene, {0.3, -1, 0.2}, &ca, 2048);
    const auto fb = fit_directional_shadow(scene, {0.3, -1, 0.2}, &cb, 2048);
    same += fa->projection == fb->projection && fa->view == fb->view;
  }
  // A 1 mm step crosses a grid line (1/8 of a ~10 m square) rarely: at most a few of 100.
  EXPECT_GE(same, 95);
}

TEST(ShadowFit, SpotMapHoldsItsConeWithinTheScene) {
  const DoubleAabb scene = box({-5, 0, -5}, {5, 3, 5});
  const glm::dvec3 position(1, 4, 0.5), axis = glm::normalize(glm::dvec3(0.2, -1, 0.1));
  const double outer = 0.6;
  const auto fit = fit_spot_shadow(scene, position, axis, outer, 1024);
  ASSERT_TRUE(fit);
  EXPECT_TRUE(fit->perspective);
  const glm::dvec3 side = glm::normalize(glm::cross(axis, glm::dvec3(1, 0, 0)));
  const glm::dvec3 side2 = glm::cross(axis, side);
  for (int k = 0; k < 64; ++k) {
    const double a = 2 * M_PI * k / 64;
    const glm::dvec3 ray = glm::normalize(axis + std::tan(outer) * (std::cos(a) * side + std::sin(a) * side2));
    // Where the rim ray meets the ground (y = 0): inside the scene box, so inside the map.
    const double t = -position.y / ray.y;
    EXPECT_TRUE(inside_clip(to_clip(*fit, position + ray * t))) << k;
  }
  EXPECT_FALSE(fit_spot_shadow(scene, {0, 10, 0}, {0, 1, 0}, outer, 1024)) << "scene wholly behind the light";
}

// ---------------------------------------------------------------------------------------------
// Through OSMesa: a floating unit cube over an 8 x 8 m plane under a slanting directional light.

constexpr glm::dvec3 kCubeMin{-0.5, 1.0, -0.5}, kCubeMax{0.5, 2.0, 0.5};

// Ray-box slab test: does o + t dir (t > 0) hit the box?
bool hits_box(glm::dvec3 o, glm::dvec3 dir, glm::dvec3 lo, glm::dvec3 hi, double* t_hit = nullptr) {
  double t0 = 0, t1 = 1e300;
  for (int k = 0; k < 3; ++k) {
    if (std::abs(dir[k]) < 1e-300) {
      if (o[k] < lo[k] || o[k] > hi[k]) return false;
      continue;
    }
    double a = (lo[k] - o[k]) / dir[k], b = (hi[k] - o[k]) / dir[k];
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
  }
  if (t_hit) *t_hit = t0;
  return t0 <= t1;
}

// taps: ShadowOptions::filter_taps, 1 (llvmpipe's automatic choice) and 4.
void check_floating_cube_shadow(GlContext& context, int taps) {
  Scene scene;
  Material white = matte_material(glm::vec3(0.8f));
  add_draw(scene, add_primitive(scene, make_quad({4, 4}), add_material(scene, white)),
           glm::rotate(glm::mat4(1.0f), -float(M_PI) / 2, glm::vec3(1, 0, 0)));  // normal +Y, y = 0
  add_draw(scene, add_primitive(scene, make_cube(0.5f), add_material(scene, emissive_material({1, 0, 0}))),
           glm::translate(glm::mat4(1.0f), glm::vec3(0, 1.5f, 0)));
  const glm::dvec3 d = glm::normalize(glm::dvec3(0.4, -1, 0.25));
  Light sun;
  sun.type = Light::Type::Directional;
  sun.intensity = 3.0f;
  sun.direction = glm::vec3(d);
  scene.lights.push_back(sun);
  RendererOptions options;
  options.ambient = 0.0f;  // shadowed plane: black
  options.shadows.enabled = true;
  options.shadows.filter_taps = taps;
  const ViewCamera camera{{0, 7, 4}, glm::dvec3(0.4, 0, 0.3) - glm::dvec3(0, 7, 4), {0, 1, 0}, 50};
  const int w = 128, h = 128;
  const Frame on = render_scene(context, scene, options, camera, w, h, 0, "shadow_cube_on_" + std::to_string(taps));
  ASSERT_TRUE(on.ok()) << on.error;
  options.shadows.enabled = false;
  const Frame off = render_scene(context, scene, options, camera, w, h, 0, "shadow_cube_off");
  ASSERT_TRUE(off.ok()) << off.error;

  const glm::dmat3 eye_to_world = glm::transpose(glm::dmat3(view_matrix(camera)));
  const double tan_half = std::tan(camera.fov_y_deg * M_PI / 360);
  int both = 0, either = 0, lit_checked = 0;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const glm::dvec3 eye_dir(((x + 0.5) / w * 2 - 1) * tan_half * w / h, (1 - (y + 0.5) / h * 2) * tan_half, -1);
      const glm::dvec3 dir = eye_to_world * eye_dir;
      if (hits_box(camera.position, dir, kCubeMin, kCubeMax) || dir.y >= 0) continue;  // not the plane
      const glm::dvec3 p = camera.position + dir * (-camera.position.y / dir.y);
      if (std::abs(p.x) > 4 || std::abs(p.z) > 4) continue;
      const bool expected = hits_box(p, -d, kCubeMin, kCubeMax);
      const Rgba8 c = on.at(x, y);
      const bool dark = c.g < off.at(x, y).g / 2;  // below half the unshadowed value: in shadow
      both += expected && dark;
      either += expected || dark;
      // Lit plane 3+ pixels (about 15 cm) from the shadow: exactly the shadows-off frame, no acne.
      bool near_edge = false;
      for (int k = 0; k < 16 && !near_edge; ++k) {
        const double a = 2 * M_PI * k / 16, r = 3.0 * 0.06;  // ~0.06 m per pixel at this distance
        near_edge = hits_box(p + glm::dvec3(r * std::cos(a), 0, r * std::sin(a)), -d, kCubeMin, kCubeMax);
      }
      if (!expected && !near_edge) {
        ++lit_checked;
        EXPECT_LE(max_channel_difference(c, off.at(x, y)), 1) << "acne at " << x << "," << y;
      }
    }
  }
  ASSERT_GT(either, 200) << "the shadow should cover a few hundred pixels";
  const double iou = double(both) / either;
  // 0.95: the map's texels are a few mm against ~6 cm pixels, so only pixels whose centers lie
  // within the PCF blur plus normal offset (~1 cm) of the exact edge can flip: a few of the ~80
  // boundary pixels of the ~416-pixel shadow (measured: 0.998). A shadow shifted by one pixel
  // changes about 20 boundary pixels on each of two sides: IoU ~0.9, which fails.
  EXPECT_GE(iou, 0.95) << both << " / " << either;
  std::cout << taps << " filter taps: IoU " << iou << " (" << both << " / " << either << " pixels)\n";
  EXPECT_GT(lit_checked, 5000);
}

TEST(ShadowRender, FloatingCubeShadowCoversTheRayCastPixelsAndTheLitPlaneHasNoAcne) {
  auto context = create_offscreen_context({});  // OSMesa
  ASSERT_TRUE(context) << context.error().message();
  for (int taps : {1, 4}) {
    SCOPED_TRACE(std::to_string(taps) + " filter taps");
    check_floating_cube_shadow(**context, taps);
  }
}

}  // namespace
}  // namespace flythrough::test
