// Malformed and hostile glTF input: each case must come back as an Error that names the
// file, the glTF object and the problem (or as a warning with a fallback, for missing images),
// never as a crash, hang, abort or exception.
#include "gltf_builder.h"

#include "scene/load_scene.h"

#include <gtest/gtest.h>

namespace flythrough {
namespace {

using namespace flythrough::test;

int triangle(GltfBuilder& b) { return b.floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3"); }

// A valid one-triangle scene to break.
// accessors[0] is POSITION (bufferViews[0], 36 bytes), accessors[1] the indices (bufferViews[1]).
GltfBuilder valid() {
  GltfBuilder b;
  const int pos = triangle(b);
  const int idx = b.indices({0, 1, 2});
  b.scene({b.node({{"mesh", b.mesh({{"POSITION", pos}}, idx)}})});
  return b;
}

// Expects an error at `where` whose text contains `what`.
void expect_error(const Loaded& r, const std::string& where, const std::string& what) {
  ASSERT_FALSE(r) << "loaded, but expected an error at " << where;
  EXPECT_EQ(r.scene.error().where, where) << r.scene.error().message();
  EXPECT_NE(r.scene.error().what.find(what), std::string::npos) << r.scene.error().message();
  EXPECT_EQ(r.scene.error().message().find('\n'), std::string::npos) << "one line: " << r.scene.error().message();
}

TEST(Malformed, IndexBeyondTheVertices) {
  GltfBuilder b;
  b.scene({b.node({{"mesh", b.mesh({{"POSITION", triangle(b)}}, b.indices({0, 1, 5}))}})});
  const Loaded r = load(b);
  expect_error(r, "meshes[0].primitives[0]", "element 2 is 5, not below the vertex count 3");
  EXPECT_EQ(r.scene.error().file, "test.gltf");
}

TEST(Malformed, AccessorPastTheEndOfItsBufferView) {
  GltfBuilder b = valid();
  b.doc["accessors"][0]["count"] = 100;
  expect_error(load(b), "accessors[0]", "run past the end of bufferViews[0] (36 bytes)");
  b = valid();
  b.doc["accessors"][0]["byteOffset"] = 4;
  expect_error(load(b), "accessors[0]", "past the end");
}

TEST(Malformed, BufferViewPastTheEndOfItsBuffer) {
  GltfBuilder b = valid();
  b.doc["bufferViews"][1]["byteLength"] = 1000;
  expect_error(load(b), "bufferViews[1]", "past the end of buffers[0]");
  b = valid();
  b.doc["bufferViews"][0]["buffer"] = 3;
  expect_error(load(b), "bufferViews[0]", "buffer 3 does not exist");
}

TEST(Malformed, BadComponentAndElementTypes) {
  GltfBuilder b = valid();
  b.doc["accessors"][0]["componentType"] = 5124;  // INT: not a glTF 2.0 component type
  expect_error(load(b), "accessors[0]", "componentType 5124");
  b = valid();
  b.doc["accessors"][0]["type"] = "VEC2";
  b.doc["accessors"][0]["count"] = 3;
  expect_error(load(b), "accessors[0]", "POSITION must be VEC3");
  b = valid();
  b.doc["accessors"][1]["componentType"] = kFloat;
  expect_error(load(b), "accessors[1]", "indices cannot have FLOAT components");
  b = valid();
  b.doc["accessors"][0]["count"] = 0;
  expect_error(load(b), "accessors[0]", "count is 0");
}

TEST(Malformed, AttributeCountsMustAgree) {
  GltfBuilder b;
  const int pos = triangle(b);
  const int nrm = b.floats({0, 0, 1, 0, 0, 1}, "VEC3");
  b.scene({b.node({{"mesh", b.mesh({{"POSITION", pos}, {"NORMAL", nrm}})}})});
  expect_error(load(b), "meshes[0].primitives[0].attributes.NORMAL", "NORMAL has 2 elements but POSITION has 3");
}

TEST(Malformed, TopologyErrors) {
  GltfBuilder b = valid();
  b.doc["meshes"][0]["primitives"][0]["mode"] = 9;
  expect_error(load(b), "meshes[0].primitives[0]", "mode 9 is not a glTF primitive mode");
  b = valid();
  b.doc["accessors"][1]["count"] = 2;
  expect_error(load(b), "meshes[0].primitives[0]", "TRIANGLES with 2 indices");
}

TEST(Malformed, SparseIndexOutOfRange) {
  GltfBuilder b = valid();
  const std::vector<std::uint8_t> idx = {7};
  const std::vector<float> val = {1, 1, 1};
  const int iv = b.view(idx), vv = b.view(val);
  b.doc["accessors"][0]["sparse"] = {
      {"count", 1}, {"indices", {{"bufferView", iv}, {"componentType", kUByte}}}, {"values", {{"bufferView", vv}}}};
  expect_error(load(b), "accessors[0].sparse.indices", "index 7 at position 0 is not below count 3");
}

TEST(Malformed, ReferencesOutOfRange) {
  GltfBuilder b = valid();
  b.doc["meshes"][0]["primitives"][0]["material"] = 4;
  expect_error(load(b), "meshes[0].primitives[0].material", "material 4 does not exist");
  b = valid();
  b.doc["nodes"][0]["mesh"] = 2;
  expect_error(load(b), "nodes[0].mesh", "mesh 2 does not exist");
  b = valid();
  b.doc["scenes"][0]["nodes"] = {5};
  expect_error(load(b), "scenes[0].nodes[0]", "node 5 does not exist");
  b = valid();
  b.doc["nodes"][0]["children"] = {9};
  expect_error(load(b), "nodes[0].children[0]", "node 9 does not exist");
  b = valid();
  b.add("materials", {{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 3}}}}}});
  expect_error(load(b), "materials[0].pbrMetallicRoughness.baseColorTexture", "texture 3 does not exist");
  b = valid();
  b.doc["nodes"][0]["matrix"] = {1, 0, 0};
  expect_error(load(b), "nodes[0]", "matrix has 3 values, expected 16");
}

TEST(Malformed, CycleInTheNodeGraph) {
  GltfBuilder b = valid();
  b.node({{"children", {2}}});  // 1 -> 2 -> 3 -> 1
  b.node({{"children", {3}}});
  b.node({{"children", {1}}});
  expect_error(load(b), "nodes[1]", "cycle in the node hierarchy");
  b = valid();
  b.doc["nodes"][0]["children"] = {0};
  expect_error(load(b), "nodes[0].children[0]", "is its own child");
}

TEST(Malformed, NodeWithTwoParentsOrARootThatIsAChild) {
  GltfBuilder b = valid();
  b.node({{"children", {0}}});
  b.node({{"children", {0}}});
  expect_error(load(b), "nodes[2].children[0]", "already has parent nodes[1]");
  b = valid();
  b.node({{"children", {0}}});
  expect_error(load(b), "scenes[0].nodes[0]", "nodes[0] is a child of nodes[1], not a root");
}

// 200,000 nested nodes are accepted: traversal is iterative, so depth costs memory, not stack.
TEST(Malformed, VeryDeepHierarchyIsAcceptedWithoutRecursion) {
  constexpr int kDepth = 200000;
  GltfBuilder b;
  const int mesh = b.mesh({{"POSITION", triangle(b)}});
  json nodes = json::array();
  for (int i = 0; i < kDepth; ++i) {
    json n = {{"translation", {0.5, 0, 0}}};
    if (i + 1 < kDepth) n["children"] = {i + 1};
    else n["mesh"] = mesh;
    nodes.push_back(std::move(n));
  }
  b.doc["nodes"] = std::move(nodes);
  b.scene({0});
  const Loaded r = load(b);
  ASSERT_TRUE(r) << error_text(r);
  ASSERT_EQ(r.scene->draws.size(), 1u);
  EXPECT_EQ(r.scene->stats.nodes, std::size_t(kDepth));
  // Exact: 0.5 * k is representable for every partial sum, in double and in float.
  EXPECT_EQ(r.scene->draws[0].world[3].x, 0.5f * kDepth);
}

// A 200,000-node ring is refused, also without recursion.
TEST(Malformed, CycleAmongManyNodesIsReportedWithoutRecursion) {
  constexpr int kLength = 200000;
  GltfBuilder b = valid();
  json& nodes = b.doc["nodes"];
  for (int i = 0; i < kLength; ++i) nodes.push_back({{"children", {1 + (i + 1) % kLength}}});
  const Loaded r = load(b);
  ASSERT_FALSE(r);
  EXPECT_NE(r.scene.error().what.find("cycle in the node hierarchy"), std::string::npos) << r.scene.error().message();
}

TEST(Malformed, JsonErrorsGiveLineAndColumn) {
  const Loaded r = load_text("{\n  \"asset\": {\"version\": \"2.0\"},\n  \"nodes\": [ }\n}");
  ASSERT_FALSE(r);
  EXPECT_EQ(r.scene.error().where, "JSON");
  EXPECT_NE(r.scene.error().what.find("line 3"), std::string::npos) << r.scene.error().message();
  const Loaded empty = load_text("");
  ASSERT_FALSE(empty);
  const Loaded array = load_text("[1, 2]");
  ASSERT_FALSE(array);
  const Loaded no_asset = load_text("{\"nodes\": []}");
  ASSERT_FALSE(no_asset);
  EXPECT_NE(no_asset.scene.error().what.find("asset"), std::string::npos) << no_asset.scene.error().message();
}

TEST(Malformed, DeeplyNestedJsonIsRefusedBeforeParsing) {
  // tinygltf converts extras recursively; 100,000 nested arrays would overflow its stack.
  std::string deep = "{\"asset\": {\"version\": \"2.0\", \"extras\": ";
  deep += std::string(100000, '[') + std::string(100000, ']') + "}}";
  const Loaded r = load_text(deep);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.scene.error().where, "JSON");
  EXPECT_NE(r.scene.error().what.find("deeper than 256 levels"), std::string::npos) << r.scene.error().message();
}

TEST(Malformed, UnsupportedRequiredExtension) {
  GltfBuilder b = valid();
  b.doc["extensionsUsed"] = {"EXT_meshopt_compression"};
  b.doc["extensionsRequired"] = {"EXT_meshopt_compression"};
  expect_error(load(b), "extensionsRequired", "'EXT_meshopt_compression' is required but not supported");
  // Merely used, it is a warning.
  b.doc.erase("extensionsRequired");
  const Loaded r = load(b);
  ASSERT_TRUE(r) << error_text(r);
  EXPECT_NE(warnings_text(r).find("EXT_meshopt_compression"), std::string::npos);
}

TEST(Malformed, MissingAndTruncatedBufferFiles) {
  GltfBuilder b = valid();
  TempDir dir;
  const auto missing = dir.write("missing.gltf", b.json_text("geometry.bin"));
  Loaded r = loaded_scene(missing);
  expect_error(r, "buffers[0]", "cannot open '" + (dir.path() / "geometry.bin").string() + "'");
  EXPECT_EQ(r.scene.error().file, missing.string());
  std::vector<std::uint8_t> short_bin(b.bin.begin(), b.bin.begin() + 20);
  dir.write("geometry.bin", short_bin);
  r = loaded_scene(missing);
  expect_error(r, "buffers[0]", "has 20 bytes but byteLength is 48 (truncated file?)");
  const Loaded none = loaded_scene(dir.path() / "nothing-here.gltf");
  ASSERT_FALSE(none);
  EXPECT_NE(none.scene.error().message().find("nothing-here.gltf: file: cannot open: "), std::string::npos)
      << none.scene.error().message();
  const Loaded folder = loaded_scene(dir.path());
  ASSERT_FALSE(folder);
  EXPECT_NE(folder.scene.error().what.find("is a directory"), std::string::npos) << folder.scene.error().message();
}

TEST(Malformed, UrisOutsideTheSceneFolderAreRefused) {
  GltfBuilder b = valid();
  TempDir dir;
  dir.write("scenes/geometry.bin", b.bin);
  dir.write("geometry.bin", b.bin);  // what an escape would reach
  const std::string inside = (dir.path() / "scenes").string();
  struct Case {
    std::string uri, reason;
  };
  const std::vector<Case> cases = {
      {(dir.path() / "geometry.bin").string(), "absolute path"},
      {"../geometry.bin", "escapes the scene folder"},
      {"%2E%2E/geometry.bin", "escapes the scene folder"},
      {"sub/../../geometry.bin", "escapes the scene folder"},
      {"~/geometry.bin", "home-relative"},
      {"http://example.com/geometry.bin", "scheme 'http:'"},
      {"file://" + (dir.path() / "geometry.bin").string(), "file: URI"},
  };
  for (const Case& c : cases) {
    const auto path = dir.write("scenes/scene.gltf", b.json_text(c.uri));
    expect_error(loaded_scene(path), "buffers[0]", c.reason);
    // allow_outside_uris opens paths (not network schemes).
    SceneLoadOptions o;
    o.allow_outside_uris = true;
    const Loaded r = loaded_scene(path, o);
    if (c.reason == "scheme 'http:'" || c.reason == "home-relative") {
      EXPECT_FALSE(r) << c.uri;
    } else {
      EXPECT_TRUE(r) << c.uri << ": " << error_text(r);
    }
  }
  // Image URIs follow the same policy (an error, not a missing-image warning).
  GltfBuilder g = valid();
  g.add("images", {{"uri", "../secret.png"}});
  expect_error(load_text(g.gltf_embedded(), {}, inside), "images[0]", "escapes the scene folder");
  // From memory with no base folder, any external file is refused.
  expect_error(load_text(b.json_text("geometry.bin")), "buffers[0]", "no base folder");
}

TEST(Malformed, TruncatedGlb) {
  const std::vector<std::uint8_t> glb = valid().glb();
  for (std::size_t cut : {std::size_t(1), std::size_t(10), glb.size() / 2, glb.size() - 13}) {
    const std::vector<std::uint8_t> part(glb.begin(), glb.end() - static_cast<std::ptrdiff_t>(cut));
    const Loaded r = loaded_scene_from_memory(part, {}, "cut.glb");
    ASSERT_FALSE(r) << "cut " << cut;
    EXPECT_NE(r.scene.error().what.find("GLB truncated"), std::string::npos) << r.scene.error().message();
    EXPECT_EQ(r.scene.error().file, "cut.glb");
  }
  // The BIN chunk shorter than the buffer the JSON declares.
  GltfBuilder b = valid();
  std::vector<std::uint8_t> bin = b.bin;
  bin.resize(24);
  const std::string json = b.json_text("", false);
  const std::vector<std::uint8_t> short_bin = write_glb(json, bin);
  const Loaded r = loaded_scene_from_memory(short_bin, {}, "short.glb");
  expect_error(r, "buffers[0]", "exceeds the GLB BIN chunk (24 bytes)");
}

TEST(Malformed, DataUriSizeMismatchAndLimit) {
  GltfBuilder b = valid();
  std::string text = b.json_text("data:application/octet-stream;base64," + base64(b.bin.data(), b.bin.size() - 4));
  expect_error(load_text(text), "buffers[0]", "decodes to 44 bytes but byteLength is 48");
  SceneLoadOptions o;
  o.max_data_uri_bytes = 16;
  expect_error(load(b, o), "buffers[0]", "over the 16-byte data URI limit");
}

TEST(Malformed, MemoryCapRefusesAbsurdSizesBeforeAllocating) {
  GltfBuilder b = valid();
  b.doc["buffers"] = json::array();  // replaced by json_text; set byteLength via a raw edit below
  std::string text = b.gltf_embedded();
  // A declared byteLength of 1 PB is refused outright.
  json doc = json::parse(text);
  doc["buffers"][0]["byteLength"] = 1000000000000000ull;
  expect_error(load_text(doc.dump()), "buffers[0]", "exceeds the 2147483648-byte load limit");
  // An accessor without a buffer view (all zeros) claiming 2*10^8 vertices (2.4 GB decoded).
  GltfBuilder z;
  const int huge = z.accessor(-1, kFloat, 200000000, "VEC3");
  z.scene({z.node({{"mesh", z.mesh({{"POSITION", huge}})}})});
  const Loaded r = load_text(z.doc.dump());
  ASSERT_FALSE(r);
  EXPECT_NE(r.scene.error().what.find("load limit"), std::string::npos) << r.scene.error().message();
  // A document of a million tiny values: its DOM is counted before tinygltf builds it.
  std::string many = R"({"asset": {"version": "2.0", "extras": [)";
  for (int i = 0; i < 1000000; ++i) many += i ? ",0" : "0";
  many += "]}}";
  SceneLoadOptions small;
  small.max_bytes = 64 << 20;
  expect_error(load_text(many, small), "JSON", "the parsed document (1000004 values)");
  // A tight cap on an ordinary file.
  SceneLoadOptions o;
  o.max_bytes = 100;
  const Loaded capped = load(valid(), o);
  ASSERT_FALSE(capped);
  EXPECT_NE(capped.scene.error().what.find("exceeds the 100-byte load limit"), std::string::npos)
      << capped.scene.error().message();
}

TEST(Malformed, MissingImageIsAWarningWithAVisibleFallback) {
  GltfBuilder b = valid();
  const int image = b.add("images", {{"uri", "textures/gone.png"}, {"name", "wood"}});
  const int tex = b.add("textures", {{"source", image}});
  b.add("materials", {{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", tex}}}}}});
  b.doc["meshes"][0]["primitives"][0]["material"] = 0;
  TempDir dir;
  dir.write("geometry.bin", b.bin);
  const Loaded r = loaded_scene(dir.write("scene.gltf", b.json_text("geometry.bin")));
  ASSERT_TRUE(r) << error_text(r);
  ASSERT_EQ(r.warnings.size(), 1u) << warnings_text(r);
  EXPECT_EQ(r.warnings[0].where, "images[0]");
  EXPECT_NE(r.warnings[0].what.find("gone.png"), std::string::npos) << r.warnings[0].what;
  EXPECT_NE(r.warnings[0].what.find("fallback"), std::string::npos) << r.warnings[0].what;
  const Material& m = r.scene->materials[0];
  ASSERT_TRUE(m.base_color_texture.present());
  const SceneImage& img = r.scene->images[static_cast<std::size_t>(r.scene->textures[0].image)];
  EXPECT_TRUE(img.is_fallback);
  EXPECT_EQ(img.name, "wood");
  ASSERT_EQ(img.width, 8);
  ASSERT_EQ(img.rgba8.size(), 8u * 8u * 4u);
  // Magenta and black cells.
  EXPECT_EQ(img.rgba8[0], 255);
  EXPECT_EQ(img.rgba8[1], 0);
  EXPECT_EQ(img.rgba8[2], 255);
  EXPECT_EQ(img.rgba8[2 * 4], 0);
  EXPECT_EQ(r.scene->stats.fallback_images, 1u);
}

TEST(Malformed, UndecodableImageIsAWarningWithAFallback) {
  GltfBuilder b = valid();
  const std::vector<std::uint8_t> junk = {'n', 'o', 't', ' ', 'a', ' ', 'p', 'n', 'g'};
  const int image = b.add("images", {{"bufferView", b.view(junk)}, {"mimeType", "image/png"}});
  b.add("textures", {{"source", image}});
  const Loaded r = load(b);
  ASSERT_TRUE(r) << error_text(r);
  ASSERT_EQ(r.warnings.size(), 1u) << warnings_text(r);
  EXPECT_EQ(r.warnings[0].where, "images[0]");
  EXPECT_NE(r.warnings[0].what.find("cannot be decoded"), std::string::npos) << r.warnings[0].what;
  EXPECT_TRUE(r.scene->images[0].is_fallback);
  // An image whose buffer view does not exist is an error, not a warning.
  b.doc["images"][0]["bufferView"] = 40;
  expect_error(load(b), "images[0]", "bufferView 40 does not exist");
}

TEST(Malformed, TextureWithoutAnySupportedSource) {
  GltfBuilder b = valid();
  b.add("textures", {{"extensions", {{"KHR_texture_basisu", {{"source", 0}}}}}});
  const Loaded r = load(b);
  ASSERT_TRUE(r) << error_text(r);
  EXPECT_NE(warnings_text(r).find("textures[0]: has no image in a supported format (only KHR_texture_basisu)"),
            std::string::npos)
      << warnings_text(r);
  EXPECT_TRUE(r.scene->images[static_cast<std::size_t>(r.scene->textures[0].image)].is_fallback);
}

TEST(Malformed, GarbageNeverCrashes) {
  // Every prefix of a valid GLB and of a valid .gltf, and byte flips through a GLB: each gives a
  // result (loaded or error), never a crash. Run under the sanitizer build to catch memory errors.
  const std::vector<std::uint8_t> glb = valid().glb();
  const std::string text = valid().gltf_embedded();
  for (std::size_t n = 0; n < glb.size(); n += 3) {
    (void)loaded_scene_from_memory(std::span<const std::uint8_t>(glb.data(), n), {}, "prefix.glb");
  }
  for (std::size_t n = 0; n < text.size(); n += 7) (void)load_text(text.substr(0, n));
  std::vector<std::uint8_t> flipped = glb;
  for (std::size_t i = 0; i < flipped.size(); ++i) {
    flipped[i] ^= 0x5A;
    (void)loaded_scene_from_memory(flipped, {}, "flipped.glb");
    flipped[i] ^= 0x5A;
  }
  SUCCEED();
}

}  // namespace
}  // namespace flythrough
