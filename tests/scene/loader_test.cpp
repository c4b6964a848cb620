// What the loader produces from small, hand-built glTF files: transforms, topology, attribute
// decoding, generated data, materials, lights, cameras, scenes and the file variants.
#include "gltf_builder.h"

#include "scene/load_scene.h"

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>
#include <gtest/gtest.h>

#include <cmath>

namespace flythrough {
namespace {

using namespace flythrough::test;

// 1e-5: float rounding of products of a few terms with magnitudes up to ~10.
constexpr float kEps = 1e-5f;

void expect_near(const glm::vec3& a, const glm::vec3& b, float eps, const std::string& what) {
  EXPECT_NEAR(a.x, b.x, eps) << what;
  EXPECT_NEAR(a.y, b.y, eps) << what;
  EXPECT_NEAR(a.z, b.z, eps) << what;
}

glm::vec3 apply(const glm::mat4& m, const glm::vec3& p) { return glm::vec3(m * glm::vec4(p, 1)); }

// One triangle (CCW seen from +Z) and its POSITION accessor.
int triangle(GltfBuilder& b) { return b.floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3"); }

const DrawInstance& draw_of_node(const Scene& s, int node) {
  for (const DrawInstance& d : s.draws)
    if (d.node == node) return d;
  ADD_FAILURE() << "no draw for node " << node;
  return s.draws.front();
}

TEST(Loader, SingleTriangleWithoutNormalsOrIndices) {
  GltfBuilder b;
  b.scene({b.node({{"mesh", b.mesh({{"POSITION", triangle(b)}})}})});
  const Loaded r = load(b);
  ASSERT_TRUE(r) << error_text(r);
  EXPECT_TRUE(r.warnings.empty()) << warnings_text(r);
  const Scene& s = *r.scene;
  ASSERT_EQ(s.primitives.size(), 1u);
  const Primitive& p = s.primitives[0];
  EXPECT_EQ(p.triangle_count(), 1u);
  EXPECT_EQ(p.indices, (std::vector<std::uint32_t>{0, 1, 2}));
  ASSERT_EQ(p.normals.size(), 3u);
  EXPECT_EQ(p.normals[0], glm::vec3(0, 0, 1));  // flat, toward the counter-clockwise side
  EXPECT_TRUE(p.normals_generated);
  EXPECT_EQ(s.stats.triangles, 1u);
  EXPECT_EQ(s.bounds.min, glm::vec3(0, 0, 0));
  EXPECT_EQ(s.bounds.max, glm::vec3(1, 1, 0));
  // No material: the loader's default one, always a valid index.
  ASSERT_LT(static_cast<std::size_t>(p.material), s.materials.size());
  EXPECT_TRUE(s.materials[static_cast<std::size_t>(p.material)].is_default);
}

TEST(Loader, TrsHierarchyMatchesClosedForm) {
  GltfBuilder b;
  const int mesh = b.mesh({{"POSITION", triangle(b)}});
  const double h = std::sqrt(0.5);
  // child: T(1,0,0) S(2); parent: T(1,2,3) Ry(90 degrees). Ry(90) maps (x, y, z) to (z, y, -x).
  const int child = b.node({{"mesh", mesh}, {"translation", {1, 0, 0}}, {"scale", {2, 2, 2}}});
  const int parent = b.node({{"children", {child}}, {"translation", {1, 2, 3}}, {"rotation", {0, h, 0, h}}});
  b.scene({parent});
  const Loaded r = load(b);
  ASSERT_TRUE(r) << error_text(r);
  const DrawInstance& d = draw_of_node(*r.scene, child);
  // (1,0,0): S -> (2,0,0), T -> (3,0,0), R -> (0,0,-3), T -> (1,2,0).
  expect_near(apply(d.world, {1, 0, 0}), {1, 2, 0}, kEps, "x axis point");
  // (0,1,0): S -> (0,2,0), T -> (1,2,0), R -> (0,2,-1), T -> (1,4,2).
  expect_near(apply(d.world, {0, 1, 0}), {1, 4, 2}, kEps, "y axis point");
  EXPECT_FALSE(d.flips_winding);
  EXPECT_EQ(r.scene->stats.nodes, 2u);
  // The triangle's corners map to (1,2,2), (1,2,0), (1,4,2); the corner-box bound is exact for a
  // right-angle rotation.
  expect_near(r.scene->bounds.min, {1, 2, 0}, kEps, "bounds min");
  expect_near(r.scene->bounds.max, {1, 4, 2}, kEps, "bounds max");
}

TEST(Loader, MatrixNodesAreColumnMajorAndCompose) {
  GltfBuilder b;
  const int mesh = b.mesh({{"POSITION", triangle(b)}});
  // Column-major: the last column is the translation (5, 6, 7); the upper 3x3 scales x by 3.
  const int child = b.node({{"mesh", mesh}, {"matrix", {3, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 5, 6, 7, 1}}});
  const int parent = b.node({{"children", {child}}, {"translation", {0, 0, 10}}});
  b.scene({parent});
  const Loaded r = load(b);
  ASSERT_TRUE(r) << error_text(r);
  expect_near(apply(draw_of_node(*r.scene, child).world, {1, 1, 1}), {8, 7, 18}, kEps, "matrix then parent");
}

TEST(Loader, StripsAndFansBecomeTriangleLists) {
  GltfBuilder b;
  const int pos = b.floats({0, 1, 0, 0, 0, 0, 1, 1, 0, 1, 0, 0, 2, 1, 0}, "VEC3");
  const int strip = b.mesh({{"POSITION", pos}}, -1, 5);
  const int fan = b.mesh({{"POSITION", pos}}, b.indices({0, 1, 3, 4}), 6);
  b.scene({b.node({{"mesh", strip}}), b.node({{"mesh", fan}})});
  const Loaded r = load(b);
  ASSERT_TRUE(r) << error_text(r);
  ASSERT_EQ(r.scene->primitives.size(), 2u);
  const Primitive& s = r.scene->primitives[0];
  const Primitive& f = r.scene->primitives[1];
  EXPECT_EQ(s.triangle_count(), 3u);
  EXPECT_EQ(f.triangle_count(), 2u);
  // Flat normals are computed after conversion, so every triangle of the strip must face +Z
  // (the strip's first triangle (0,1,2) = (0,1)->(0,0)->(1,1) is counter-clockwise).
  for (const glm::vec3& n : s.normals) EXPECT_EQ(n, glm::vec3(0, 0, 1));
  // Fan (v1, v2, v0) order from indices {0, 1, 3, 4}: (1, 3, 0), (3, 4, 0) before un-indexing.
  EXPECT_EQ(f.positions[0], glm::vec3(0, 0, 0));
  EXPECT_EQ(f.positions[1], glm::vec3(1, 0, 0));
  EXPECT_EQ(f.positions[2], glm::vec3(0, 1, 0));
  EXPECT_EQ(r.scene->stats.triangles, 5u);
}

TEST(Loader, PointsAndLinesAreSkippedWithAWarning) {
  GltfBuilder b;
  const int pos = triangle(b);
  const int points = b.mesh({{"POSITION", pos}}, -1, 0);
  const int lines = b.mesh({{"POSITION", pos}}, -1, 3);
  const int tris = b.mesh({{"POSITION", pos}});
  b.scene({b.node({{"mesh", points}}), b.node({{"mesh", lines}}), b.node({{"mesh", tris}})});
  const Loaded r = load(b);
  ASSERT_TRUE(r) << error_text(r);
  EXPECT_EQ(r.scene->stats.skipped_primitives, 2u);
  EXPECT_EQ(r.scene->primitives.size(), 1u);
  EXPECT_EQ(r.scene->draws.size(), 1u);
  const std::string w = warnings_text(r);
  EXPECT_NE(w.find("meshes[0].primitives[0]: points primitive skipped"), std::string::npos) << w;
  EXPECT_NE(w.find("meshes[1].primitives[0]: lines primitive skipped"), std::string::npos) << w;
}

TEST(Loader, NormalizedIntegerAttributesDecodeBySpecFormula) {
  GltfBuilder b;
  const std::vector<std::uint16_t> pos = {0, 0, 0, 65535, 0, 0, 0, 32768, 65535};
  // NORMAL as normalized bytes, padded to the 4-byte element alignment vertex attributes need.
  const std::vector<std::int8_t> nrm = {0, 0, 127, 0, 0, -128, 0, 0, 0, 127, 0, 0};
  const std::vector<std::uint8_t> uv = {0, 255, 51, 102, 255, 0};
  const std::vector<std::uint8_t> col = {255, 0, 0, 0, 0, 255, 0, 0, 0, 0, 255, 0};  // VEC3, stride 4
  const int nv = b.view(nrm, 4);
  const int cv = b.view(col, 4);
  const int m = b.mesh({{"POSITION", b.data(pos, kUShort, "VEC3", true)},
                        {"NORMAL", b.accessor(nv, kByte, 3, "VEC3", true)},
                        {"TEXCOORD_0", b.data(uv, kUByte, "VEC2", true)},
                        {"COLOR_0", b.accessor(cv, kUByte, 3, "VEC3", true)}});
  b.scene({b.node({{"mesh", m}})});
  const Loaded r = load(b);
  ASSERT_TRUE(r) << error_text(r);
  const Primitive& p = r.scene->primitives[0];
  EXPECT_EQ(p.positions[1], glm::vec3(1, 0, 0));
  // 32768 / 65535, to float rounding.
  EXPECT_NEAR(p.positions[2].y, 32768.0f / 65535.0f, 1e-7f);
  EXPECT_EQ(p.normals[0], glm::vec3(0, 0, 1));
  EXPECT_EQ(p.normals[1], glm::vec3(0, -1, 0));  // -128 / 127 clamps to -1
  EXPECT_FALSE(p.normals_generated);
  EXPECT_EQ(p.texcoords0[0], glm::vec2(0, 1));
  EXPECT_NEAR(p.texcoords0[1].x, 0.2f, 1e-7f);
  EXPECT_NEAR(p.texcoords0[1].y, 0.4f, 1e-7f);
  EXPECT_EQ(p.colors0[0], glm::vec4(1, 0, 0, 1));  // VEC3 colors get alpha 1
  EXPECT_EQ(p.colors0[2], glm::vec4(0, 0, 1, 1));
}

TEST(Loader, QuantizedPositionsWithNodeScale) {
  // KHR_mesh_quantization: unnormalized shorts, dequantized by the node's scale.
  GltfBuilder b;
  b.doc["extensionsUsed"] = {"KHR_mesh_quantization"};
  b.doc["extensionsRequired"] = {"KHR_mesh_quantization"};
  const std::vector<std::int16_t> pos = {100, -200, 300, 0, 0, 0, 0, 0, 0, 100, 0, 0};  // VEC3 + pad
  const int pv = b.view(pos, 8);  // element 6 bytes, stride 8 (4-byte aligned)
  const std::vector<std::uint16_t> uv = {0, 0, 1000, 0, 0, 2000};
  const int m = b.mesh({{"POSITION", b.accessor(pv, kShort, 3, "VEC3")}, {"TEXCOORD_0", b.data(uv, kUShort, "VEC2")}});
  const int n = b.node({{"mesh", m}, {"scale", {0.01, 0.01, 0.01}}});
  b.scene({n});
  const Loaded r = load(b);
  ASSERT_TRUE(r) << error_text(r);
  const Primitive& p = r.scene->primitives[0];
  EXPECT_EQ(p.positions[0], glm::vec3(100, -200, 300));
  EXPECT_EQ(p.positions[2], glm::vec3(0, 100, 0));
  EXPECT_EQ(p.texcoords0[1], glm::vec2(1000, 0));
  expect_near(apply(r.scene->draws[0].world, p.positions[0]), {1, -2, 3}, kEps, "dequantized");
}

TEST(Loader, SparseAccessorsSubstituteValues) {
  GltfBuilder b;
  const int base = b.floats({0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0}, "VEC3");
  const std::vector<std::uint8_t> idx = {1, 3};
  const std::vector<float> val = {5, 0, 0, 6, 6, 0};
  const int iv = b.view(idx);
  const int vv = b.view(val);
  b.doc["accessors"][base]["sparse"] = {
      {"count", 2}, {"indices", {{"bufferView", iv}, {"componentType", kUByte}}}, {"values", {{"bufferView", vv}}}};
  // A second accessor with no buffer view: zeros, then substitution.
  const int zeros = b.accessor(-1, kFloat, 4, "VEC3");
  b.doc["accessors"][zeros]["sparse"] = b.doc["accessors"][base]["sparse"];
  const int ind = b.indices({0, 1, 2, 1, 3, 2});
  const int m1 = b.mesh({{"POSITION", base}}, ind);
  const int m2 = b.mesh({{"POSITION", zeros}}, ind);
  b.scene({b.node({{"mesh", m1}}), b.node({{"mesh", m2}})});
  const Loaded r = load(b);
  ASSERT_TRUE(r) << error_text(r);
  // Flat normals un-index, so read the substituted vertices through the original indices:
  // corners 1 and 4 were vertex 1, corner 4 of triangle 2 (index 3) is vertex 3.
  const Primitive& p = r.scene->primitives[0];
  EXPECT_EQ(p.positions[0], glm::vec3(0, 0, 0));
  EXPECT_EQ(p.positions[1], glm::vec3(5, 0, 0));
  EXPECT_EQ(p.positions[4], glm::vec3(6, 6, 0));
  const Primitive& q = r.scene->primitives[1];
  EXPECT_EQ(q.positions[0], glm::vec3(0, 0, 0));
  EXPECT_EQ(q.positions[1], glm::vec3(5, 0, 0));
  EXPECT_EQ(q.positions[2], glm::vec3(0, 0, 0));
  EXPECT_EQ(q.positions[4], glm::vec3(6, 6, 0));
}

TEST(Loader, InterleavedAttributesAndShortIndices) {
  GltfBuilder b;
  // position(3) normal(3) per vertex, stride 24.
  const std::vector<float> v = {0, 0, 0, 0, 0, 1, 1, 0, 0, 0, 0, 1, 0, 1, 0, 0, 0, 1};
  const int view = b.view(v, 24);
  const int pos = b.accessor(view, kFloat, 3, "VEC3");
  const int nrm = b.accessor(view, kFloat, 3, "VEC3", false, 12);
  const std::vector<std::uint16_t> idx = {0, 1, 2};
  const int m = b.mesh({{"POSITION", pos}, {"NORMAL", nrm}}, b.data(idx, kUShort, "SCALAR"));
  b.scene({b.node({{"mesh", m}})});
  const Loaded r = load(b);
  ASSERT_TRUE(r) << error_text(r);
  const Primitive& p = r.scene->primitives[0];
  EXPECT_EQ(p.positions[1], glm::vec3(1, 0, 0));
  EXPECT_EQ(p.normals[2], glm::vec3(0, 0, 1));
  EXPECT_EQ(p.indices, (std::vector<std::uint32_t>{0, 1, 2}));
  EXPECT_FALSE(p.normals_generated);
}

// A material with a normal map on a real (tiny, embedded) PNG texture.
int normal_mapped_material(GltfBuilder& b) {
  const std::vector<std::uint8_t> png = png_rgba(2, 2, std::vector<std::uint8_t>(16, 128));
  const int image = b.add("images", {{"bufferView", b.view(png)}, {"mimeType", "image/png"}});
  const int tex = b.add("textures", {{"source", image}});
  return b.add("materials", {{"normalTexture", {{"index", tex}}}});
}

TEST(Loader, TangentsAreGeneratedForNormalMaps) {
  GltfBuilder b;
  const int mat = normal_mapped_material(b);
  const int pos = b.floats({0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0}, "VEC3");
  const int nrm = b.floats({0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1}, "VEC3");
  const int uv = b.floats({0, 1, 1, 1, 1, 0, 0, 0}, "VEC2");  // u along +x, v down (-y)
  const int m = b.mesh({{"POSITION", pos}, {"NORMAL", nrm}, {"TEXCOORD_0", uv}}, b.indices({0, 1, 2, 0, 2, 3}), 4, mat);
  const int plain = b.mesh({{"POSITION", pos}, {"NORMAL", nrm}, {"TEXCOORD_0", uv}}, b.indices({0, 1, 2}));
  b.scene({b.node({{"mesh", m}}), b.node({{"mesh", plain}})});
  const Loaded r = load(b);
  ASSERT_TRUE(r) << error_text(r);
  EXPECT_TRUE(r.warnings.empty()) << warnings_text(r);
  const Primitive& p = r.scene->primitives[0];
  ASSERT_EQ(p.tangents.size(), 4u);
  EXPECT_TRUE(p.tangents_generated);
  for (const glm::vec4& t : p.tangents) {
    expect_near(glm::vec3(t), {1, 0, 0}, 1e-6f, "tangent");
    EXPECT_EQ(t.w, 1.0f);
  }
  // Without a normal map nothing is generated.
  EXPECT_TRUE(r.scene->primitives[1].tangents.empty());
  ASSERT_FALSE(r.scene->images[0].is_fallback);
  EXPECT_EQ(r.scene->images[0].width, 2);
  EXPECT_EQ(r.scene->images[0].rgba8[0], 128);
}

TEST(Loader, NegativeScaleFlipsWindingAndTwoFlipsCancel) {
  GltfBuilder b;
  const int mesh = b.mesh({{"POSITION", triangle(b)}});
  const int twice = b.node({{"mesh", mesh}, {"scale", {1, -1, 1}}});
  const int mirrored = b.node({{"mesh", mesh}, {"scale", {-1, 1, 1}}, {"children", {twice}}});
  const int plain = b.node({{"mesh", mesh}});
  b.scene({mirrored, plain});
  const Loaded r = load(b);
  ASSERT_TRUE(r) << error_text(r);
  EXPECT_TRUE(draw_of_node(*r.scene, mirrored).flips_winding);
  EXPECT_FALSE(draw_of_node(*r.scene, twice).flips_winding);
  EXPECT_FALSE(draw_of_node(*r.scene, plain).flips_winding);
  // One mesh, three instances: the primitive is stored once.
  EXPECT_EQ(r.scene->primitives.size(), 1u);
  EXPECT_EQ(r.scene->stats.triangles, 3u);
  EXPECT_EQ(r.scene->stats.unique_triangles, 1u);
}

TEST(Loader, DefaultSceneAndSceneIndexOption) {
  GltfBuilder b;
  const int one = b.mesh({{"POSITION", triangle(b)}});
  const int two = b.mesh({{"POSITION", b.floats({0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0}, "VEC3")}});
  b.scene({b.node({{"mesh", one}})});
  b.scene({b.node({{"mesh", two}})});
  b.doc["scene"] = 1;
  const Loaded def = load(b);
  ASSERT_TRUE(def) << error_text(def);
  EXPECT_EQ(def.scene->scene_index, 1);
  EXPECT_EQ(def.scene->scene_count, 2);
  EXPECT_EQ(def.scene->stats.triangles, 2u);
  SceneLoadOptions o;
  o.scene_index = 0;
  const Loaded first = load(b, o);
  ASSERT_TRUE(first);
  EXPECT_EQ(first.scene->stats.triangles, 1u);
  // Only the chosen scene's meshes are converted.
  EXPECT_EQ(first.scene->meshes.size(), 1u);
  o.scene_index = 2;
  const Loaded none = load(b, o);
  ASSERT_FALSE(none);
  EXPECT_EQ(none.scene.error().where, "scenes");
  EXPECT_EQ(none.scene.error().what, "scene 2 was requested but the file has 2 scenes");
  // Without "scene", the first scene is the default.
  b.doc.erase("scene");
  const Loaded implicit = load(b);
  ASSERT_TRUE(implicit);
  EXPECT_EQ(implicit.scene->scene_index, 0);
}

TEST(Loader, PunctualLightsInWorldSpace) {
  GltfBuilder b;
  b.doc["extensionsUsed"] = {"KHR_lights_punctual"};
  b.doc["extensions"]["KHR_lights_punctual"]["lights"] = {
      {{"type", "point"}, {"color", {1, 0.5, 0.25}}, {"intensity", 40}, {"range", 12}, {"name", "bulb"}},
      {{"type", "spot"}, {"spot", {{"innerConeAngle", 0.2}, {"outerConeAngle", 0.6}}}},
      {{"type", "directional"}, {"intensity", 3}},
  };
  const double h = std::sqrt(0.5);
  auto light = [](int i) { return json{{"KHR_lights_punctual", {{"light", i}}}}; };
  const int point = b.node({{"translation", {1, 2, 3}}, {"extensions", light(0)}});
  const int spot = b.node({{"rotation", {h, 0, 0, h}}, {"translation", {0, 5, 0}}, {"extensions", light(1)}});
  const int sun = b.node({{"extensions", light(2)}});
  const int parent = b.node({{"rotation", {0, h, 0, h}}, {"children", {sun}}});
  b.scene({point, spot, parent, b.node({{"mesh", b.mesh({{"POSITION", triangle(b)}})}})});
  const Loaded r = load(b);
  ASSERT_TRUE(r) << error_text(r);
  ASSERT_EQ(r.scene->lights.size(), 3u);
  const Light& p = r.scene->lights[0];
  EXPECT_EQ(p.type, Light::Type::Point);
  EXPECT_EQ(p.name, "bulb");
  EXPECT_EQ(p.color, glm::vec3(1, 0.5f, 0.25f));
  EXPECT_EQ(p.intensity, 40.0f);
  EXPECT_EQ(p.range, 12.0f);
  EXPECT_EQ(p.position, glm::vec3(1, 2, 3));
  const Light& s = r.scene->lights[1];
  EXPECT_EQ(s.type, Light::Type::Spot);
  EXPECT_NEAR(s.inner_cone_angle, 0.2f, 1e-7f);
  EXPECT_NEAR(s.outer_cone_angle, 0.6f, 1e-7f);
  EXPECT_EQ(s.range, 0.0f);  // unset: infinite
  expect_near(s.direction, {0, 1, 0}, kEps, "Rx(90) maps -Z to +Y");
  expect_near(s.position, {0, 5, 0}, kEps, "spot position");
  const Light& d = r.scene->lights[2];
  EXPECT_EQ(d.type, Light::Type::Directional);
  expect_near(d.direction, {-1, 0, 0}, kEps, "Ry(90) maps -Z to -X");
  EXPECT_EQ(d.color, glm::vec3(1));  // default white
}

TEST(Loader, CamerasInWorldSpace) {
  GltfBuilder b;
  b.add("cameras", {{"type", "perspective"},
                    {"perspective", {{"yfov", 0.7}, {"znear", 0.1}, {"zfar", 100}, {"aspectRatio", 1.5}}}});
  b.add("cameras",
        {{"type", "orthographic"}, {"orthographic", {{"xmag", 2}, {"ymag", 1}, {"znear", 0}, {"zfar", 10}}}});
  const double h = std::sqrt(0.5);
  const int c0 = b.node({{"camera", 0}, {"translation", {0, 0, 5}}});
  const int c1 = b.node({{"camera", 1}, {"rotation", {0, h, 0, h}}});
  b.scene({c0, c1, b.node({{"mesh", b.mesh({{"POSITION", triangle(b)}})}})});
  const Loaded r = load(b);
  ASSERT_TRUE(r) << error_text(r);
  ASSERT_EQ(r.scene->cameras.size(), 2u);
  const SceneCamera& p = r.scene->cameras[0];
  EXPECT_EQ(p.type, SceneCamera::Type::Perspective);
  EXPECT_NEAR(p.yfov, 0.7f, 1e-7f);
  EXPECT_NEAR(p.aspect_ratio, 1.5f, 1e-7f);
  EXPECT_EQ(p.position, glm::vec3(0, 0, 5));
  EXPECT_EQ(p.forward, glm::vec3(0, 0, -1));
  EXPECT_EQ(p.up, glm::vec3(0, 1, 0));
  const SceneCamera& o = r.scene->cameras[1];
  EXPECT_EQ(o.type, SceneCamera::Type::Orthographic);
  EXPECT_EQ(o.xmag, 2.0f);
  expect_near(o.forward, {-1, 0, 0}, kEps, "rotated camera forward");
}

TEST(Loader, MaterialsAlphaModesEmissiveStrengthAndTextureTransform) {
  GltfBuilder b;
  b.doc["extensionsUsed"] = {"KHR_texture_transform", "KHR_materials_emissive_strength"};
  const std::vector<std::uint8_t> png = png_rgba(1, 1, {255, 255, 255, 255});
  const int image = b.add("images", {{"uri", "data:image/png;base64," + base64(png.data(), png.size())}});
  const int sampler = b.add("samplers", {{"wrapS", 33071}, {"wrapT", 33648}, {"magFilter", 9728}, {"minFilter", 9984}});
  const int tex = b.add("textures", {{"source", image}, {"sampler", sampler}});
  b.add("materials", {{"name", "glass"},
                      {"alphaMode", "BLEND"},
                      {"doubleSided", true},
                      {"emissiveFactor", {1, 0.5, 0}},
                      {"extensions", {{"KHR_materials_emissive_strength", {{"emissiveStrength", 5}}}}},
                      {"pbrMetallicRoughness",
                       {{"baseColorFactor", {0.5, 0.6, 0.7, 0.4}},
                        {"metallicFactor", 0.25},
                        {"roughnessFactor", 0.75},
                        {"baseColorTexture",
                         {{"index", tex},
                          {"texCoord", 0},
                          {"extensions",
                           {{"KHR_texture_transform",
                             {{"offset", {0.5, 0.25}}, {"rotation", 0.3}, {"scale", {2, 3}}, {"texCoord", 1}}}}}}}}}});
  b.add("materials",
        {{"alphaMode", "MASK"}, {"alphaCutoff", 0.3}, {"occlusionTexture", {{"index", tex}, {"strength", 0.5}}}});
  b.add("materials", json::object());
  const int pos = triangle(b);
  json prims = json::array();
  for (int m = 0; m < 3; ++m) prims.push_back({{"attributes", {{"POSITION", pos}}}, {"material", m}});
  const int mesh = b.add("meshes", {{"primitives", prims}});
  b.scene({b.node({{"mesh", mesh}})});
  const Loaded r = load(b);
  ASSERT_TRUE(r) << error_text(r);
  EXPECT_TRUE(r.warnings.empty()) << warnings_text(r);
  ASSERT_EQ(r.scene->materials.size(), 3u);  // no default material needed
  const Material& glass = r.scene->materials[0];
  EXPECT_EQ(glass.name, "glass");
  EXPECT_EQ(glass.alpha_mode, AlphaMode::Blend);
  EXPECT_TRUE(glass.double_sided);
  EXPECT_EQ(glass.emissive_strength, 5.0f);
  EXPECT_EQ(glass.emissive_factor, glm::vec3(1, 0.5f, 0));
  EXPECT_EQ(glass.base_color_factor, glm::vec4(0.5f, 0.6f, 0.7f, 0.4f));
  EXPECT_EQ(glass.metallic_factor, 0.25f);
  EXPECT_EQ(glass.roughness_factor, 0.75f);
  const TextureSlot& slot = glass.base_color_texture;
  EXPECT_EQ(slot.texture, tex);
  EXPECT_EQ(slot.texcoord, 1);  // the extension's texCoord overrides the slot's
  ASSERT_TRUE(slot.transform.has_value());
  EXPECT_EQ(slot.transform->offset, glm::vec2(0.5f, 0.25f));
  EXPECT_NEAR(slot.transform->rotation, 0.3f, 1e-7f);
  EXPECT_EQ(slot.transform->scale, glm::vec2(2, 3));
  const Material& mask = r.scene->materials[1];
  EXPECT_EQ(mask.alpha_mode, AlphaMode::Mask);
  EXPECT_NEAR(mask.alpha_cutoff, 0.3f, 1e-7f);
  EXPECT_EQ(mask.occlusion_strength, 0.5f);
  EXPECT_FALSE(mask.occlusion_texture.transform.has_value());
  const Material& plain = r.scene->materials[2];
  EXPECT_EQ(plain.alpha_mode, AlphaMode::Opaque);
  EXPECT_EQ(plain.alpha_cutoff, 0.5f);
  EXPECT_EQ(plain.emissive_strength, 1.0f);
  EXPECT_FALSE(plain.double_sided);
  const Sampler& s = r.scene->textures[0].sampler;
  EXPECT_EQ(s.wrap_s, Wrap::ClampToEdge);
  EXPECT_EQ(s.wrap_t, Wrap::MirroredRepeat);
  EXPECT_EQ(s.mag_filter, Filter::Nearest);
  EXPECT_EQ(s.min_filter, Filter::NearestMipmapNearest);
  EXPECT_FALSE(r.scene->images[0].is_fallback);
}

TEST(TextureTransform, MatrixIsTranslateRotateScale) {
  // Rotation by pi/2 with v pointing down: (1, 0) -> (0, -1), (0, 1) -> (1, 0).
  TextureTransform rot;
  rot.rotation = glm::half_pi<float>();
  const glm::mat3 m = texture_transform_matrix(rot);
  const glm::vec3 a = m * glm::vec3(1, 0, 1), c = m * glm::vec3(0, 1, 1);
  EXPECT_NEAR(a.x, 0, 1e-6f);
  EXPECT_NEAR(a.y, -1, 1e-6f);
  EXPECT_NEAR(c.x, 1, 1e-6f);
  EXPECT_NEAR(c.y, 0, 1e-6f);
  // General case against the closed form: uv' = offset + R(r) (scale * uv).
  TextureTransform t;
  t.offset = {0.5f, 0.25f};
  t.rotation = 0.3f;
  t.scale = {2, 3};
  const glm::vec2 uv(0.7f, 0.2f);
  const glm::vec2 s = t.scale * uv;
  const float cr = std::cos(t.rotation), sr = std::sin(t.rotation);
  const glm::vec2 expected = t.offset + glm::vec2(cr * s.x + sr * s.y, -sr * s.x + cr * s.y);
  const glm::vec3 got = texture_transform_matrix(t) * glm::vec3(uv, 1);
  EXPECT_NEAR(got.x, expected.x, 1e-6f);
  EXPECT_NEAR(got.y, expected.y, 1e-6f);
  EXPECT_EQ(got.z, 1.0f);
}

TEST(Loader, GlbAndExternalFilesGiveTheSameScene) {
  GltfBuilder b;
  const std::vector<std::uint8_t> png = png_rgba(2, 1, {255, 0, 0, 255, 0, 255, 0, 255});
  const int image = b.add("images", {{"uri", "tex%20dir/my%20image.png"}});
  const int tex = b.add("textures", {{"source", image}});
  const int mat = b.add("materials", {{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", tex}}}}}});
  b.scene({b.node(
      {{"mesh", b.mesh({{"POSITION", triangle(b)}}, b.indices({0, 1, 2}), 4, mat)}, {"translation", {0, 0, 2}}})});
  TempDir dir;
  dir.write("tex dir/my image.png", png);
  dir.write("geometry.bin", b.bin);
  const auto gltf_path = dir.write("scene.gltf", b.json_text("geometry.bin"));
  // The GLB embeds the image in a buffer view instead.
  GltfBuilder g = b;
  g.doc["images"][0] = {{"bufferView", g.view(png)}, {"mimeType", "image/png"}};
  const auto glb_path = dir.write("scene.glb", g.glb());
  for (const auto& path : {gltf_path, glb_path}) {
    const Loaded r = loaded_scene(path);
    ASSERT_TRUE(r) << error_text(r);
    EXPECT_TRUE(r.warnings.empty()) << warnings_text(r);
    EXPECT_EQ(r.scene->source, path.string());
    EXPECT_EQ(r.scene->stats.triangles, 1u);
    EXPECT_EQ(r.scene->bounds.max, glm::vec3(1, 1, 2));
    ASSERT_EQ(r.scene->images.size(), 1u);
    const SceneImage& img = r.scene->images[0];
    EXPECT_FALSE(img.is_fallback);
    ASSERT_EQ(img.width, 2);
    EXPECT_EQ(img.rgba8[0], 255);  // first pixel red: rows are not flipped
    EXPECT_EQ(img.rgba8[5], 255);  // second pixel green
  }
}

TEST(Loader, FileWithoutScenesDrawsEveryRootNode) {
  GltfBuilder b;
  const int mesh = b.mesh({{"POSITION", triangle(b)}});
  const int child = b.node({{"mesh", mesh}});
  b.node({{"mesh", mesh}, {"children", {child}}});
  b.node({{"mesh", mesh}});
  const Loaded r = load(b);
  ASSERT_TRUE(r) << error_text(r);
  EXPECT_EQ(r.scene->scene_index, -1);
  EXPECT_EQ(r.scene->draws.size(), 3u);
  EXPECT_NE(warnings_text(r).find("no scenes"), std::string::npos) << warnings_text(r);
}

TEST(Loader, SkippingImagesGivesFallbacksWithoutWarnings) {
  GltfBuilder b;
  const std::vector<std::uint8_t> png = png_rgba(1, 1, {1, 2, 3, 4});
  b.add("textures", {{"source", b.add("images", {{"bufferView", b.view(png)}, {"mimeType", "image/png"}})}});
  b.scene({b.node({{"mesh", b.mesh({{"POSITION", triangle(b)}})}})});
  SceneLoadOptions o;
  o.load_images = false;
  const Loaded r = load(b, o);
  ASSERT_TRUE(r) << error_text(r);
  EXPECT_TRUE(r.warnings.empty()) << warnings_text(r);
  ASSERT_EQ(r.scene->images.size(), 1u);
  EXPECT_TRUE(r.scene->images[0].is_fallback);
  const Loaded decoded = load(b);
  ASSERT_TRUE(decoded);
  EXPECT_EQ(decoded.scene->images[0].rgba8, (std::vector<std::uint8_t>{1, 2, 3, 4}));
}

TEST(Loader, DescribeSummarizesTheScene) {
  GltfBuilder b;
  b.scene({b.node({{"mesh", b.mesh({{"POSITION", triangle(b)}})}})});
  const Loaded r = load(b);
  ASSERT_TRUE(r);
  const std::string d = describe(*r.scene);
  EXPECT_NE(d.find("triangles 1 drawn"), std::string::npos) << d;
  EXPECT_NE(d.find("bounds: (0, 0, 0) .. (1, 1, 0)"), std::string::npos) << d;
}

}  // namespace
}  // namespace flythrough
