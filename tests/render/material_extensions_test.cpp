// Feature bits of the KHR_materials_* variants (src/render/material_extensions.h): core materials get
// none (so they keep their programs), each extension its own bit only when it can change the frame,
// and the bits become the shader's #defines.
#include "render/material_extensions.h"
#include "render/pbr_program.h"

#include <gtest/gtest.h>

namespace flythrough {
namespace {

Primitive plain_primitive() {
  Primitive p;
  p.positions = {glm::vec3(0), glm::vec3(1, 0, 0), glm::vec3(0, 1, 0)};
  p.normals.assign(3, glm::vec3(0, 0, 1));
  p.indices = {0, 1, 2};
  return p;
}

TEST(MaterialExtensionFeatures, CoreMaterialsGetNoBits) {
  const Primitive p = plain_primitive();
  Material m;
  EXPECT_EQ(material_extension_features(m, p), 0u);
  m.base_color_texture.texture = 0;
  EXPECT_EQ(pbr_variant(m, p).features & ~kAnyTexture, 0u);
  EXPECT_EQ(pbr_variant_defines(pbr_variant(m, p).features, {2}).find("MATERIAL_EXTENSIONS"), std::string::npos);
}

TEST(MaterialExtensionFeatures, EachExtensionOnlyWhenItCanShow) {
  const Primitive p = plain_primitive();
  Material m;
  m.clearcoat = Clearcoat{};        // factor 0: no coat
  m.sheen = Sheen{};                // black sheen: none
  m.transmission = Transmission{};  // factor 0, no texture: opaque
  m.volume = Volume{};
  EXPECT_EQ(material_extension_features(m, p), 0u);
  m.clearcoat->factor = 0.5f;
  m.sheen->color = glm::vec3(0.2f);
  m.transmission->factor = 1.0f;
  m.volume->thickness = 0.1f;
  EXPECT_EQ(material_extension_features(m, p), kClearcoat | kSheen | kTransmission | kVolume | kSpecularIor);
  m.clearcoat->texture.texture = 0;
  EXPECT_TRUE(material_extension_features(m, p) & kExtensionTextures);
  m.unlit = true;  // unlit draws base color only
  EXPECT_EQ(material_extension_features(m, p), 0u);
}

TEST(MaterialExtensionFeatures, IorAloneAndVolumeWithoutTransmission) {
  const Primitive p = plain_primitive();
  Material m;
  m.has_ior = true;
  EXPECT_EQ(material_extension_features(m, p), kSpecularIor);
  Material v;
  v.volume = Volume{};
  v.volume->thickness = 1.0f;
  EXPECT_EQ(material_extension_features(v, p), 0u);  // the spec: volume needs transmission
}

TEST(MaterialExtensionFeatures, BitsBecomeDefines) {
  const std::string defines = pbr_variant_defines(kClearcoat | kIridescence | kExtensionTextures, {});
  for (const char* name : {"MATERIAL_EXTENSIONS", "CLEARCOAT", "IRIDESCENCE", "HAS_UV"}) {
    EXPECT_NE(defines.find(std::string("#define ") + name + "\n"), std::string::npos) << name;
  }
  EXPECT_EQ(pbr_variant_name(kClearcoat | kSheen), "pbr[CLEARCOAT,SHEEN]");
}

}  // namespace
}  // namespace flythrough
