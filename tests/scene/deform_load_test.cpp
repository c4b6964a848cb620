// Loading skins, morph targets and EXT_mesh_gpu_instancing (scene/detail/convert_skins.cpp):
// scenes/test/deform/deform.gltf as written, and edited in memory for each rule of an imperfect
// file (docs/animation.md): renormalized weights, joints outside the scene, weights of the wrong
// length. Exact expectations: the values are small integers and halves, exact in float.
#include "scene/deform.h"
#include "scene/load_scene.h"
#include "scene_loaded.h"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <fstream>
#include <string>

namespace flythrough {
namespace {

using json = nlohmann::json;

json deform_doc() {
  std::ifstream in(std::string(FLYTHROUGH_SOURCE_DIR) + "/scenes/test/deform/deform.gltf");
  return json::parse(in);
}

Loaded load(const json& doc) {
  const std::string text = doc.dump();
  return loaded_scene_from_memory({reinterpret_cast<const std::uint8_t*>(text.data()), text.size()}, "", "deform.gltf");
}

bool warned(const Loaded& r, const std::string& phrase) {
  for (const Warning& w : r.warnings) {
    if (w.message().find(phrase) != std::string::npos) return true;
  }
  return false;
}

TEST(DeformLoad, SkinMorphAndInstancesAsWritten) {
  const Loaded r = load(deform_doc());
  ASSERT_TRUE(r) << r.scene.error().message();
  const Scene& s = *r.scene;
  ASSERT_EQ(s.skins.size(), 1u);
  EXPECT_EQ(s.skins[0].joints, (std::vector<int>{0, 2}));
  EXPECT_EQ(s.skins[0].inverse_bind[1][3], glm::vec4(0, -1, 0, 1));
  ASSERT_EQ(s.node_world.size(), 5u);
  EXPECT_EQ(s.node_world[0][3], glm::vec4(-1.2f, 0, 0, 1));
  ASSERT_EQ(s.draws.size(), 3u);
  EXPECT_EQ(s.draws[0].skin, 0);
  EXPECT_EQ(s.draws[0].world, glm::mat4(1.0f)) << "a skinned node's own transform is ignored";
  EXPECT_EQ(s.draws[1].weights, (std::vector<float>{1.0f}));
  EXPECT_EQ(s.draws[2].instances.size(), 3u);
  EXPECT_EQ(s.draws[2].instances[0][3], glm::vec4(-0.8f, 0, 0, 1));
  const Primitive& quad = s.primitives[static_cast<std::size_t>(s.draws[1].primitive)];
  ASSERT_EQ(quad.targets.size(), 1u);
  EXPECT_EQ(quad.targets[0].bounds.max, glm::vec3(0, 1, 0));
  // The quad's top edge is lifted by 1 at weight 1: its bounds reach y = 2.
  EXPECT_EQ(deformed_bounds(s, s.draws[1], s.node_world, {}).max.y, 2.0f);
  EXPECT_EQ(deformed_bounds(s, s.draws[1], s.node_world, {0.0f}).max.y, 1.0f);
  EXPECT_GE(s.bounds.max.y, 2.0f);
  EXPECT_TRUE(r.warnings.empty()) << r.warnings[0].message();
}

TEST(DeformLoad, WeightsNotSummingToOneAreRenormalizedWithAWarning) {
  json doc = deform_doc();
  // A second WEIGHTS_0 accessor over the same bytes, read as normalized unsigned bytes: the first
  // vertex's 4 floats' low bytes are 0 and 1.0f's bytes (0, 0, 128, 63) give 0.5 + 0.25 after /255.
  const int weights = doc["meshes"][0]["primitives"][0]["attributes"]["WEIGHTS_0"];
  json acc = doc["accessors"][weights];
  acc["componentType"] = 5121;
  acc["normalized"] = true;
  doc["accessors"].push_back(acc);
  doc["meshes"][0]["primitives"][0]["attributes"]["WEIGHTS_0"] = doc["accessors"].size() - 1;
  const Loaded r = load(doc);
  ASSERT_TRUE(r) << r.scene.error().message();
  EXPECT_TRUE(warned(r, "do not sum to 1 (+-0.02); renormalized"))
      << (r.warnings.empty() ? "" : r.warnings[0].message());
  const Primitive& bar = r.scene->primitives[static_cast<std::size_t>(r.scene->draws[0].primitive)];
  for (const glm::vec4& w : bar.weights0) EXPECT_FLOAT_EQ(w.x + w.y + w.z + w.w, 1.0f);
}

TEST(DeformLoad, JointOutsideTheSceneWarnsAndKeepsTheIdentity) {
  json doc = deform_doc();
  doc["nodes"][0].erase("children");  // node 2 (joint 1) becomes a root the scene does not list
  const Loaded r = load(doc);
  ASSERT_TRUE(r) << r.scene.error().message();
  EXPECT_TRUE(warned(r, "skins[0]: 1 of 2 joints are not in the drawn scene"));
  EXPECT_EQ(r.scene->node_world[2], glm::mat4(1.0f));
}

TEST(DeformLoad, NodeWeightsOfTheWrongLengthArePadded) {
  json doc = deform_doc();
  doc["nodes"][3]["weights"] = {0.25, 0.75};
  const Loaded r = load(doc);
  ASSERT_TRUE(r) << r.scene.error().message();
  EXPECT_TRUE(warned(r, "nodes[3].weights: has 2 values for 1 morph targets"));
  EXPECT_EQ(r.scene->draws[1].weights, (std::vector<float>{0.25f}));
}

TEST(DeformLoad, PrimitivesWithDifferentTargetCountsAreAnError) {
  json doc = deform_doc();
  json second = doc["meshes"][1]["primitives"][0];
  second.erase("targets");
  doc["meshes"][1]["primitives"].push_back(second);
  const Loaded r = load(doc);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.scene.error().where, "meshes[1].primitives[1]");
  EXPECT_NE(r.scene.error().what.find("has 0 morph targets but primitives[0] has 1"), std::string::npos);
}

}  // namespace
}  // namespace flythrough
