// The once-per-load note about fully metallic materials (src/scene/lighting_notes.h), on scenes
// built in memory and on MetalRoughSpheresNoTextures when ../shared/gltf-samples exists.
#include "scene/lighting_notes.h"
#include "scene/load_scene.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace flythrough {
namespace {

Material material(float metallic) {
  Material m;
  m.metallic_factor = metallic;
  return m;
}

TEST(LightingNotes, CountsOnlyMaterialsThatAreMetalEverywhere) {
  Scene scene;
  scene.materials = {material(1.0f), material(0.0f), material(0.99f), material(1.0f), material(1.0f)};
  scene.materials[3].metallic_roughness_texture.texture = 0;  // the texture can lower it per texel
  scene.materials[4].unlit = true;                            // unlit ignores the lights
  EXPECT_EQ(fully_metallic_materials(scene), 1u);
  auto note = metal_without_environment_note(scene);
  ASSERT_TRUE(note.has_value());
  EXPECT_EQ(note->rfind("1 of 5 materials are fully metallic", 0), 0u) << *note;
  EXPECT_NE(note->find("environment"), std::string::npos) << *note;
}

TEST(LightingNotes, SaysNothingWithoutMetals) {
  Scene scene;
  scene.materials = {material(0.0f), material(0.5f)};
  EXPECT_FALSE(metal_without_environment_note(scene).has_value());
}

TEST(LightingNotes, MetalRoughSpheresNoTexturesHasMetals) {
  const std::filesystem::path file = std::filesystem::path(FLYTHROUGH_GLTF_SAMPLES_DIR) /
                                     "MetalRoughSpheresNoTextures" / "glTF" / "MetalRoughSpheresNoTextures.gltf";
  if (!std::filesystem::exists(file)) GTEST_SKIP() << "no sample model at " << file;
  Result<Scene> result = load_scene(file);
  ASSERT_TRUE(result.has_value());
  // Its grid steps metallic from 0 to 1: only the materials at 1 are fully metallic.
  const std::size_t metals = fully_metallic_materials(*result);
  EXPECT_GT(metals, 0u);
  EXPECT_LT(metals, result->materials.size());
}

}  // namespace
}  // namespace flythrough
