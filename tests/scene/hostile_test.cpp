// Hostile scene input (docs/robustness.md, "Limits"): links out of the scene folder, image URIs that
// name a directory or a FIFO, image headers that declare huge sizes, values beyond what float
// rendering can hold, the GPU copy in the budget. Each is an Error naming the object, or a warning
// with a defined fallback, never a crash or garbage.
#include "gltf_builder.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <sys/stat.h>

#include <string>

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

// The skinned triangle (all vertices on joint 0) with a skin of `joints` joints (every joint node 0)
// drawn by `nodes` nodes.
GltfBuilder skinned_scene(std::size_t joints, int nodes) {
  GltfBuilder b;
  const int pos = b.floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3");
  const int j = b.data(std::vector<std::uint8_t>(12, 0), kUByte, "VEC4");
  const int w = b.floats({1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0}, "VEC4");
  const int mesh = b.mesh({{"POSITION", pos}, {"JOINTS_0", j}, {"WEIGHTS_0", w}});
  const int joint = b.node({});
  b.add("skins", {{"joints", std::vector<int>(joints, joint)}});
  std::vector<int> roots = {joint};
  for (int n = 0; n < nodes; ++n) roots.push_back(b.node({{"mesh", mesh}, {"skin", 0}}));
  b.scene(roots);
  return b;
}

// The bytes an error of the budget says were needed ("... needs N bytes, which exceeds ...").
std::size_t needed_bytes(const Loaded& r) {
  const std::string& what = r.scene.error().what;
  const std::size_t at = what.find(" needs ");
  return at == std::string::npos ? 0 : std::stoull(what.substr(at + 7));
}

TEST(Hostile, JointMatricesAreChargedOncePerSkinNotPerSkinnedNode) {
  // 100,000 joints: only the first 65,536 are reachable by 16-bit JOINTS_0, 64 bytes each in the
  // GPU texture and its staging copy; the renderer's copy of the skin holds 4 + 64 bytes per joint.
  SceneLoadOptions small;
  small.max_bytes = 24u << 20;
  for (int nodes : {1, 200}) {
    const Loaded r = load(skinned_scene(100000, nodes), small);
    ASSERT_FALSE(r) << nodes;
    EXPECT_EQ(r.scene.error().where, "skins[0]") << error_text(r);
    EXPECT_NE(r.scene.error().what.find("the GPU copy of 65536 joint matrices"), std::string::npos) << error_text(r);
    EXPECT_EQ(needed_bytes(r), 65536u * 128 + 100000u * 68) << error_text(r);  // the same for 1 and 200 nodes
  }
  SceneLoadOptions ample;
  ample.max_bytes = 64u << 20;
  const Loaded r = load(skinned_scene(100000, 200), ample);
  ASSERT_TRUE(r) << error_text(r);
}

TEST(Hostile, SkinJointsAreChargedBeforeTheyAreCopied) {
  SceneLoadOptions small;
  small.max_bytes = 10u << 20;  // the JSON's 60,000 values take 7.7 MB; 4.1 MB more for the skin
  const Loaded r = load(skinned_scene(60000, 1), small);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.scene.error().where, "skins[0]") << error_text(r);
  EXPECT_NE(r.scene.error().what.find("inverse bind matrices of 60000 joints"), std::string::npos) << error_text(r);
}

TEST(Hostile, InstanceMatricesAreChargedBeforeTheyAreBuilt) {
  // 3e7 instances from an accessor without a buffer view (zero-filled): 360 MB of translations, then
  // 1.92 GB of matrices, which the 2 GiB budget refuses before allocating them.
  GltfBuilder b = triangle_scene();
  const int t = b.accessor(-1, kFloat, 30000000, "VEC3");
  b.doc["nodes"][0]["extensions"] = {{"EXT_mesh_gpu_instancing", {{"attributes", {{"TRANSLATION", t}}}}}};
  b.doc["extensionsUsed"] = {"EXT_mesh_gpu_instancing"};
  const Loaded r = load(b);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.scene.error().where, "nodes[0].extensions.EXT_mesh_gpu_instancing") << error_text(r);
  EXPECT_NE(r.scene.error().what.find("the matrices of 30000000 instances needs 1920000000 bytes"), std::string::npos)
      << error_text(r);
}

TEST(Hostile, InstanceMatricesOnTheGpuCountToo) {
  // 100,000 instances: 1.2 MB decoded, 6.4 MB of matrices, 12.8 MB more for the GPU copy.
  GltfBuilder b = triangle_scene();
  const int t = b.accessor(-1, kFloat, 100000, "VEC3");
  b.doc["nodes"][0]["extensions"] = {{"EXT_mesh_gpu_instancing", {{"attributes", {{"TRANSLATION", t}}}}}};
  SceneLoadOptions small;
  small.max_bytes = 12u << 20;
  const Loaded r = load(b, small);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.scene.error().where, "nodes[0]") << error_text(r);
  EXPECT_NE(r.scene.error().what.find("the GPU copy of 100000 instance matrices needs 12800000 bytes"),
            std::string::npos)
      << error_text(r);
}

TEST(Hostile, ExtrasValuesCountAtWhatTinygltfKeeps) {
  // 100,000 values in a node's extras: the DOM (128 bytes each) and tinygltf's Value tree (256 more).
  GltfBuilder b = triangle_scene();
  b.doc["nodes"][0]["extras"] = std::vector<int>(100000, 0);
  SceneLoadOptions small;
  small.max_bytes = 30u << 20;  // would load at 128 bytes per value (12.8 MB)
  const Loaded r = load(b, small);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.scene.error().where, "JSON") << error_text(r);
  EXPECT_GE(needed_bytes(r), 100000u * 384) << error_text(r);
}

// A 1x1 RGBA PNG whose one IDAT chunk inflates to `inflated` zero bytes: a zlib bomb.
std::vector<std::uint8_t> png_bomb(std::size_t inflated) {
  std::vector<std::uint8_t> png = png_header(1, 1);
  const std::vector<std::uint8_t> zeros(inflated, 0);
  uLongf size = compressBound(static_cast<uLong>(inflated));
  std::vector<std::uint8_t> z(size);
  EXPECT_EQ(compress2(z.data(), &size, zeros.data(), static_cast<uLong>(inflated), 9), Z_OK);
  for (int shift = 24; shift >= 0; shift -= 8) png.push_back(static_cast<std::uint8_t>(size >> shift));
  for (char c : std::string("IDAT")) png.push_back(static_cast<std::uint8_t>(c));
  png.insert(png.end(), z.begin(), z.begin() + static_cast<std::ptrdiff_t>(size));
  const std::uint8_t tail[] = {0, 0, 0, 0, 0, 0, 0, 0, 'I', 'E', 'N', 'D', 0, 0, 0, 0};  // CRCs unchecked
  png.insert(png.end(), std::begin(tail), std::end(tail));
  return png;
}

TEST(Hostile, PngWhosePixelsInflatePastItsHeaderIsNotDecoded) {
  // 1x1 RGBA declares 5 bytes (a filter byte and 4); 16 MB is past the 1 MiB slack.
  const std::vector<std::uint8_t> png = png_bomb(16u << 20);
  const Loaded r = load_text(textured_text("data:image/png;base64," + base64(png.data(), png.size())));
  ASSERT_TRUE(r) << error_text(r);
  EXPECT_NE(warnings_text(r).find("inflates to more than the 5 bytes its header declares"), std::string::npos)
      << warnings_text(r);
  EXPECT_EQ(r.scene->stats.fallback_images, 1u);
}

TEST(Hostile, LightValuesBeyondTheirRangeAreClampedWithOneWarningEach) {
  GltfBuilder b = triangle_scene();
  b.doc["extensions"]["KHR_lights_punctual"]["lights"] = {
      {{"type", "spot"},
       {"intensity", 1e300},
       {"color", {1e300, 0.5, -1}},
       {"range", 1e300},
       {"spot", {{"innerConeAngle", 3.0}, {"outerConeAngle", 3.0}}}}};
  b.doc["extensionsUsed"] = {"KHR_lights_punctual"};
  b.node({{"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}});
  b.node({{"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}});  // the same light twice: warned once
  b.doc["scenes"][0]["nodes"] = {0, 1, 2};
  const Loaded r = load(b);
  ASSERT_TRUE(r) << error_text(r);
  ASSERT_EQ(r.scene->lights.size(), 2u);
  const Light& l = r.scene->lights[0];
  EXPECT_EQ(l.intensity, 1e6f);
  EXPECT_EQ(l.color, glm::vec3(1, 0.5f, 0));
  EXPECT_EQ(l.range, 0.0f);  // infinite
  EXPECT_EQ(l.outer_cone_angle, static_cast<float>(M_PI / 2));
  EXPECT_EQ(l.inner_cone_angle, l.outer_cone_angle);
  const std::string w = warnings_text(r);
  for (const char* property : {".intensity: value 1e+300 outside [0, 1e6]", ".color: values outside [0, 1]",
                               ".range: value 1e+300", ".spot.outerConeAngle", ".spot.innerConeAngle"}) {
    const std::string at = std::string("KHR_lights_punctual.lights[0]") + property;
    EXPECT_NE(w.find(at), std::string::npos) << at << "\n" << w;
    EXPECT_EQ(w.find(at), w.rfind(at)) << "warned twice: " << at << "\n" << w;
  }
}

}  // namespace
}  // namespace flythrough::test
