// validate_scene (scene/validate_scene.h): a scene built in memory, broken one field at a time; each
// case asserts the exact message the renderer prints after `scene "NAME": `.
#include "scene/validate_scene.h"

#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <vector>

namespace flythrough {
namespace {

// One textured triangle drawn once: valid as built.
Scene valid_scene() {
  Scene scene;
  SceneImage image;
  image.width = 2;
  image.height = 1;
  image.rgba8.assign(8, 255);
  scene.images.push_back(image);
  scene.textures.push_back(Texture{});
  Material material;
  material.base_color_texture.texture = 0;
  scene.materials.push_back(material);
  Primitive p;
  p.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  p.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
  p.texcoords0 = {{0, 0}, {1, 0}, {0, 1}};
  p.indices = {0, 1, 2};
  scene.primitives.push_back(p);
  scene.draws.push_back(DrawInstance{});
  return scene;
}

std::string problem(const Scene& scene) {
  const Status valid = validate_scene(scene);
  return valid ? std::string("(valid)") : valid.error().message();
}

TEST(ValidateScene, AcceptsAConsistentScene) { EXPECT_EQ(problem(valid_scene()), "(valid)"); }

TEST(ValidateScene, NamesTheObjectAndTheProblem) {
  struct Case {
    std::function<void(Scene&)> breaks;
    std::string message;
  };
  const std::vector<Case> cases = {
      {[](Scene& s) { s.images[0].width = 0; }, "images[0]: size 0x1 is not positive"},
      {[](Scene& s) { s.images[0].rgba8.pop_back(); }, "images[0]: has 7 bytes, expected 8 (RGBA8 2x1)"},
      {[](Scene& s) { s.textures[0].image = 1; }, "textures[0]: image 1 is out of range (1 images)"},
      {[](Scene& s) { s.textures[0].sampler.wrap_t = static_cast<Wrap>(1); },
       "textures[0].sampler: wrap mode is not REPEAT, CLAMP_TO_EDGE or MIRRORED_REPEAT"},
      {[](Scene& s) { s.textures[0].sampler.mag_filter = static_cast<Filter>(7); },
       "textures[0].sampler: filter is not a glTF texture filter"},
      {[](Scene& s) { s.materials[0].emissive_texture.texture = 4; },
       "materials[0].emissive_texture: texture 4 is out of range (1 textures)"},
      {[](Scene& s) { s.materials[0].base_color_texture.texcoord = 2; },
       "materials[0].base_color_texture: texcoord 2 is not 0 or 1"},
      {[](Scene& s) { s.primitives[0].material = -1; }, "primitives[0]: material -1 is out of range (1 materials)"},
      {[](Scene& s) { s.primitives[0].normals.pop_back(); },
       "primitives[0]: normals has 2 entries, expected 3 (one per position)"},
      {[](Scene& s) { s.primitives[0].texcoords0.pop_back(); },
       "primitives[0]: texcoords0 has 2 entries, expected 3 (one per position)"},
      {[](Scene& s) { s.primitives[0].indices.push_back(0); }, "primitives[0]: 4 indices is not a multiple of 3"},
      {[](Scene& s) { s.primitives[0].indices[2] = 3; }, "primitives[0]: indices[2] = 3 is out of range (3 vertices)"},
      {[](Scene& s) { s.draws[0].primitive = 1; }, "draws[0]: primitive 1 is out of range (1 primitives)"},
  };
  for (std::size_t i = 0; i < cases.size(); ++i) {
    Scene scene = valid_scene();
    cases[i].breaks(scene);
    EXPECT_EQ(problem(scene), cases[i].message) << "case " << i;
  }
}

TEST(ValidateScene, OptionalArraysMayBeEmptyButNormalsMayNot) {
  Scene scene = valid_scene();
  scene.primitives[0].texcoords0.clear();
  EXPECT_EQ(problem(scene), "(valid)");
  scene.primitives[0].normals.clear();
  EXPECT_EQ(problem(scene), "primitives[0]: normals has 0 entries, expected 3 (one per position)");
}

TEST(ValidateScene, ReportsTheFirstProblemInObjectOrder) {
  Scene scene = valid_scene();
  scene.draws[0].primitive = 5;
  scene.images[0].height = -1;
  EXPECT_EQ(problem(scene), "images[0]: size 2x-1 is not positive");
  const Status valid = validate_scene(scene);
  ASSERT_FALSE(valid);
  EXPECT_EQ(valid.error().where, "images[0]");
  EXPECT_EQ(valid.error().file, "");
}

}  // namespace
}  // namespace flythrough
