// Hostile scene input (docs/robustness.md, "Limits"): links out of the scene folder, image URIs that
// name a directory or a FIFO, image headers that declare huge sizes, values beyond what float
// rendering can hold, the GPU copy in the budget. Each is an Error naming the object, or a warning
// with a defined fallback, never a crash or garbage.
#include "gltf_builder.h"

#include <gtest/gtest.h>

#include <sys/stat.h>

namespace flythrough::test {
namespace {

// One triangle whose buffer is the external file `buffer_uri` (written by the caller).
GltfBuilder triangle_scene() {
  GltfBuilder b;
  const int pos = b.floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3");
  b.scene({b.node({{"mesh", b.mesh({{"POSITION", pos}})}})});
  return b;
}

// The triangle with a base-color texture from image `uri`.
std::string textured_text(const std::string& uri) {
  GltfBuilder b = triangle_scene();
  b.add("images", {{"uri", uri}});
  b.add("textures", {{"source", 0}});
  b.add("materials", {{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}});
  b.doc["meshes"][0]["primitives"][0]["material"] = 0;
  return b.gltf_embedded();
}

TEST(Hostile, LinkOutOfTheSceneFolderIsRefusedUnlessAllowed) {
  TempDir outside, scene;
  GltfBuilder b = triangle_scene();
  outside.write("real.bin", b.bin);
  std::filesystem::create_symlink(outside.path() / "real.bin", scene.path() / "model.bin");
  const std::filesystem::path file = scene.write("model.gltf", b.json_text("model.bin"));
  const Loaded refused = loaded_scene(file);
  ASSERT_FALSE(refused);
  EXPECT_EQ(refused.scene.error().where, "buffers[0]");
  EXPECT_NE(refused.scene.error().what.find("outside the scene folder"), std::string::npos) << error_text(refused);
  SceneLoadOptions allow;
  allow.allow_outside_links = true;
  EXPECT_TRUE(loaded_scene(file, allow)) << error_text(loaded_scene(file, allow));
}

TEST(Hostile, LinkInsideTheSceneFolderIsFollowed) {
  TempDir scene;
  GltfBuilder b = triangle_scene();
  scene.write("data/real.bin", b.bin);
  std::filesystem::create_symlink("data/real.bin", scene.path() / "model.bin");
  const Loaded r = loaded_scene(scene.write("model.gltf", b.json_text("model.bin")));
  EXPECT_TRUE(r) << error_text(r);
}

TEST(Hostile, ImageUriNamingADirectoryOrFifoSaysWhatItIs) {
  TempDir scene;
  std::filesystem::create_directories(scene.path() / "folder");
  ASSERT_EQ(::mkfifo((scene.path() / "pipe").c_str(), 0600), 0);
  for (const auto& [uri, kind] : {std::pair{"folder", "is a directory"}, std::pair{"pipe", "is a FIFO"}}) {
    const Loaded r = load_text(textured_text(uri), {}, scene.path());
    ASSERT_TRUE(r) << error_text(r);
    EXPECT_NE(warnings_text(r).find(kind), std::string::npos) << uri << ": " << warnings_text(r);
  }
}

// A PNG signature and IHDR only: enough for a decoder to read the declared size.
std::vector<std::uint8_t> png_header(std::uint32_t w, std::uint32_t h) {
  std::vector<std::uint8_t> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n', 0, 0, 0, 13, 'I', 'H', 'D', 'R'};
  for (std::uint32_t v : {w, h})
    for (int shift = 24; shift >= 0; shift -= 8) png.push_back(static_cast<std::uint8_t>(v >> shift));
  for (std::uint8_t v : {8, 6, 0, 0, 0, 0, 0, 0, 0}) png.push_back(v);  // depth, RGBA, ..., CRC (unchecked)
  return png;
}

TEST(Hostile, HugePngHeaderIsReportedAsTooLarge) {
  const std::vector<std::uint8_t> png = png_header(30000, 30000);
  const Loaded r = load_text(textured_text("data:image/png;base64," + base64(png.data(), png.size())));
  ASSERT_TRUE(r) << error_text(r);
  EXPECT_NE(warnings_text(r).find("30000x30000 pixels, too large"), std::string::npos) << warnings_text(r);
}

TEST(Hostile, DecodedImageSizeIsChargedBeforeDecoding) {
  // 4000x4000 RGBA needs 64 MB kept and is charged three times (the decoder's peak): over 128 MB.
  const std::vector<std::uint8_t> png = png_header(4000, 4000);
  SceneLoadOptions small;
  small.max_bytes = 128u << 20;
  const Loaded r = load_text(textured_text("data:image/png;base64," + base64(png.data(), png.size())), small);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.scene.error().where, "images[0]");
  EXPECT_NE(r.scene.error().what.find("decoding image 4000x4000 needs 192000000 bytes"), std::string::npos)
      << error_text(r);
}

TEST(Hostile, GpuCopyCountsAgainstTheSameBudget) {
  GltfBuilder b = triangle_scene();
  // One byte under the smallest budget that loads: the GPU copy, charged last, is what fails.
  const std::string text = b.gltf_embedded();
  SceneLoadOptions opts;
  std::size_t low = 1, high = 1 << 20;  // the smallest budget that loads, by bisection
  while (low < high) {
    const std::size_t mid = (low + high) / 2;
    opts.max_bytes = mid;
    if (load_text(text, opts)) high = mid;
    else low = mid + 1;
  }
  opts.max_bytes = low - 1;
  const Loaded r = load_text(text, opts);
  ASSERT_FALSE(r);
  EXPECT_NE(r.scene.error().what.find("the GPU copy of the meshes"), std::string::npos) << error_text(r);
}

TEST(Hostile, NodeScaleBeyondFloatIsAnError) {
  GltfBuilder b = triangle_scene();
  b.doc["nodes"][0]["scale"] = {1e300, 1, 1};
  const Loaded r = load(b);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.scene.error().where, "nodes[0]");
  EXPECT_NE(r.scene.error().what.find("entry of 1e+300"), std::string::npos) << error_text(r);
}

TEST(Hostile, CoordinatesBeyondWhatWeCanDrawAreAnError) {
  GltfBuilder b;
  const int pos = b.floats({-3e38f, 0, 0, 3e38f, 0, 0, 0, 3e38f, 0}, "VEC3");
  b.scene({b.node({{"mesh", b.mesh({{"POSITION", pos}})}})});
  const Loaded r = load(b);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.scene.error().where, "nodes[0]");
  EXPECT_NE(r.scene.error().what.find("beyond the +-1e18"), std::string::npos) << error_text(r);
}

TEST(Hostile, FactorsOutsideTheirRangeAreClampedWithAWarning) {
  GltfBuilder b = triangle_scene();
  b.add("materials", {{"pbrMetallicRoughness", {{"baseColorFactor", {1e300, 0.5, -2, 1}}}}});
  b.doc["meshes"][0]["primitives"][0]["material"] = 0;
  const Loaded r = load(b);
  ASSERT_TRUE(r) << error_text(r);
  // Exact: clamping to [0, 1] gives these floats.
  EXPECT_EQ(r.scene->materials[0].base_color_factor, glm::vec4(1, 0.5f, 0, 1));
  EXPECT_NE(warnings_text(r).find("baseColorFactor: values outside [0, 1] clamped"), std::string::npos)
      << warnings_text(r);
}

TEST(Hostile, HugeTextureTransformIsIgnoredWithAWarning) {
  GltfBuilder b = triangle_scene();
  const std::vector<std::uint8_t> png = png_rgba(1, 1, {255, 255, 255, 255});
  b.add("images", {{"uri", "data:image/png;base64," + base64(png.data(), png.size())}});
  b.add("textures", {{"source", 0}});
  json info = {{"index", 0},
               {"extensions", {{"KHR_texture_transform", {{"scale", {1e308, 1}}, {"offset", {0.5, 0}}}}}}};
  b.add("materials", {{"pbrMetallicRoughness", {{"baseColorTexture", info}}}});
  b.doc["meshes"][0]["primitives"][0]["material"] = 0;
  const Loaded r = load(b);
  ASSERT_TRUE(r) << error_text(r);
  const TextureTransform& tt = *r.scene->materials[0].base_color_texture.transform;
  EXPECT_EQ(tt.scale, glm::vec2(1, 1));      // the default: the huge value was dropped
  EXPECT_EQ(tt.offset, glm::vec2(0.5f, 0));  // the sane value was kept
  EXPECT_NE(warnings_text(r).find("scale beyond +-1e6"), std::string::npos) << warnings_text(r);
}

TEST(Hostile, VersionsOtherThanTwoAreRefused) {
  for (const auto& [asset, phrase] : {std::pair<json, const char*>{{{"version", "1.0"}}, "glTF 1.0 is not supported"},
                                      {{{"version", "3.0"}}, "glTF 3.0 is not supported"},
                                      {{{"version", "2"}}, "must be MAJOR.MINOR"},
                                      {{{"version", "2.0"}, {"minVersion", "2.1"}}, "needs glTF 2.1"}}) {
    GltfBuilder b = triangle_scene();
    b.doc["asset"] = asset;
    const Loaded r = load(b);
    ASSERT_FALSE(r) << asset.dump();
    EXPECT_NE(r.scene.error().what.find(phrase), std::string::npos) << error_text(r);
  }
  GltfBuilder ok = triangle_scene();
  ok.doc["asset"] = {{"version", "2.1"}, {"minVersion", "2.0"}};  // a later 2.x that needs only 2.0
  EXPECT_TRUE(load(ok)) << error_text(load(ok));
}

}  // namespace
}  // namespace flythrough::test
