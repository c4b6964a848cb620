// Every model in the shared Khronos sample collection loads without error, and a few known facts
// about them hold. Skipped when ../shared/gltf-samples is absent.
#include "scene/geometry.h"
#include "scene/load_scene.h"
#include "scene_loaded.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>

namespace flythrough {
namespace {

const std::filesystem::path kSamples = FLYTHROUGH_GLTF_SAMPLES_DIR;

#define SKIP_WITHOUT_SAMPLES()                                                                        \
  do {                                                                                                \
    if (!std::filesystem::is_directory(kSamples)) GTEST_SKIP() << "no sample models at " << kSamples; \
  } while (0)

// Image decoding dominates load time for the big-texture models (2048^2 PNGs), so only the tests
// about images decode them.
Loaded load_sample(const std::string& model, const std::string& variant, const std::string& file, bool images = false) {
  SceneLoadOptions o;
  o.load_images = images;
  return loaded_scene(kSamples / model / variant / file, o);
}

std::size_t drawn_triangles(const Scene& s) { return s.stats.triangles; }

TEST(Samples, EveryModelLoadsWithoutError) {
  SKIP_WITHOUT_SAMPLES();
  int loaded = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(kSamples)) {
    const std::string ext = entry.path().extension().string();
    if (!entry.is_regular_file() || (ext != ".gltf" && ext != ".glb")) continue;
    SceneLoadOptions o;
    o.load_images = false;
    const Loaded r = loaded_scene(entry.path(), o);
    EXPECT_TRUE(r) << entry.path() << ": " << (r.scene ? "" : r.scene.error().message());
    if (r) {
      EXPECT_GT(r.scene->draws.size(), 0u) << entry.path();
      EXPECT_FALSE(r.scene->bounds.empty()) << entry.path();
      for (const Warning& w : r.warnings) {
        const std::string text = Error{"", w.where, w.what}.message();  // without the path, said before it
        std::printf("  [warning] %s: %s\n", entry.path().filename().c_str(), text.c_str());
      }
    }
    ++loaded;
  }
  EXPECT_GE(loaded, 60) << "expected the full sample collection";
}

TEST(Samples, BoxHasTwelveTrianglesInEveryVariant) {
  SKIP_WITHOUT_SAMPLES();
  for (const auto& [variant, file] : std::vector<std::pair<std::string, std::string>>{
           {"glTF", "Box.gltf"}, {"glTF-Binary", "Box.glb"}, {"glTF-Embedded", "Box.gltf"}}) {
    const Loaded r = load_sample("Box", variant, file);
    ASSERT_TRUE(r) << variant << ": " << r.scene.error().message();
    EXPECT_EQ(drawn_triangles(*r.scene), 12u) << variant;
    EXPECT_EQ(r.scene->primitives[0].vertex_count(), 24u) << variant;
    // The Box is a unit cube centred on the origin, rotated -90 degrees about X by its root node:
    // the corner transform is exact for right-angle rotations. 1e-6: float rounding of 0.5.
    EXPECT_NEAR(r.scene->bounds.min.x, -0.5f, 1e-6f);
    EXPECT_NEAR(r.scene->bounds.max.y, 0.5f, 1e-6f);
    EXPECT_NEAR(r.scene->bounds.max.z, 0.5f, 1e-6f);
  }
}

TEST(Samples, DracoAvocadoMatchesThePlainOne) {
  SKIP_WITHOUT_SAMPLES();
  const Loaded plain = load_sample("Avocado", "glTF", "Avocado.gltf");
  const Loaded draco = load_sample("Avocado", "glTF-Draco", "Avocado.gltf");
  const Loaded quant = load_sample("Avocado", "glTF-Quantized", "Avocado.gltf");
  ASSERT_TRUE(plain) << plain.scene.error().message();
  ASSERT_TRUE(draco) << draco.scene.error().message();
  ASSERT_TRUE(quant) << quant.scene.error().message();
  EXPECT_EQ(drawn_triangles(*draco.scene), drawn_triangles(*plain.scene));
  EXPECT_EQ(drawn_triangles(*quant.scene), drawn_triangles(*plain.scene));
  // Draco quantizes positions (14 bits here) and KHR_mesh_quantization stores shorts: the bounds
  // agree to well under 1% of the ~6 cm model.
  const glm::vec3 size = plain.scene->bounds.size();
  for (const Loaded* r : {&draco, &quant}) {
    for (int a = 0; a < 3; ++a) {
      EXPECT_NEAR(r->scene->bounds.min[a], plain.scene->bounds.min[a], 0.01f * size[a]);
      EXPECT_NEAR(r->scene->bounds.max[a], plain.scene->bounds.max[a], 0.01f * size[a]);
    }
  }
}

TEST(Samples, KnownFacts) {
  SKIP_WITHOUT_SAMPLES();
  {
    const Loaded r = load_sample("Triangle", "glTF", "Triangle.gltf");
    ASSERT_TRUE(r);
    EXPECT_EQ(drawn_triangles(*r.scene), 1u);
    EXPECT_TRUE(r.scene->primitives[0].normals_generated);
  }
  {
    const Loaded r = load_sample("TriangleWithoutIndices", "glTF", "TriangleWithoutIndices.gltf");
    ASSERT_TRUE(r);
    EXPECT_EQ(drawn_triangles(*r.scene), 1u);
  }
  {
    // "scene": 1 is the default; scene 0 is a triangle, scene 1 a square (2 triangles).
    const Loaded def = load_sample("MultipleScenes", "glTF", "MultipleScenes.gltf");
    ASSERT_TRUE(def);
    EXPECT_EQ(def.scene->scene_count, 2);
    EXPECT_EQ(def.scene->scene_index, 1);
    EXPECT_EQ(drawn_triangles(*def.scene), 2u);
    SceneLoadOptions o;
    o.scene_index = 0;
    const Loaded first = loaded_scene(kSamples / "MultipleScenes/glTF/MultipleScenes.gltf", o);
    ASSERT_TRUE(first);
    EXPECT_EQ(drawn_triangles(*first.scene), 1u);
    o.scene_index = 2;
    const Loaded none = loaded_scene(kSamples / "MultipleScenes/glTF/MultipleScenes.gltf", o);
    ASSERT_FALSE(none);
    EXPECT_NE(none.scene.error().message().find("scene 2"), std::string::npos) << none.scene.error().message();
  }
  {
    const Loaded r = load_sample("NegativeScaleTest", "glTF", "NegativeScaleTest.gltf");
    ASSERT_TRUE(r);
    EXPECT_TRUE(std::any_of(r.scene->draws.begin(), r.scene->draws.end(),
                            [](const DrawInstance& d) { return d.flips_winding; }));
    EXPECT_TRUE(std::any_of(r.scene->draws.begin(), r.scene->draws.end(),
                            [](const DrawInstance& d) { return !d.flips_winding; }));
  }
  {
    const Loaded r = load_sample("LightsPunctualLamp", "glTF", "LightsPunctualLamp.gltf");
    ASSERT_TRUE(r);
    EXPECT_GT(r.scene->lights.size(), 0u);
  }
  {
    const Loaded r = load_sample("EmissiveStrengthTest", "glTF", "EmissiveStrengthTest.gltf");
    ASSERT_TRUE(r);
    EXPECT_TRUE(std::any_of(r.scene->materials.begin(), r.scene->materials.end(),
                            [](const Material& m) { return m.emissive_strength > 1; }));
  }
  {
    const Loaded r = load_sample("TextureTransformTest", "glTF", "TextureTransformTest.gltf");
    ASSERT_TRUE(r);
    EXPECT_TRUE(std::any_of(r.scene->materials.begin(), r.scene->materials.end(),
                            [](const Material& m) { return m.base_color_texture.transform.has_value(); }));
  }
  {
    const Loaded r = load_sample("MeshPrimitiveModes", "glTF", "MeshPrimitiveModes.gltf");
    ASSERT_TRUE(r);
    EXPECT_GT(r.scene->stats.skipped_primitives, 0u);  // points and lines
  }
  {
    const Loaded r = load_sample("Cameras", "glTF", "Cameras.gltf");
    ASSERT_TRUE(r);
    EXPECT_EQ(r.scene->cameras.size(), 2u);
  }
}

// Small textured models, in every variant: external files (with %20-escaped and non-ASCII names),
// data URIs and GLB buffer views all decode, with no warning and no fallback.
TEST(Samples, TexturedModelsDecodeTheirImages) {
  SKIP_WITHOUT_SAMPLES();
  int files = 0;
  for (const char* model : {"BoxTextured", "Box With Spaces", "Unicode❤♻Test", "TextureCoordinateTest",
                            "TextureSettingsTest", "MultiUVTest", "TextureTransformTest"}) {
    for (const auto& entry : std::filesystem::recursive_directory_iterator(kSamples / model)) {
      const std::string ext = entry.path().extension().string();
      if (ext != ".gltf" && ext != ".glb") continue;
      SceneLoadOptions o;
      const Loaded r = loaded_scene(entry.path(), o);
      ASSERT_TRUE(r) << entry.path() << ": " << r.scene.error().message();
      EXPECT_TRUE(r.warnings.empty()) << entry.path() << ": " << r.warnings[0].message();
      EXPECT_GT(r.scene->images.size(), 0u) << entry.path();
      for (const SceneImage& img : r.scene->images) {
        EXPECT_FALSE(img.is_fallback) << entry.path() << " " << img.name;
        EXPECT_EQ(img.rgba8.size(), std::size_t(img.width) * std::size_t(img.height) * 4) << img.name;
      }
      ++files;
    }
  }
  EXPECT_GE(files, 15);
}

// Regenerated tangents agree with the MikkTSpace tangents the file supplies: direction within 30
// degrees on most vertices (per-vertex accumulation differs from MikkTSpace's angle weighting at
// creases) and handedness w on nearly all.
TEST(Samples, GeneratedTangentsAgreeWithSuppliedOnes) {
  SKIP_WITHOUT_SAMPLES();
  const Loaded r = load_sample("NormalTangentMirrorTest", "glTF", "NormalTangentMirrorTest.gltf");
  ASSERT_TRUE(r);
  std::size_t total = 0, direction_ok = 0, sign_ok = 0;
  for (const Primitive& p : r.scene->primitives) {
    if (p.tangents.empty() || p.tangents_generated || p.texcoords0.empty()) continue;
    Primitive copy = p;
    copy.tangents.clear();
    ASSERT_TRUE(generate_tangents(copy, 0));
    for (std::size_t i = 0; i < p.tangents.size(); ++i) {
      ++total;
      if (glm::dot(glm::vec3(p.tangents[i]), glm::vec3(copy.tangents[i])) > std::cos(0.5236f)) ++direction_ok;
      if (p.tangents[i].w == copy.tangents[i].w) ++sign_ok;
    }
  }
  ASSERT_GT(total, 100u);
  EXPECT_GT(double(direction_ok) / double(total), 0.95) << direction_ok << " of " << total;
  EXPECT_GT(double(sign_ok) / double(total), 0.98) << sign_ok << " of " << total;
}

}  // namespace
}  // namespace flythrough
