// EXT_texture_webp (decoded by libwebp) and KHR_texture_basisu (no KTX2 decoder on Debian 12: one
// warning per file and the texture's fallback source image), src/scene/detail/convert_texture_sources.cpp.
#include "gltf_builder.h"

#include "scene/load_scene.h"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

namespace flythrough {
namespace {

using namespace flythrough::test;

// tests/data/images/checker-4x4.webp (its README says how it was made).
std::vector<std::uint8_t> checker_webp() {
  std::ifstream in(std::string(FLYTHROUGH_TEST_IMAGES_DIR) + "/checker-4x4.webp", std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string data_uri(const char* mime, const std::vector<std::uint8_t>& bytes) {
  return std::string("data:") + mime + ";base64," + base64(bytes.data(), bytes.size());
}

// A triangle whose material samples textures[0]; `textures` and `images` as given.
Loaded load_textured(const json& images, const json& textures, const std::vector<std::string>& used) {
  GltfBuilder b;
  b.doc["extensionsUsed"] = used;
  b.doc["images"] = images;
  b.doc["textures"] = textures;
  b.add("materials", {{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}});
  const int pos = b.floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3");
  const int uv = b.floats({0, 0, 1, 0, 0, 1}, "VEC2");
  b.scene({b.node({{"mesh", b.mesh({{"POSITION", pos}, {"TEXCOORD_0", uv}}, -1, 4, 0)}})});
  return load(b);
}

const std::vector<std::uint8_t> kKtx2 = {0xAB, 'K', 'T', 'X', ' ', '2', '0', 0xBB, '\r', '\n', 0x1A, '\n', 0, 0, 0, 0};

TEST(TextureFormats, WebpDecodesExactly) {
  const std::vector<std::uint8_t> webp = checker_webp();
  ASSERT_EQ(webp.size(), 46u);
  const Loaded r = load_textured({{{"uri", data_uri("application/octet-stream", webp)}, {"mimeType", "image/webp"}}},
                                 {{{"extensions", {{"EXT_texture_webp", {{"source", 0}}}}}}}, {"EXT_texture_webp"});
  ASSERT_TRUE(r) << error_text(r);
  EXPECT_TRUE(r.warnings.empty()) << warnings_text(r);
  const SceneImage& image = r.scene->images[r.scene->textures[0].image];
  ASSERT_EQ(image.width, 4);
  ASSERT_EQ(image.height, 4);
  EXPECT_FALSE(image.is_fallback);
  for (int y = 0; y < 4; ++y) {
    for (int x = 0; x < 4; ++x) {
      const std::uint8_t* px = &image.rgba8[(std::size_t(y) * 4 + x) * 4];
      const bool red = (x + y) % 2 == 0;  // lossless: exact
      EXPECT_EQ(px[0], red ? 255 : 0) << x << "," << y;
      EXPECT_EQ(px[2], red ? 0 : 255) << x << "," << y;
      EXPECT_EQ(px[3], 255);
    }
  }
}

TEST(TextureFormats, WebpSourceIsPreferredOverTheFallback) {
  const std::vector<std::uint8_t> png = png_rgba(1, 1, {0, 255, 0, 255});
  const Loaded r = load_textured(
      {{{"uri", data_uri("application/octet-stream", checker_webp())}}, {{"uri", data_uri("image/png", png)}}},
      {{{"source", 1}, {"extensions", {{"EXT_texture_webp", {{"source", 0}}}}}}}, {"EXT_texture_webp"});
  ASSERT_TRUE(r) << error_text(r);
  EXPECT_EQ(r.scene->textures[0].image, 0);
}

TEST(TextureFormats, BasisuWarnsOnceAndDrawsTheFallbackSource) {
  const std::vector<std::uint8_t> png = png_rgba(1, 1, {0, 255, 0, 255});
  const json basisu = {{"KHR_texture_basisu", {{"source", 0}}}};
  const Loaded r = load_textured({{{"uri", data_uri("application/octet-stream", kKtx2)}, {"mimeType", "image/ktx2"}},
                                  {{"uri", data_uri("image/png", png)}}},
                                 {{{"source", 1}, {"extensions", basisu}}, {{"source", 1}, {"extensions", basisu}}},
                                 {"KHR_texture_basisu"});
  ASSERT_TRUE(r) << error_text(r);
  ASSERT_EQ(r.warnings.size(), 1u) << warnings_text(r);  // not one per texture or image, no "ignored"
  EXPECT_NE(r.warnings[0].message().find("KHR_texture_basisu: KTX2"), std::string::npos) << r.warnings[0].message();
  EXPECT_EQ(r.scene->textures[0].image, 1);
  EXPECT_EQ(r.scene->textures[1].image, 1);
  EXPECT_FALSE(r.scene->images[1].is_fallback);
}

TEST(TextureFormats, BasisuWithoutFallbackGetsTheChecker) {
  const Loaded r = load_textured({{{"uri", data_uri("application/octet-stream", kKtx2)}}},
                                 {{{"extensions", {{"KHR_texture_basisu", {{"source", 0}}}}}}}, {"KHR_texture_basisu"});
  ASSERT_TRUE(r) << error_text(r);
  EXPECT_TRUE(r.scene->images[r.scene->textures[0].image].is_fallback);
  EXPECT_EQ(r.warnings.size(), 2u) << warnings_text(r);  // the basisu line and the texture's own
}

}  // namespace
}  // namespace flythrough
