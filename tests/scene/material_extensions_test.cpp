// KHR_materials_* reading (src/scene/detail/convert_material_extensions.cpp): the spec's defaults,
// every texture slot, out-of-range values clamped with a warning, wrong types ignored with a
// warning, and bad texture indices as one-line errors; no "ignored extension" warning for them.
#include "gltf_builder.h"

#include "scene/load_scene.h"
#include "scene/material_extensions.h"

#include <gtest/gtest.h>

#include <cmath>

namespace flythrough {
namespace {

using namespace flythrough::test;

// One triangle with UVs drawn with each material in `materials`; a 1x1 texture as textures[0].
Loaded load_materials(const std::vector<json>& materials, const std::vector<std::string>& used) {
  GltfBuilder b;
  b.doc["extensionsUsed"] = used;
  const std::vector<std::uint8_t> png = png_rgba(1, 1, {255, 255, 255, 255});
  const int image = b.add("images", {{"uri", "data:image/png;base64," + base64(png.data(), png.size())}});
  b.add("textures", {{"source", image}});
  for (const json& m : materials) b.add("materials", m);
  const int pos = b.floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3");
  const int uv = b.floats({0, 0, 1, 0, 0, 1}, "VEC2");
  json prims = json::array();
  for (std::size_t m = 0; m < materials.size(); ++m) {
    prims.push_back({{"attributes", {{"POSITION", pos}, {"TEXCOORD_0", uv}}}, {"material", m}});
  }
  b.scene({b.node({{"mesh", b.add("meshes", {{"primitives", prims}})}})});
  return load(b);
}

json ext(const char* name, json value) { return {{"extensions", {{name, std::move(value)}}}}; }

TEST(MaterialExtensions, DefaultsOfEmptyExtensions) {
  const Loaded r = load_materials(
      {ext("KHR_materials_clearcoat", json::object()), ext("KHR_materials_specular", json::object()),
       ext("KHR_materials_sheen", json::object()), ext("KHR_materials_transmission", json::object()),
       ext("KHR_materials_volume", json::object()), ext("KHR_materials_ior", json::object()), json::object()},
      {"KHR_materials_clearcoat", "KHR_materials_specular", "KHR_materials_sheen", "KHR_materials_transmission",
       "KHR_materials_volume", "KHR_materials_ior"});
  ASSERT_TRUE(r) << error_text(r);
  EXPECT_TRUE(r.warnings.empty()) << warnings_text(r);  // no "not supported, ignored" line
  const auto& m = r.scene->materials;
  ASSERT_TRUE(m[0].clearcoat);
  EXPECT_EQ(m[0].clearcoat->factor, 0.0f);
  EXPECT_EQ(m[0].clearcoat->roughness, 0.0f);
  EXPECT_EQ(m[0].clearcoat->normal_scale, 1.0f);
  EXPECT_FALSE(m[0].clearcoat->texture.present());
  ASSERT_TRUE(m[1].specular);
  EXPECT_EQ(m[1].specular->factor, 1.0f);
  EXPECT_EQ(m[1].specular->color, glm::vec3(1.0f));
  ASSERT_TRUE(m[2].sheen);
  EXPECT_EQ(m[2].sheen->color, glm::vec3(0.0f));
  EXPECT_EQ(m[2].sheen->roughness, 0.0f);
  ASSERT_TRUE(m[3].transmission);
  EXPECT_EQ(m[3].transmission->factor, 0.0f);
  EXPECT_FALSE(transmits(m[3]));  // factor 0 and no texture: opaque
  ASSERT_TRUE(m[4].volume);
  EXPECT_EQ(m[4].volume->thickness, 0.0f);
  EXPECT_TRUE(std::isinf(m[4].volume->attenuation_distance));
  EXPECT_EQ(m[4].volume->attenuation_color, glm::vec3(1.0f));
  EXPECT_TRUE(m[5].has_ior);
  EXPECT_EQ(m[5].ior, 1.5f);
  EXPECT_FALSE(m[6].clearcoat || m[6].specular || m[6].sheen || m[6].transmission || m[6].volume || m[6].has_ior);
  EXPECT_EQ(m[6].ior, 1.5f);
}

TEST(MaterialExtensions, ValuesAndTextureSlots) {
  const json tex = {{"index", 0}};
  const json tex1 = {{"index", 0}, {"texCoord", 1}};
  json all = json::object();
  all["extensions"] = {{"KHR_materials_clearcoat",
                        {{"clearcoatFactor", 0.8},
                         {"clearcoatRoughnessFactor", 0.3},
                         {"clearcoatTexture", tex},
                         {"clearcoatRoughnessTexture", tex},
                         {"clearcoatNormalTexture", {{"index", 0}, {"scale", 0.5}}}}},
                       {"KHR_materials_specular",
                        {{"specularFactor", 0.25},
                         {"specularColorFactor", {2.0, 0.5, 0.25}},
                         {"specularTexture", tex},
                         {"specularColorTexture", tex}}},
                       {"KHR_materials_sheen",
                        {{"sheenColorFactor", {0.5, 0.25, 1.0}},
                         {"sheenRoughnessFactor", 0.6},
                         {"sheenColorTexture", tex},
                         {"sheenRoughnessTexture", tex}}},
                       {"KHR_materials_transmission", {{"transmissionFactor", 0.9}, {"transmissionTexture", tex}}},
                       {"KHR_materials_volume",
                        {{"thicknessFactor", 2.0},
                         {"thicknessTexture", tex},
                         {"attenuationDistance", 0.5},
                         {"attenuationColor", {0.2, 0.4, 0.6}}}},
                       {"KHR_materials_ior", {{"ior", 1.33}}}};
  const Loaded r = load_materials({all}, {});
  ASSERT_TRUE(r) << error_text(r);
  const Material& m = r.scene->materials[0];
  EXPECT_EQ(m.clearcoat->factor, 0.8f);
  EXPECT_EQ(m.clearcoat->roughness, 0.3f);
  EXPECT_EQ(m.clearcoat->texture.texture, 0);
  EXPECT_EQ(m.clearcoat->roughness_texture.texture, 0);
  EXPECT_EQ(m.clearcoat->normal_texture.texture, 0);
  EXPECT_EQ(m.clearcoat->normal_scale, 0.5f);
  EXPECT_EQ(m.specular->factor, 0.25f);
  EXPECT_EQ(m.specular->color, glm::vec3(2.0f, 0.5f, 0.25f));  // the spec leaves colors above 1 open
  EXPECT_TRUE(m.specular->texture.present() && m.specular->color_texture.present());
  EXPECT_EQ(m.sheen->color, glm::vec3(0.5f, 0.25f, 1.0f));
  EXPECT_EQ(m.sheen->roughness, 0.6f);
  EXPECT_TRUE(m.sheen->color_texture.present() && m.sheen->roughness_texture.present());
  EXPECT_EQ(m.transmission->factor, 0.9f);
  EXPECT_TRUE(m.transmission->texture.present());
  EXPECT_TRUE(transmits(m));
  EXPECT_EQ(m.volume->thickness, 2.0f);
  EXPECT_TRUE(m.volume->thickness_texture.present());
  EXPECT_EQ(m.volume->attenuation_distance, 0.5f);
  EXPECT_EQ(m.volume->attenuation_color, glm::vec3(0.2f, 0.4f, 0.6f));
  EXPECT_NEAR(m.ior, 1.33f, 1e-7f);
  // The clearcoat normal map asks for tangents (generated from TEXCOORD_0, the file has none).
  EXPECT_EQ(tangent_texcoord(m), 0);
  EXPECT_FALSE(r.scene->primitives[0].tangents.empty());
  // A slot's texCoord is kept.
  all["extensions"]["KHR_materials_sheen"]["sheenColorTexture"] = tex1;
  const Loaded r1 = load_materials({all}, {});
  ASSERT_TRUE(r1) << error_text(r1);
  EXPECT_EQ(r1.scene->materials[0].sheen->color_texture.texcoord, 1);
}

TEST(MaterialExtensions, OutOfRangeValuesAreClampedWithAWarning) {
  json m = json::object();
  m["extensions"] = {{"KHR_materials_clearcoat", {{"clearcoatFactor", 1.5}, {"clearcoatRoughnessFactor", -1}}},
                     {"KHR_materials_sheen", {{"sheenColorFactor", {2, -1, 0.5}}}},
                     {"KHR_materials_volume", {{"attenuationDistance", 0}, {"thicknessFactor", -2}}},
                     {"KHR_materials_ior", {{"ior", 0.5}}}};
  const Loaded r = load_materials({m}, {});
  ASSERT_TRUE(r) << error_text(r);
  const Material& out = r.scene->materials[0];
  EXPECT_EQ(out.clearcoat->factor, 1.0f);
  EXPECT_EQ(out.clearcoat->roughness, 0.0f);
  EXPECT_EQ(out.sheen->color, glm::vec3(1.0f, 0.0f, 0.5f));
  EXPECT_GT(out.volume->attenuation_distance, 0.0f);
  EXPECT_EQ(out.volume->thickness, 0.0f);
  EXPECT_EQ(out.ior, 1.0f);
  ASSERT_EQ(r.warnings.size(), 6u) << warnings_text(r);
  for (const Warning& w : r.warnings) {
    EXPECT_NE(w.message().find("clamped"), std::string::npos) << w.message();
    EXPECT_EQ(w.message().find('\n'), std::string::npos);
  }
  EXPECT_NE(warnings_text(r).find("materials[0].extensions.KHR_materials_clearcoat"), std::string::npos);
}

TEST(MaterialExtensions, IorZeroIsAMirrorNotAClamp) {
  const Loaded r = load_materials({ext("KHR_materials_ior", {{"ior", 0}})}, {});
  ASSERT_TRUE(r) << error_text(r);
  EXPECT_TRUE(r.warnings.empty()) << warnings_text(r);
  EXPECT_EQ(r.scene->materials[0].ior, 0.0f);
}

TEST(MaterialExtensions, WrongTypesAreIgnoredWithAWarning) {
  json m = json::object();
  m["extensions"] = {{"KHR_materials_clearcoat", {{"clearcoatFactor", "much"}, {"clearcoatTexture", 3}}},
                     {"KHR_materials_specular", {{"specularColorFactor", {1, 1}}}},
                     {"KHR_materials_sheen", 7}};
  const Loaded r = load_materials({m}, {});
  ASSERT_TRUE(r) << error_text(r);
  const Material& out = r.scene->materials[0];
  EXPECT_EQ(out.clearcoat->factor, 0.0f);
  EXPECT_FALSE(out.clearcoat->texture.present());
  EXPECT_EQ(out.specular->color, glm::vec3(1.0f));
  EXPECT_FALSE(out.sheen);
  // Three: tinygltf drops an extension whose value is not an object (sheen: 7) before we see it.
  EXPECT_EQ(r.warnings.size(), 3u) << warnings_text(r);
}

TEST(MaterialExtensions, AMissingTextureIsAnError) {
  const Loaded r = load_materials({ext("KHR_materials_clearcoat", {{"clearcoatNormalTexture", {{"index", 5}}}})}, {});
  ASSERT_FALSE(r);
  const std::string message = r.scene.error().message();
  EXPECT_NE(message.find("materials[0].extensions.KHR_materials_clearcoat.clearcoatNormalTexture"), std::string::npos)
      << message;
  EXPECT_NE(message.find("texture 5 does not exist"), std::string::npos) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos);
}

TEST(MaterialExtensions, UnimplementedExtensionsStillWarn) {
  json m = ext("KHR_materials_iridescence", {{"iridescenceFactor", 0.5}, {"iridescenceThicknessMaximum", 500}});
  m["extensions"]["KHR_materials_anisotropy"] = {{"anisotropyStrength", 2}, {"anisotropyRotation", 1.5}};
  const Loaded r =
      load_materials({m}, {"KHR_materials_iridescence", "KHR_materials_anisotropy", "KHR_materials_dispersion"});
  ASSERT_TRUE(r) << error_text(r);
  ASSERT_EQ(r.warnings.size(), 2u) << warnings_text(r);  // the clamp, and dispersion ignored
  EXPECT_NE(warnings_text(r).find("not supported, ignored: KHR_materials_dispersion\n"), std::string::npos)
      << warnings_text(r);
  const Material& out = r.scene->materials[0];
  EXPECT_EQ(out.iridescence->factor, 0.5f);
  EXPECT_EQ(out.iridescence->thickness_max, 500.0f);
  EXPECT_EQ(out.iridescence->ior, 1.3f);
  EXPECT_EQ(out.anisotropy->strength, 1.0f);  // clamped: the other warning
  EXPECT_EQ(out.anisotropy->rotation, 1.5f);
  EXPECT_FALSE(r.scene->primitives[0].tangents.empty());  // anisotropy needs the tangent frame
}

// Two materials, two variants: "red" maps material 1 onto the primitive, "blue" maps nothing.
Loaded load_variants(const std::string& variant) {
  GltfBuilder b;
  b.doc["extensionsUsed"] = {"KHR_materials_variants"};
  b.doc["extensions"]["KHR_materials_variants"]["variants"] = {{{"name", "red"}}, {{"name", "blue"}}};
  b.add("materials", {{"name", "default"}});
  b.add("materials", {{"name", "red paint"}});
  const int pos = b.floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3");
  json prim = {{"attributes", {{"POSITION", pos}}}, {"material", 0}};
  prim["extensions"]["KHR_materials_variants"]["mappings"] = {{{"material", 1}, {"variants", {0}}}};
  b.scene({b.node({{"mesh", b.add("meshes", {{"primitives", {prim}}})}})});
  SceneLoadOptions options;
  options.variant = variant;
  return load(b, options);
}

TEST(MaterialsVariants, TheNamedVariantsMappingReplacesTheMaterial) {
  const Loaded plain = load_variants("");
  ASSERT_TRUE(plain) << error_text(plain);
  EXPECT_TRUE(plain.warnings.empty()) << warnings_text(plain);
  EXPECT_EQ(plain.scene->variants, (std::vector<std::string>{"red", "blue"}));
  EXPECT_EQ(plain.scene->primitives[0].material, 0);
  const Loaded red = load_variants("red");
  ASSERT_TRUE(red) << error_text(red);
  EXPECT_EQ(red.scene->primitives[0].material, 1);
  const Loaded blue = load_variants("blue");  // no mapping for it: the primitive's own
  ASSERT_TRUE(blue) << error_text(blue);
  EXPECT_EQ(blue.scene->primitives[0].material, 0);
}

TEST(MaterialsVariants, AnUnknownNameIsAnErrorListingTheVariants) {
  const Loaded r = load_variants("green");
  ASSERT_FALSE(r);
  EXPECT_EQ(r.scene.error().where, "extensions.KHR_materials_variants");
  EXPECT_EQ(r.scene.error().what, "no variant \"green\"; the file's variants: \"red\", \"blue\"");
}

}  // namespace
}  // namespace flythrough
