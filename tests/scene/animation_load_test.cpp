// The loader's animation stage (scene/detail/convert_animations.cpp): nodes and their local TRS,
// samplers decoded to our types, and the bad-input rules (docs/animation.md): errors for data that
// cannot be played, warnings (channel dropped) for channels that should not be.
#include "gltf_builder.h"

#include "scene/animate.h"
#include "scene/load_scene.h"

#include <gtest/gtest.h>

namespace flythrough {
namespace {

using namespace flythrough::test;

// A triangle on node 0 (translated to x = 1), ready for animations.
GltfBuilder animated_base() {
  GltfBuilder b;
  const int pos = b.floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3");
  b.scene({b.node({{"mesh", b.mesh({{"POSITION", pos}})}, {"translation", {1, 0, 0}}})});
  return b;
}

// One animation with one channel on `node`.`path`, its sampler over `times` and `values`.
void animate(GltfBuilder& b, int node, const std::string& path, const std::vector<float>& times,
             const std::vector<float>& values, const std::string& type, const std::string& interpolation = "LINEAR") {
  const int in = b.floats(times, "SCALAR");
  const int out = b.floats(values, type);
  b.add("animations", {{"samplers", json::array({{{"input", in}, {"output", out}, {"interpolation", interpolation}}})},
                       {"channels", json::array({{{"sampler", 0}, {"target", {{"node", node}, {"path", path}}}}})}});
}

// The load fails with one line at `where` whose WHAT contains `phrase`.
void expect_error(const GltfBuilder& b, const std::string& where, const std::string& phrase) {
  const Loaded r = load(b);
  ASSERT_FALSE(r);
  EXPECT_EQ(error_text(r).find('\n'), std::string::npos);
  EXPECT_EQ(r.scene.error().where, where) << error_text(r);
  EXPECT_NE(r.scene.error().what.find(phrase), std::string::npos) << error_text(r);
}

TEST(AnimationLoad, NodesAndAChannel) {
  GltfBuilder b = animated_base();
  animate(b, 0, "translation", {0, 1, 2}, {1, 0, 0, 2, 0, 0, 3, 0, 0}, "VEC3");
  const Loaded r = load(b);
  ASSERT_TRUE(r) << error_text(r);
  EXPECT_TRUE(r.warnings.empty()) << warnings_text(r);
  const Scene& s = *r.scene;
  ASSERT_EQ(s.nodes.size(), 1u);
  EXPECT_EQ(s.nodes[0].translation, glm::dvec3(1, 0, 0));
  EXPECT_TRUE(s.nodes[0].reached);
  EXPECT_EQ(s.root_nodes, std::vector<int>{0});
  ASSERT_EQ(s.node_world.size(), 1u);
  EXPECT_TRUE(s.node_world[0] == s.draws[0].world);
  ASSERT_EQ(s.animations.size(), 1u);
  const Animation& a = s.animations[0];
  EXPECT_EQ(a.name, "animations[0]");
  EXPECT_EQ(a.end_time, 2.0);
  ASSERT_EQ(a.channels.size(), 1u);
  EXPECT_EQ(a.channels[0].path, AnimationPath::Translation);
  EXPECT_EQ(a.samplers[0].components, 3);
  EXPECT_EQ(a.samplers[0].times, (std::vector<float>{0, 1, 2}));
  // The pose at t = 1.5 puts the draw's node at x = 2.5, and the rest pose equals the loader's.
  EXPECT_NEAR(evaluate_pose(s, all_animations(s), 1.5).node_world[0][3].x, 2.5f, 1e-6f);
  EXPECT_TRUE(evaluate_pose(s, {}, 0).node_world == s.node_world);
}

TEST(AnimationLoad, CubicSplineNeedsThreeValuesPerKey) {
  GltfBuilder ok = animated_base();
  animate(ok, 0, "scale", {0, 1}, {0, 0, 0, 1, 1, 1, 0, 0, 0, 0, 0, 0, 2, 2, 2, 0, 0, 0}, "VEC3", "CUBICSPLINE");
  ASSERT_TRUE(load(ok)) << error_text(load(ok));
  GltfBuilder bad = animated_base();
  animate(bad, 0, "scale", {0, 1}, {1, 1, 1, 2, 2, 2}, "VEC3", "CUBICSPLINE");
  expect_error(bad, "animations[0].samplers[0].output", "expected 6");
}

// Data that cannot be played: one-line errors at the member that is wrong.
TEST(AnimationLoad, UnplayableDataIsAnError) {
  struct Case {
    int node;
    std::string path;
    std::vector<float> times, values;
    std::string type, where, phrase;
  };
  const std::vector<Case> cases = {
      {0,
       "translation",
       {0, 1, 2},
       {1, 0, 0, 2, 0, 0},
       "VEC3",
       "animations[0].samplers[0].output",
       "has 2 values for 3 keys"},
      {0,
       "translation",
       {0, 1, 1},
       {1, 0, 0, 2, 0, 0, 3, 0, 0},
       "VEC3",
       "animations[0].samplers[0].input",
       "key times must increase"},
      {7,
       "translation",
       {0, 1},
       {1, 0, 0, 2, 0, 0},
       "VEC3",
       "animations[0].channels[0].target.node",
       "node 7 does not exist"},
      {0, "rotation", {0, 1}, {1, 0, 0, 2, 0, 0}, "VEC3", "accessors[2]", "a rotation output must be VEC4"},
      // The node rule (docs/robustness.md): transform values past 1e15 are refused.
      {0,
       "translation",
       {0, 1},
       {1, 0, 0, 3e30f, 0, 0},
       "VEC3",
       "animations[0].samplers[0].output",
       "past the limit of 1e15"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.phrase);
    GltfBuilder b = animated_base();
    animate(b, c.node, c.path, c.times, c.values, c.type);
    expect_error(b, c.where, c.phrase);
  }
}

TEST(AnimationLoad, ChannelOnAMatrixNodeIsDroppedWithAWarning) {
  GltfBuilder b;
  const int pos = b.floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3");
  b.scene(
      {b.node({{"mesh", b.mesh({{"POSITION", pos}})}, {"matrix", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}}})});
  animate(b, 0, "translation", {0, 1}, {1, 0, 0, 2, 0, 0}, "VEC3");
  const Loaded r = load(b);
  ASSERT_TRUE(r) << error_text(r);
  EXPECT_NE(warnings_text(r).find("has a matrix"), std::string::npos) << warnings_text(r);
  EXPECT_TRUE(r.scene->animations[0].channels.empty());
}

TEST(AnimationLoad, WeightsForTheWrongTargetCountAreDropped) {
  GltfBuilder b = animated_base();  // its mesh has no morph targets
  animate(b, 0, "weights", {0, 1}, {0, 1}, "SCALAR");
  const Loaded r = load(b);
  ASSERT_TRUE(r) << error_text(r);
  EXPECT_NE(warnings_text(r).find("1 morph weights but nodes[0] has 0 morph targets"), std::string::npos)
      << warnings_text(r);
}

// KHR_animation_pointer channels (no target node, path "pointer") are ignored; the extension is
// named once, by the warning on extensionsUsed.
TEST(AnimationLoad, AnimationPointerIsNamedOnce) {
  GltfBuilder b = animated_base();
  const int in = b.floats({0, 1}, "SCALAR");
  const int out = b.floats({0, 1}, "SCALAR");
  json pointer = {
      {"sampler", 0},
      {"target",
       {{"path", "pointer"}, {"extensions", {{"KHR_animation_pointer", {{"pointer", "/materials/0/alphaCutoff"}}}}}}}};
  b.add("animations",
        {{"samplers", json::array({{{"input", in}, {"output", out}}})}, {"channels", json::array({pointer, pointer})}});
  b.doc["extensionsUsed"] = {"KHR_animation_pointer"};
  const Loaded r = load(b);
  ASSERT_TRUE(r) << error_text(r);
  const std::string w = warnings_text(r);
  const auto first = w.find("KHR_animation_pointer");
  ASSERT_NE(first, std::string::npos) << w;
  EXPECT_EQ(w.find("KHR_animation_pointer", first + 1), std::string::npos) << w;
  EXPECT_TRUE(r.scene->animations[0].channels.empty());
}

TEST(AnimationLoad, TwoAnimationsOnOneNodeLowestIndexWins) {
  GltfBuilder b = animated_base();
  animate(b, 0, "translation", {0, 1}, {5, 0, 0, 5, 0, 0}, "VEC3");
  animate(b, 0, "translation", {0, 1}, {9, 0, 0, 9, 0, 0}, "VEC3");
  const Loaded r = load(b);
  ASSERT_TRUE(r) << error_text(r);
  EXPECT_EQ(evaluate_pose(*r.scene, all_animations(*r.scene), 0.5).node_world[0][3].x, 5.0f);
}

}  // namespace
}  // namespace flythrough
