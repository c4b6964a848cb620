// Optical flow from posed geometry (inspect/surface_flow.h) against closed forms: a camera moving
// sideways past a wall at distance d moves every pixel by -dx * f / d; a quad moving under a still
// camera moves by its speed times f / d; a triangle dropped at the other time (non-finite vertex)
// does not shift the others (source ids); occlusion and off-screen points are marked; and a
// sensitivity case (the other camera swapped for this one) fails the closed form.
#include "inspect/surface_flow.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <utility>

namespace flythrough {
namespace {

// Quads of two triangles each, one draw per quad, in world space.
Scene quads(const std::vector<std::array<glm::vec3, 4>>& list) {
  Scene scene;
  for (const auto& q : list) {
    Primitive prim;
    prim.positions = {q[0], q[1], q[2], q[3]};
    prim.indices = {0, 1, 2, 0, 2, 3};
    scene.primitives.push_back(prim);
    DrawInstance draw;
    draw.primitive = int(scene.primitives.size()) - 1;
    scene.draws.push_back(draw);
  }
  return scene;
}

// A quad in the plane z = z0, [x0, x1] x [y0, y1].
std::array<glm::vec3, 4> quad_z(float x0, float x1, float y0, float y1, float z0) {
  return {glm::vec3(x0, y0, z0), glm::vec3(x1, y0, z0), glm::vec3(x1, y1, z0), glm::vec3(x0, y1, z0)};
}

// Looking down -z from (x, 0, z), 60 degrees vertical, 64x48.
FlowCamera camera_at(double x, double z = 10) {
  FlowCamera c;
  c.eye = {x, 0, z};
  c.tan_half_fov_y = std::tan(M_PI / 6);
  c.width = 64;
  c.height = 48;
  c.near_plane = 0.01;
  return c;
}

double focal_px(const FlowCamera& c) { return 0.5 * c.height / c.tan_half_fov_y; }

std::shared_ptr<const PosedSurfaces> posed(const Scene& scene) {
  auto p = posed_surfaces(scene, nullptr);
  EXPECT_TRUE(p);
  return *p;
}

// float32 storage of flows of a few pixels, and float geometry: 1e-4 px.
constexpr double kFlowTolerance = 1e-4;

TEST(SurfaceFlow, SidewaysCameraPastAWallIsMinusDxFOverD) {
  const auto wall = posed(quads({quad_z(-100, 100, -100, 100, 0)}));
  const FlowCamera from = camera_at(0), to = camera_at(0.25);
  const FlowField f = surface_flow(*wall, from, *wall, to);
  const double expected = -0.25 * focal_px(from) / 10;
  for (std::size_t i = 0; i < f.x.size(); ++i) {
    ASSERT_EQ(f.valid[i], 1) << i;
    const double x = double(i % 64) + 0.5;  // the left column leaves the image: off screen
    EXPECT_EQ(f.occluded[i], x + expected < 0 ? 1 : 0) << i;
    EXPECT_NEAR(f.x[i], expected, kFlowTolerance) << i;
    EXPECT_NEAR(f.y[i], 0, kFlowTolerance) << i;
  }
  // Sensitivity: the other camera swapped for this one gives no flow, far from the closed form.
  const FlowField same = surface_flow(*wall, from, *wall, from);
  EXPECT_GT(std::abs(same.x[0] - expected), 1.0);
}

TEST(SurfaceFlow, AQuadMovingUnderAStillCameraMovesBySpeedTimesFOverD) {
  const Scene at0 = quads({quad_z(-100, 100, -100, 100, -5), quad_z(-1, 1, -1, 1, 0)});
  const Scene at1 = quads({quad_z(-100, 100, -100, 100, -5), quad_z(-0.7f, 1.3f, -1, 1, 0)});  // +0.3 in x
  const FlowCamera c = camera_at(0);
  const FlowField f = surface_flow(*posed(at0), c, *posed(at1), c);
  const std::size_t centre = 24 * 64 + 32;
  EXPECT_NEAR(f.x[centre], 0.3 * focal_px(c) / 10, kFlowTolerance);
  EXPECT_NEAR(f.y[centre], 0, kFlowTolerance);
  EXPECT_EQ(f.occluded[centre], 0);
  const std::size_t corner = 0;  // the backdrop, still: no flow
  EXPECT_NEAR(f.x[corner], 0, kFlowTolerance);
  EXPECT_EQ(f.valid[corner], 1);
}

TEST(SurfaceFlow, ATriangleDroppedAtTheOtherTimeShiftsNoOther) {
  const Scene at0 = quads({quad_z(-1, 1, -1, 1, 3), quad_z(-100, 100, -100, 100, 0)});
  Scene at1 = quads({quad_z(-1, 1, -1, 1, 3), quad_z(-99.9f, 100.1f, -100, 100, 0)});  // backdrop +0.1 in x
  at1.primitives[0].positions[0].x = std::numeric_limits<float>::quiet_NaN();          // both small triangles drop
  const auto there = posed(at1);
  ASSERT_EQ(there->soup.triangle_count(), 2u);
  const FlowCamera c = camera_at(0);
  const FlowField f = surface_flow(*posed(at0), c, *there, c);
  EXPECT_NEAR(f.x[0], 0.1 * focal_px(c) / 10, kFlowTolerance) << "the backdrop found by its source id";
  const std::size_t centre = 24 * 64 + 32;  // the small quad: gone at the other time
  EXPECT_EQ(f.valid[centre], 0);
  EXPECT_EQ(f.occluded[centre], 1);
}

TEST(SurfaceFlow, HiddenAndOffScreenPointsAreOccluded) {
  // A wall at z = 0 and, in the second pose only, a small quad in front of its centre.
  const Scene at0 = quads({quad_z(-100, 100, -100, 100, 0), quad_z(50, 51, 50, 51, 5)});
  const Scene at1 = quads({quad_z(-100, 100, -100, 100, 0), quad_z(-1, 1, -1, 1, 5)});
  const FlowCamera c = camera_at(0);
  const FlowField f = surface_flow(*posed(at0), c, *posed(at1), c);
  const std::size_t centre = 24 * 64 + 32, corner = 0;
  EXPECT_EQ(f.valid[centre], 1);
  EXPECT_EQ(f.occluded[centre], 1) << "behind the quad";
  EXPECT_EQ(f.occluded[corner], 0);
  // A camera turned away: every point off screen.
  FlowCamera away = c;
  away.eye = {500, 0, 10};
  const FlowField off = surface_flow(*posed(at0), c, *posed(at0), away);
  EXPECT_EQ(off.occluded[centre], 1);
  EXPECT_EQ(off.valid[centre], 1);
}

// The renderer culls the back of a single-sided material: a quad turned away from the camera is passed
// through (the backdrop's flow shows), unless its material is double-sided; nor does it occlude.
TEST(SurfaceFlow, CulledBackFacesAreSeenThroughAsTheRendererDoes) {
  const auto turned = [](float x) {  // wound clockwise seen from +z: its front faces -z
    std::array<glm::vec3, 4> q = quad_z(-1 + x, 1 + x, -1, 1, 5);
    std::swap(q[1], q[3]);
    return q;
  };
  const Scene at0 = quads({quad_z(-100, 100, -100, 100, 0), turned(0)});
  Scene at1 = quads({quad_z(-99.9f, 100.1f, -100, 100, 0), turned(0.5f)});  // backdrop +0.1, quad +0.5 in x
  const FlowCamera c = camera_at(0);
  const std::size_t centre = 24 * 64 + 32;
  const FlowField single = surface_flow(*posed(at0), c, *posed(at1), c);
  EXPECT_NEAR(single.x[centre], 0.1 * focal_px(c) / 10, kFlowTolerance) << "the backdrop behind the culled quad";
  EXPECT_EQ(single.occluded[centre], 0) << "a culled face does not occlude";
  Scene both0 = at0, both1 = at1;
  for (Scene* s : {&both0, &both1}) {
    s->materials.resize(1);
    s->materials[0].double_sided = true;
  }
  const FlowField doubled = surface_flow(*posed(both0), c, *posed(both1), c);
  EXPECT_NEAR(doubled.x[centre], 0.5 * focal_px(c) / 5, kFlowTolerance) << "the double-sided quad itself";
}

TEST(SurfaceFlow, EmptyFlowIsZeroAndInvalid) {
  const FlowField f = empty_flow(3, 2);
  ASSERT_EQ(f.x.size(), 6u);
  for (std::size_t i = 0; i < 6; ++i) EXPECT_TRUE(f.x[i] == 0 && f.y[i] == 0 && f.valid[i] == 0 && f.occluded[i] == 0);
}

}  // namespace
}  // namespace flythrough
