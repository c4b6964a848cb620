// The GL-free parts of the scene renderer: frustum culling (camera_view.h), the lights block
// (frame_lights.h), PBR variant selection and #defines (pbr_program.h), and the shader interface
// constants (pbr_shader_interface.h) against the shaders that use them. Label "render".
#include "render/camera_view.h"
#include "render/embedded_shaders.h"
#include "render/frame_lights.h"
#include "render/pbr_program.h"
#include "render/pbr_shader_interface.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <regex>
#include <string>

namespace flythrough {
namespace {

DoubleAabb box(glm::dvec3 min, glm::dvec3 max) {
  DoubleAabb b;
  b.add(min);
  b.add(max);
  return b;
}

// A 90-degree square frustum looking down -Z from the origin, near 1, far 100.
FrustumPlanes test_frustum() {
  const ViewCamera camera{.position = {0, 0, 0}, .forward = {0, 0, -1}, .fov_y_deg = 90};
  return frustum_planes(projection_matrix(90.0, 1.0, {1.0, 100.0}) * view_matrix(camera));
}

TEST(Frustum, KeepsBoxesInsideAndAcrossAndCullsBoxesOutside) {
  const FrustumPlanes f = test_frustum();
  EXPECT_FALSE(box_outside_frustum(f, box({-1, -1, -11}, {1, 1, -9})));    // in the middle
  EXPECT_FALSE(box_outside_frustum(f, box({-50, -1, -11}, {50, 1, -9})));  // across the side planes
  EXPECT_TRUE(box_outside_frustum(f, box({-1, -1, 1}, {1, 1, 3})));        // behind the camera
  EXPECT_TRUE(box_outside_frustum(f, box({-1, -1, -300}, {1, 1, -200})));  // beyond the far plane
  EXPECT_TRUE(box_outside_frustum(f, box({20, -1, -11}, {22, 1, -9})));    // right of x = -z
  EXPECT_TRUE(box_outside_frustum(f, box({-1, 20, -11}, {1, 22, -9})));    // above y = -z
}

TEST(Frustum, FarthestCornerDistanceIsTheLargestCornerDistance) {
  const DoubleAabb b = box({-1, -2, -3}, {4, 5, 6});
  // Farthest corner from (1, 1, 1) is (4, 5, 6): per axis max(2, 3), max(3, 4), max(4, 5).
  EXPECT_DOUBLE_EQ(farthest_corner_distance(b, {1, 1, 1}), std::sqrt(9.0 + 16.0 + 25.0));
  EXPECT_TRUE(DoubleAabb{}.empty());
  EXPECT_FALSE(b.empty());
}

TEST(FrameLights, SceneLightsWinElseTheDefaultKeyWhenEnabled) {
  Light spot;
  spot.type = Light::Type::Spot;
  EXPECT_EQ(frame_lights({spot}, {}).size(), 1u);
  EXPECT_EQ(frame_lights({spot}, {}).front().type, Light::Type::Spot);
  const std::vector<Light> key = frame_lights({}, {});
  ASSERT_EQ(key.size(), 1u);
  EXPECT_EQ(key[0].type, Light::Type::Directional);
  EXPECT_NEAR(glm::length(key[0].direction), 1.0f, 1e-6f) << "the key direction is normalized";
  DefaultLighting off;
  off.enabled_when_scene_has_none = false;
  EXPECT_TRUE(frame_lights({}, off).empty());
  EXPECT_EQ(light_type_index(Light::Type::Point), 0);
  EXPECT_EQ(light_type_index(Light::Type::Spot), 1);
  EXPECT_EQ(light_type_index(Light::Type::Directional), 2);
}

TEST(FrameLights, BlockHasAHeaderThenOneEntryPerLightInEyeSpace) {
  Light point;
  point.position = {0, 0, -5};
  point.color = {1, 0.5f, 0.25f};
  point.intensity = 2.0f;
  point.range = 10.0f;
  const glm::dmat4 view = glm::translate(glm::dmat4(1.0), glm::dvec3(0, 0, 2));  // the eye at z = -2
  std::vector<LightStd140> block;
  pack_light_block({point}, view, {.sky = {0.1f, 0.2f, 0.3f}, .ground = {0.4f, 0.5f, 0.6f}}, block);
  ASSERT_EQ(block.size(), 2u);
  EXPECT_FLOAT_EQ(block[0].position_range[1], 1.0f) << "world up in eye space";
  EXPECT_FLOAT_EQ(block[0].direction_type[2], 0.3f) << "sky";
  EXPECT_FLOAT_EQ(block[0].color[0], 0.4f) << "ground";
  int count = 0;
  std::memcpy(&count, block[0].spot, sizeof count);
  EXPECT_EQ(count, 1);
  EXPECT_FLOAT_EQ(block[1].position_range[2], -3.0f) << "eye-space position";
  EXPECT_FLOAT_EQ(block[1].position_range[3], 10.0f) << "range";
  EXPECT_FLOAT_EQ(block[1].direction_type[3], 0.0f) << "type: point";
  EXPECT_FLOAT_EQ(block[1].color[1], 1.0f) << "color * intensity";

  pack_light_block({}, view, {}, block);
  EXPECT_EQ(block.size(), 2u) << "one unused entry keeps the block's array non-empty";
}

TEST(PbrVariant, FeaturesFollowTheMaterialAndTheVertexData) {
  Material m;
  Primitive p;
  EXPECT_EQ(pbr_variant(m, p).features, 0u);
  m.base_color_texture.texture = 0;
  m.normal_texture.texture = 0;
  m.alpha_mode = AlphaMode::Mask;
  PbrVariant v = pbr_variant(m, p);
  EXPECT_EQ(v.features, kBaseColorTexture | kAlphaMask);
  EXPECT_TRUE(v.normal_map_dropped) << "no tangents: the normal map is left out";
  p.tangents = {{1, 0, 0, 1}};
  p.colors0 = {{1, 1, 1, 1}};
  v = pbr_variant(m, p);
  EXPECT_EQ(v.features, kBaseColorTexture | kNormalTexture | kVertexColor | kAlphaMask);
  EXPECT_FALSE(v.normal_map_dropped);
  m.unlit = true;
  EXPECT_EQ(pbr_variant(m, p).features, kUnlit | kBaseColorTexture | kVertexColor | kAlphaMask)
      << "unlit keeps only base color of the textures";
}

TEST(PbrVariant, DefinesAndNames) {
  const std::string defines = pbr_variant_defines(kBaseColorTexture | kAlphaBlend, {2, 0});
  EXPECT_EQ(defines.rfind(pbr::pbr_interface_defines(), 0), 0u) << "the interface comes first";
  EXPECT_NE(defines.find("#define LIGHT_COUNT 2\n#define LIGHT_TYPES 2, 0\n#define HAS_UV\n"
                         "#define HAS_BASE_COLOR_TEXTURE\n#define ALPHA_BLEND\n"),
            std::string::npos)
      << defines;
  EXPECT_EQ(pbr_variant_defines(0, {}).find("LIGHT_TYPES"), std::string::npos);
  EXPECT_EQ(pbr_variant_name(0), "pbr");
  EXPECT_EQ(pbr_variant_name(kBaseColorTexture | kUnlit), "pbr[HAS_BASE_COLOR_TEXTURE,UNLIT]");
  EXPECT_EQ(with_defines("#version 330 core\nvoid main() {}\n", "#define A\n"),
            "#version 330 core\n#define A\n#line 2\nvoid main() {}\n");
}

TEST(ExpandIncludes, ReplacesAnIncludeWithThePieceAndKeepsLineNumbers) {
  const std::string out = expand_includes("#version 330 core\n#include \"tone_map.glsl\"\nvoid main() {}\n");
  EXPECT_EQ(out.rfind("#version 330 core\n#line 1 ", 0), 0u) << out;
  EXPECT_NE(out.find("vec3 pbr_neutral(vec3 color)"), std::string::npos) << out;
  // The line after the #include is line 3 of source string 0, the including file.
  EXPECT_NE(out.find("#line 3 0\nvoid main() {}\n"), std::string::npos) << out;
  EXPECT_EQ(out.find("#include"), std::string::npos) << out;
}

TEST(ExpandIncludes, AnUnknownPieceBecomesAnErrorLineNamingIt) {
  EXPECT_EQ(expand_includes("  #  include \"missing.glsl\"\nx\n"),
            "#error unknown #include missing.glsl\n#line 2 0\nx\n");
  EXPECT_EQ(expand_includes("no includes\nhere"), "no includes\nhere");
}

TEST(ExpandIncludes, EveryStageShaderExpandsWithoutErrors) {
  for (const shaders::ShaderFile& file : shaders::kShaderFiles) {
    EXPECT_EQ(expand_includes(file.text).find("#error"), std::string::npos) << file.name;
  }
}

TEST(PbrShaderInterface, ShadersNameEveryLocationAndNoBareNumbers) {
  const std::string vert = shaders::kPbrVert;
  const std::string frag = expand_includes(shaders::kPbrFrag);
  EXPECT_FALSE(std::regex_search(vert, std::regex(R"(location\s*=\s*[0-9])")))
      << "attribute locations come from pbr_shader_interface.h";
  for (const char* name : {"ATTRIB_POSITION", "ATTRIB_NORMAL", "ATTRIB_TANGENT", "ATTRIB_TEXCOORD0", "ATTRIB_TEXCOORD1",
                           "ATTRIB_COLOR0"}) {
    EXPECT_NE(vert.find(std::string("location = ") + name), std::string::npos) << name;
    EXPECT_NE(pbr::pbr_interface_defines().find(std::string("#define ") + name + " "), std::string::npos) << name;
  }
  EXPECT_NE(frag.find("u_uv_transform[MATERIAL_SLOT_COUNT]"), std::string::npos);
  EXPECT_NE(pbr::pbr_interface_defines().find("#define MATERIAL_SLOT_COUNT 5\n"), std::string::npos);
}

}  // namespace
}  // namespace flythrough
