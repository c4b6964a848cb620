// Shadow maps (src/render/shadow_fit.h, shadow_maps.h): the fitting math GL-free (every caster and
// every visible receiver inside the light's clip volume, snapping that keeps the projection while the
// camera moves a little, the spot cone inside its frustum), and through OSMesa a floating cube over
// a plane whose rendered shadow covers the pixels a ray cast says it should, with no acne on the lit
// plane (it matches the shadows-off frame there); point lights: the layer budget, each cube face
// holding its directions, and a small cube between a point light and a plate along each of the 6
// axes casting the square similar triangles give (a check that fails with the shadows off).
#include "render/camera_view.h"
#include "render/pbr_program.h"
#include "render/shadow_fit.h"
#include "render/shadow_maps.h"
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
    const DoubleAabb scene =
        box(lo, lo + glm::dvec3(1 + 50 * (u(rng) + 1), 0.01 + 5 * (u(rng) + 1), 1 + 50 * (u(rng) + 1)));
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

Light light_of(Light::Type type) {
  Light light;
  light.type = type;
  return light;
}

// The budget is counted in lights (the first 4 cast), each taking 1 layer, or 6 for a point light.
TEST(ShadowFit, LayerBudgetIsOnePerDirectionalOrSpotAndSixPerPointLight) {
  const Light sun = light_of(Light::Type::Directional), spot = light_of(Light::Type::Spot);
  const Light bulb = light_of(Light::Type::Point);
  ShadowOptions on{.enabled = true};
  EXPECT_EQ(shadow_layer_count(on, {sun, spot}), 2);
  EXPECT_EQ(shadow_layer_count(on, {bulb}), 6);
  EXPECT_EQ(shadow_layer_count(on, {sun, bulb, spot, bulb, bulb}), 1 + 6 + 1 + 6) << "the 5th light casts none";
  EXPECT_EQ(shadow_layer_count(on, {}), 0);
  EXPECT_EQ(shadow_layer_count(ShadowOptions{}, {bulb}), 0) << "shadows off";
  EXPECT_EQ(shadow_feature(on, {sun, spot}, true) & kShadowPoint, 0u) << "no point light: the programs of before";
  EXPECT_EQ(shadow_feature(on, {sun, spot, bulb}, true), kShadows | kShadowPoint);
  EXPECT_EQ(shadow_feature(on, {sun, spot, sun, sun, bulb}, true), kShadows) << "a 5th light casts none";
  // --point-shadows off: as before point shadows, a point light keeps one unused layer and casts none.
  const ShadowOptions no_point{.enabled = true, .point_lights = false};
  EXPECT_EQ(shadow_layer_count(no_point, {bulb}), 0);
  EXPECT_EQ(shadow_layer_count(no_point, {sun, bulb, spot}), 3);
  EXPECT_EQ(shadow_feature(no_point, {sun, bulb}, true), kShadows);
}

// Every point of the scene lies in the clip volume of the face point_shadow_face (the shader's
// choice) picks, inside the face's widened square, between its near and far planes.
TEST(ShadowFit, PointFacesHoldTheirDirections) {
  const DoubleAabb scene = box({-5, -3, -4}, {6, 4, 5});
  const glm::dvec3 light(0.5, 0.5, -0.5);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0, 1);
  int per_face[kPointFaces] = {};
  for (int i = 0; i < 3000; ++i) {
    const glm::dvec3 p = scene.min + (scene.max - scene.min) * glm::dvec3(u(rng), u(rng), u(rng));
    if (glm::length(p - light) < 0.01) continue;
    const int face = point_shadow_face(p - light);
    ++per_face[face];
    const auto fit = fit_point_shadow(scene, light, 0.0, face, 512);
    ASSERT_TRUE(fit);
    const glm::dvec3 c = to_clip(*fit, p);
    // 1 / (1 + 4 / 512): the face is widened by 2 texels a side, so its own directions stay inside.
    EXPECT_LE(std::max(std::abs(c.x), std::abs(c.y)), 1.0 / (1.0 + 4.0 / 512) + 1e-12) << i;
    EXPECT_TRUE(inside_clip(c)) << i << " face " << face;
  }
  for (int face = 0; face < kPointFaces; ++face) EXPECT_GT(per_face[face], 50) << face;
  EXPECT_EQ(point_shadow_face({1, 1, 1}), 0) << "ties: x first";
  EXPECT_EQ(point_shadow_face({0, -2, 1}), 3);
  EXPECT_EQ(point_shadow_face({0.1, 0.2, -0.3}), 5);
  // A range shorter than the scene ends the far plane there (the light is 0 past it).
  const auto ranged = fit_point_shadow(scene, light, 2.0, 0, 512);
  ASSERT_TRUE(ranged);
  EXPECT_NEAR(to_clip(*ranged, light + glm::dvec3(2, 0, 0)).z, 1.0, 1e-9);
  EXPECT_FALSE(fit_point_shadow(DoubleAabb{}, light, 0.0, 0, 512));
  EXPECT_FALSE(fit_point_shadow(scene, light, 0.0, 6, 512));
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

// A point light at the origin, a cube of half-size 0.25 centred 1.5 m along `axis` and an 8 x 8 m
// plate 3 m along it facing the light: by similar triangles the cube's face nearest the light (at
// 1.25 m) throws a square of half-size 0.25 * 3 / 1.25 = 0.6 m centred on the axis (the rest of
// the cube falls inside it). Returns the IoU of the dark plate pixels and that square; counts lit
// plate pixels 0.15 m (3 pixels) or more outside the square that differ from `off` (acne).
struct PointShadowCheck {
  double iou = 0.0;
  int shadow_pixels = 0, lit_checked = 0, acne = 0;
};

constexpr double kPlateDistance = 3.0, kCubeDistance = 1.5, kCubeHalf = 0.25;
constexpr double kSquareHalf = kCubeHalf * kPlateDistance / (kCubeDistance - kCubeHalf);

// Two unit vectors with (side, up, -axis) a right-handed frame: the plate's x, y and normal.
std::pair<glm::dvec3, glm::dvec3> across(const glm::dvec3& axis) {
  const glm::dvec3 helper = std::abs(axis.y) > 0.5 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
  const glm::dvec3 side = glm::normalize(glm::cross(helper, -axis));
  return {side, glm::cross(-axis, side)};
}

ViewCamera point_camera(const glm::dvec3& axis) {
  const auto [side, up] = across(axis);
  // Behind the light and off the axis, so the cube hides little of its shadow; 90 degrees wide, so
  // the plate's parts on the 4 neighbouring faces (past 3 m off the axis) show too.
  const glm::dvec3 eye = -0.5 * axis + 1.2 * side + 0.9 * up;
  return ViewCamera{eye, kPlateDistance * axis - eye, up, 90};
}

PointShadowCheck check_point_shadow(const Frame& on, const Frame& off, const glm::dvec3& axis) {
  const auto [side, up] = across(axis);
  const ViewCamera camera = point_camera(axis);
  const glm::dvec3 cube_min = kCubeDistance * axis - glm::dvec3(kCubeHalf),
                   cube_max = kCubeDistance * axis + glm::dvec3(kCubeHalf);
  const glm::dmat3 eye_to_world = glm::transpose(glm::dmat3(view_matrix(camera)));
  const double tan_half = std::tan(camera.fov_y_deg * M_PI / 360);
  PointShadowCheck out;
  int both = 0, either = 0;
  for (int y = 0; y < on.height; ++y) {
    for (int x = 0; x < on.width; ++x) {
      const glm::dvec3 eye_dir(((x + 0.5) / on.width * 2 - 1) * tan_half * on.width / on.height,
                               (1 - (y + 0.5) / on.height * 2) * tan_half, -1);
      const glm::dvec3 dir = eye_to_world * eye_dir;
      const double along = glm::dot(dir, axis);
      if (along <= 0 || hits_box(camera.position, dir, cube_min, cube_max)) continue;  // not the plate
      const glm::dvec3 p = camera.position + dir * ((kPlateDistance - glm::dot(camera.position, axis)) / along);
      const double u = std::abs(glm::dot(p, side)), v = std::abs(glm::dot(p, up));
      if (u > 4 || v > 4) continue;
      const bool expected = u < kSquareHalf && v < kSquareHalf;
      const bool dark = on.at(x, y).g < off.at(x, y).g / 2;  // below half the unshadowed value
      both += expected && dark;
      either += expected || dark;
      out.shadow_pixels += expected;
      if (std::max(u, v) > kSquareHalf + 0.15) {
        ++out.lit_checked;
        out.acne += max_channel_difference(on.at(x, y), off.at(x, y)) > 1;
      }
    }
  }
  out.iou = either > 0 ? double(both) / either : 0.0;
  return out;
}

TEST(ShadowRender, PointLightCastsTheSimilarTrianglesSquareOnEachOfItsSixFaces) {
  auto context = create_offscreen_context({});  // OSMesa
  ASSERT_TRUE(context) << context.error().message();
  const glm::dvec3 axes[kPointFaces] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (int face = 0; face < kPointFaces; ++face) {
    SCOPED_TRACE("face " + std::to_string(face));
    const glm::dvec3 axis = axes[face];
    ASSERT_EQ(point_shadow_face(axis), face);
    const auto [side, up] = across(axis);
    Scene scene;
    const glm::mat4 plate(
        glm::dmat4(glm::dvec4(side, 0), glm::dvec4(up, 0), glm::dvec4(-axis, 0), glm::dvec4(kPlateDistance * axis, 1)));
    add_draw(scene, add_primitive(scene, make_quad({4, 4}), add_material(scene, matte_material(glm::vec3(0.8f)))),
             plate);
    add_draw(scene,
             add_primitive(scene, make_cube(float(kCubeHalf)), add_material(scene, emissive_material({1, 0, 0}))),
             glm::translate(glm::mat4(1.0f), glm::vec3(kCubeDistance * axis)));
    Light bulb = light_of(Light::Type::Point);
    bulb.intensity = 40.0f;
    scene.lights.push_back(bulb);
    RendererOptions options;
    options.ambient = 0.0f;  // shadowed plate: black
    options.shadows.enabled = true;
    const ViewCamera camera = point_camera(axis);
    const Frame on =
        render_scene(**context, scene, options, camera, 128, 128, 0, "point_shadow_" + std::to_string(face));
    ASSERT_TRUE(on.ok()) << on.error;
    options.shadows.enabled = false;
    const Frame off = render_scene(**context, scene, options, camera, 128, 128, 0, "point_shadow_off");
    ASSERT_TRUE(off.ok()) << off.error;
    const PointShadowCheck check = check_point_shadow(on, off, axis);
    std::cout << "face " << face << ": IoU " << check.iou << " over " << check.shadow_pixels << " shadow pixels, "
              << check.acne << " of " << check.lit_checked << " lit pixels differ\n";
    // About 22 x 22 shadow pixels of ~5.5 cm; the face's texels are ~3 mm, so only pixels whose
    // centres lie within the PCF blur and normal offset (~1 cm) of the exact edge may flip: a few of
    // the ~90 boundary pixels. A square one pixel off moves ~22 boundary pixels on each of two
    // sides: IoU ~0.9, which fails the 0.95.
    EXPECT_GT(check.shadow_pixels, 150);
    EXPECT_GE(check.iou, 0.95);
    EXPECT_GT(check.lit_checked, 3000);
    EXPECT_EQ(check.acne, 0)
        << "lit plate (incl. the neighbouring faces past 45 degrees) must equal the shadows-off frame";
    // Sensitivity: the same check on the frame without point shadows finds no square.
    EXPECT_LT(check_point_shadow(off, off, axis).iou, 0.05);
  }
}

}  // namespace
}  // namespace flythrough::test
