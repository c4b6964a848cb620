// Geometry queries (inspect/geometry_index.h, path_check.h) on scenes with known answers: clearance from a
// plane and a box, a thin quad crossed between two frames, a wall nearer than the near plane, and a
// sensitivity case that fails when a triangle is left out of the index.
#include "inspect/geometry_index.h"
#include "inspect/path_check.h"
#include "inspect/posed_geometry.h"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

namespace flythrough {
namespace {

// A scene of one draw per quad (two triangles each), in world space.
struct QuadScene {
  Scene scene;
  void add_quad(glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 d, glm::mat4 world = glm::mat4(1.0f)) {
    Primitive prim;
    prim.positions = {a, b, c, d};
    prim.indices = {0, 1, 2, 0, 2, 3};
    scene.primitives.push_back(prim);
    DrawInstance draw;
    draw.primitive = int(scene.primitives.size()) - 1;
    draw.world = world;
    scene.draws.push_back(draw);
  }
  // The six faces of the box [lo, hi].
  void add_box(glm::vec3 lo, glm::vec3 hi) {
    const auto v = [&](int x, int y, int z) { return glm::vec3(x ? hi.x : lo.x, y ? hi.y : lo.y, z ? hi.z : lo.z); };
    add_quad(v(0, 0, 0), v(1, 0, 0), v(1, 1, 0), v(0, 1, 0));
    add_quad(v(0, 0, 1), v(1, 0, 1), v(1, 1, 1), v(0, 1, 1));
    add_quad(v(0, 0, 0), v(0, 1, 0), v(0, 1, 1), v(0, 0, 1));
    add_quad(v(1, 0, 0), v(1, 1, 0), v(1, 1, 1), v(1, 0, 1));
    add_quad(v(0, 0, 0), v(1, 0, 0), v(1, 0, 1), v(0, 0, 1));
    add_quad(v(0, 1, 0), v(1, 1, 0), v(1, 1, 1), v(0, 1, 1));
  }
};

GeometryIndex index_of(const Scene& scene) {
  TriangleSoup soup;
  pose_triangles(scene, nullptr, soup);
  auto index = GeometryIndex::create();
  EXPECT_TRUE(index);
  index->set_triangles(soup);
  return std::move(*index);
}

// Geometry is float: distances to ~1e-6 relative of the coordinates.
constexpr double kFloatTolerance = 1e-5;

TEST(Clearance, FromAPlaneIsTheHeightAbove) {
  QuadScene q;
  q.add_quad({-10, 0, -10}, {10, 0, -10}, {10, 0, 10}, {-10, 0, 10});
  const GeometryIndex index = index_of(q.scene);
  for (double h : {0.25, 1.0, 3.5}) {
    const auto near = index.nearest({1.5, h, -2});
    ASSERT_TRUE(near);
    EXPECT_NEAR(near->distance, h, kFloatTolerance);
    EXPECT_NEAR(near->point.y, 0, kFloatTolerance);
  }
  // Beyond the plane's edge: the distance to the edge.
  EXPECT_NEAR(index.nearest({13, 4, 0})->distance, 5, kFloatTolerance);
}

TEST(Clearance, FromABoxInsideAndOutside) {
  QuadScene q;
  q.add_box({0, 0, 0}, {4, 2, 6});
  const GeometryIndex index = index_of(q.scene);
  EXPECT_NEAR(index.nearest({1, 1, 3})->distance, 1, kFloatTolerance);  // inside: nearest face x = 0
  EXPECT_NEAR(index.nearest({2, 5, 3})->distance, 3, kFloatTolerance);  // above the top face
  EXPECT_NEAR(index.nearest({7, 6, 10})->distance, 5 * std::sqrt(1.0 + 16.0 / 25), kFloatTolerance);  // corner
  EXPECT_FALSE(index_of(Scene{}).nearest({0, 0, 0}));  // no geometry: no clearance
}

// A straight path along x at 1 unit/s, 30 fps: a thin quad at x = 5.04 is crossed between frames 151 and 152
// (t = 5.033 and 5.067), nearest 151 (5.04 s is frame 151.2).
PathSpec straight_path() {
  PathSpec spec;
  spec.duration = 10;
  spec.fps = 30;
  spec.curve.points = {KnotSpec{{0, 1, 0}, {}, {}}, KnotSpec{{10, 1, 0}, {}, {}}};
  return spec;
}

CheckSettings all_frames(const CameraPath& path) {
  CheckSettings settings;
  settings.fps = path.fps();
  for (int k = 0; k < frame_count(path.duration(), path.fps(), false); ++k) settings.frames.push_back(k);
  return settings;
}

TEST(Collision, AThinQuadBetweenTwoFramesIsFoundOnTheRightFrame) {
  QuadScene q;
  const float x = 5.04f;
  q.add_quad({x, -5, -5}, {x, 5, -5}, {x, 5, 5}, {x, -5, 5});
  const auto path = CameraPath::build(straight_path());
  ASSERT_TRUE(path);
  const auto check = check_path(*path, q.scene, nullptr, all_frames(*path));
  ASSERT_TRUE(check);
  ASSERT_EQ(check->collision_frames, std::vector<int>{151});  // 5.04 s * 30 = 151.2
  // Nothing between the frames when the quad is beside the path.
  QuadScene beside;
  beside.add_quad({x, 2, -5}, {x, 5, -5}, {x, 5, 5}, {x, 2, 5});
  EXPECT_TRUE(check_path(*path, beside.scene, nullptr, all_frames(*path))->collision_frames.empty());
}

// Sensitivity: the same crossing with the quad's triangle that the path crosses left out of the index is
// not found, so the test above depends on the query seeing every triangle.
TEST(Collision, ATriangleLeftOutIsNotFound) {
  QuadScene q;
  q.add_quad({5.04f, -5, -5}, {5.04f, 5, -5}, {5.04f, 5, 5}, {5.04f, -5, 5});
  TriangleSoup soup;
  pose_triangles(q.scene, nullptr, soup);
  auto index = GeometryIndex::create();
  ASSERT_TRUE(index);
  index->set_triangles(soup);
  ASSERT_TRUE(index->first_hit({0, 1, 0}, {10, 1, 0}));
  int crossed = -1;
  for (int t = 0; t < 2; ++t) {
    TriangleSoup one = soup;
    one.indices.erase(one.indices.begin() + 3 * t, one.indices.begin() + 3 * t + 3);
    index->set_triangles(one);
    if (!index->first_hit({0, 1, 0}, {10, 1, 0})) crossed = t;
  }
  EXPECT_GE(crossed, 0);  // leaving out the crossed triangle loses the hit
}

TEST(NearClip, AWallNearerThanTheNearPlaneIsFound) {
  QuadScene q;
  // The camera at the origin looks down -z (follow mode on a path along -z); a wall 0.05 ahead.
  q.add_quad({-5, -5, -0.05f}, {5, -5, -0.05f}, {5, 5, -0.05f}, {-5, 5, -0.05f});
  PathSpec spec;
  spec.duration = 1;
  spec.curve.points = {KnotSpec{{0, 0, 0}, {}, {}}, KnotSpec{{0, 0, -0.01}, {}, {}}};
  const auto path = CameraPath::build(spec);
  ASSERT_TRUE(path);
  CheckSettings settings;
  settings.frames = {0};
  settings.near_plane = [](const CameraSample&, const Aabb&) { return 0.1; };
  const auto check = check_path(*path, q.scene, nullptr, settings);
  ASSERT_TRUE(check);
  EXPECT_EQ(check->near_clip_frames, std::vector<int>{0});
  EXPECT_DOUBLE_EQ(check->frames[0].coverage, 1.0);
  settings.near_plane = [](const CameraSample&, const Aabb&) { return 0.01; };  // the wall is past this near plane
  EXPECT_TRUE(check_path(*path, q.scene, nullptr, settings)->near_clip_frames.empty());
}

TEST(Coverage, HalfTheViewOnAHalfPlane) {
  QuadScene q;
  // x >= 0 half of the view at z = -10 (camera at the origin looking down -z; the grid's 32 columns split 16/16).
  q.add_quad({0, -100, -10}, {100, -100, -10}, {100, 100, -10}, {0, 100, -10});
  PathSpec spec;
  spec.duration = 1;
  spec.curve.points = {KnotSpec{{0, 0, 0}, {}, {}}, KnotSpec{{0, 0, -0.01}, {}, {}}};
  const auto path = CameraPath::build(spec);
  CheckSettings settings;
  settings.frames = {0};
  EXPECT_DOUBLE_EQ(check_path(*path, q.scene, nullptr, settings)->frames[0].coverage, 0.5);
}

TEST(PosedGeometry, InstancesAndWorldMatricesPlaceTheTriangles) {
  QuadScene q;
  q.add_quad({0, 0, 0}, {1, 0, 0}, {1, 0, 1}, {0, 0, 1}, glm::translate(glm::mat4(1.0f), {0, 3, 0}));
  q.scene.draws[0].instances = {glm::mat4(1.0f), glm::translate(glm::mat4(1.0f), {10, 0, 0})};
  TriangleSoup soup;
  pose_triangles(q.scene, nullptr, soup);
  ASSERT_EQ(soup.triangle_count(), 4u);
  EXPECT_FLOAT_EQ(soup.vertices[0].y, 3);
  EXPECT_FLOAT_EQ(soup.vertices[4].x, 10);
}

// Morph targets and the pose's node matrices move the triangles the queries see (the renderer's rules).
TEST(PosedGeometry, MorphWeightsAndPoseMatricesMoveTheTriangles) {
  QuadScene q;
  q.add_quad({0, 0, 0}, {1, 0, 0}, {1, 0, 1}, {0, 0, 1});
  MorphTarget up;
  up.positions.assign(4, glm::vec3(0, 2, 0));
  q.scene.primitives[0].targets = {up};
  q.scene.draws[0].node = 0;
  q.scene.draws[0].weights = {0.25f};
  q.scene.node_world = {glm::mat4(1.0f)};
  TriangleSoup soup;
  pose_triangles(q.scene, nullptr, soup);
  EXPECT_FLOAT_EQ(soup.vertices[0].y, 0.5f);  // rest: the draw's weights
  ScenePose pose;
  pose.node_world = {glm::translate(glm::mat4(1.0f), {0, 10, 0})};
  pose.node_weights = {{1.0f}};
  pose_triangles(q.scene, &pose, soup);
  EXPECT_FLOAT_EQ(soup.vertices[0].y, 12.0f);  // the pose's weight and matrix
  auto index = GeometryIndex::create();
  ASSERT_TRUE(index);
  index->set_triangles(soup);
  EXPECT_NEAR(index->nearest({0.5, 15, 0.5})->distance, 3, kFloatTolerance);
  pose.node_world = {glm::translate(glm::mat4(1.0f), {0, 5, 0})};
  pose_triangles(q.scene, &pose, soup);
  index->set_triangles(soup);  // same triangles: refitted in place
  EXPECT_NEAR(index->nearest({0.5, 15, 0.5})->distance, 8, kFloatTolerance);
}

// A skinned draw follows its joints: sum_k w_k node_world[joint k] inverseBind_k p.
TEST(PosedGeometry, SkinsFollowTheirJoints) {
  QuadScene q;
  q.add_quad({0, 0, 0}, {1, 0, 0}, {1, 0, 1}, {0, 0, 1});
  Primitive& prim = q.scene.primitives[0];
  prim.joints0.assign(4, glm::u16vec4(0, 1, 0, 0));
  prim.weights0.assign(4, glm::vec4(0.5f, 0.5f, 0, 0));
  Skin skin;
  skin.joints = {0, 1};
  skin.inverse_bind = {glm::mat4(1.0f), glm::mat4(1.0f)};
  q.scene.skins = {skin};
  q.scene.draws[0].skin = 0;
  q.scene.node_world = {glm::translate(glm::mat4(1.0f), {0, 2, 0}), glm::translate(glm::mat4(1.0f), {0, 4, 0})};
  TriangleSoup soup;
  pose_triangles(q.scene, nullptr, soup);
  EXPECT_FLOAT_EQ(soup.vertices[0].y, 3.0f);  // halfway between the joints' 2 and 4
}

}  // namespace
}  // namespace flythrough
