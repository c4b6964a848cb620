// SceneRenderer::set_pose (rigid node animation, render/draw_pose.h) through OSMesa: a posed draw
// gives the same bytes as a renderer created with the draw already there (world, winding, bounds);
// culling follows the pose; an empty pose, and a renderer that never got one, draw the rest pose.
#include "render/render_target.h"
#include "render/scene_renderer.h"
#include "scene/pose.h"
#include "scene_builders.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

namespace flythrough::test {
namespace {

class ScenePoseTest : public ::testing::Test {
 protected:
  void SetUp() override {
    auto r = create_offscreen_context({});  // OSMesa
    ASSERT_TRUE(r) << r.error().message();
    context_ = std::move(*r);
  }

  // One cube on glTF node 0, placed by `world`.
  static Scene cube_at(const glm::mat4& world) {
    Scene scene;
    const int cube =
        add_primitive(scene, make_cube(0.5f), add_material(scene, matte_material({0.8f, 0.5f, 0.2f}, 0.5f)));
    add_draw(scene, cube, world);
    scene.draws.back().node = 0;
    return scene;
  }

  // Draws `scene` with `poses` applied in turn (the last one stays) and reads the frame back.
  std::vector<std::uint8_t> draw(const Scene& scene, const std::vector<ScenePose>& poses,
                                 SceneRenderer::Stats* stats = nullptr) {
    auto renderer = SceneRenderer::create(*context_, scene, {});
    EXPECT_TRUE(renderer) << renderer.error().message();
    auto target = RenderTarget::create(*context_, {.width = 48, .height = 40, .samples = 4});
    EXPECT_TRUE(target) << target.error().message();
    const ViewCamera camera{{0, 0, 0}, {0, 0, -1}, {0, 1, 0}, 50};
    for (const ScenePose& pose : poses) {
      renderer->set_pose(pose);
      EXPECT_TRUE(renderer->draw(*target, camera));  // an earlier pose must not leave anything behind
    }
    EXPECT_TRUE(renderer->draw(*target, camera));
    if (stats) *stats = renderer->last_stats();
    auto rgba = target->read_rgba8();
    EXPECT_TRUE(rgba);
    return rgba ? *rgba : std::vector<std::uint8_t>{};
  }

  std::unique_ptr<GlContext> context_;
};

glm::mat4 placed(glm::vec3 at, float turn, glm::vec3 scale = glm::vec3(1)) {
  return glm::scale(glm::rotate(glm::translate(glm::mat4(1.0f), at), turn, glm::vec3(0.3f, 1, 0.2f)), scale);
}

ScenePose pose_of(const glm::mat4& world) { return ScenePose{{world}, {{}}}; }

TEST_F(ScenePoseTest, PosedDrawEqualsADrawCreatedThere) {
  const glm::mat4 rest = placed({0, 0, -3}, 0.0f);
  const glm::mat4 moved = placed({0.6f, 0.2f, -3.5f}, 0.9f);
  const auto posed = draw(cube_at(rest), {pose_of(moved)});
  EXPECT_TRUE(posed == draw(cube_at(moved), {})) << "same bytes as a renderer created with the moved cube";
  EXPECT_FALSE(posed == draw(cube_at(rest), {})) << "the pose moved it";
}

TEST_F(ScenePoseTest, MirroringPoseFlipsTheWinding) {
  const glm::mat4 mirrored = placed({0.2f, 0, -3}, 0.5f, {-1, 1, 1});
  EXPECT_TRUE(draw(cube_at(placed({0, 0, -3}, 0.0f)), {pose_of(mirrored)}) == draw(cube_at(mirrored), {}));
}

TEST_F(ScenePoseTest, CullingFollowsThePose) {
  SceneRenderer::Stats stats;
  draw(cube_at(placed({0, 0, -3}, 0.0f)), {pose_of(placed({40, 0, -3}, 0.0f))}, &stats);
  EXPECT_EQ(stats.culled, 1u);
  EXPECT_EQ(stats.draw_calls, 0u);
  draw(cube_at(placed({40, 0, -3}, 0.0f)), {pose_of(placed({0, 0, -3}, 0.0f))}, &stats);
  EXPECT_EQ(stats.culled, 0u);
  EXPECT_EQ(stats.draw_calls, 1u);
}

TEST_F(ScenePoseTest, EmptyPoseIsTheRestPoseByteForByte) {
  const Scene scene = cube_at(placed({0, 0, -3}, 0.4f));
  EXPECT_TRUE(draw(scene, {pose_of(placed({0.5f, 0, -4}, 1.0f)), ScenePose{}}) == draw(scene, {}));
}

TEST_F(ScenePoseTest, NodesPastThePoseStayAtRest) {
  const auto two_cubes = [](const glm::mat4& first) {
    Scene scene = cube_at(first);
    add_draw(scene, 0, placed({0.8f, 0, -3}, 0.0f));
    scene.draws.back().node = 1;
    return scene;
  };
  // node_world covers node 0 only: node 1's cube stays where it was loaded.
  const ScenePose short_pose = pose_of(placed({-0.8f, 0.3f, -3}, 0.2f));
  EXPECT_TRUE(draw(two_cubes(placed({-0.8f, 0, -3}, 0.0f)), {short_pose}) ==
              draw(two_cubes(placed({-0.8f, 0.3f, -3}, 0.2f)), {}));
}

}  // namespace
}  // namespace flythrough::test
