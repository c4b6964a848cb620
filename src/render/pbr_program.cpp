#include "render/pbr_program.h"

#include "render/embedded_shaders.h"
#include "render/environment_light.h"
#include "render/pbr_shader_interface.h"

#include <utility>

namespace flythrough {

namespace {

struct FeatureName {
  std::uint32_t bit;
  const char* define;
};
constexpr FeatureName kFeatureNames[] = {
    {kBaseColorTexture, "HAS_BASE_COLOR_TEXTURE"},
    {kMetallicRoughnessTexture, "HAS_METALLIC_ROUGHNESS_TEXTURE"},
    {kNormalTexture, "HAS_NORMAL_TEXTURE"},
    {kOcclusionTexture, "HAS_OCCLUSION_TEXTURE"},
    {kEmissiveTexture, "HAS_EMISSIVE_TEXTURE"},
    {kVertexColor, "HAS_VERTEX_COLOR"},
    {kAlphaMask, "ALPHA_MASK"},
    {kAlphaBlend, "ALPHA_BLEND"},
    {kUnlit, "UNLIT"},
    {kSkinned, "SKINNED"},
    {kMorphed, "MORPHED"},
    {kInstanced, "INSTANCED"},
    {kShadows, "SHADOWS"},
    {kShadowSoft, "SHADOW_SOFT"},
    {kShadowPoint, "SHADOW_POINT"},
    {kClearcoat, "CLEARCOAT"},
    {kSheen, "SHEEN"},
    {kSpecularIor, "SPECULAR_IOR"},
    {kTransmission, "TRANSMISSION"},
    {kVolume, "VOLUME"},
    {kIridescence, "IRIDESCENCE"},
    {kAnisotropy, "ANISOTROPY"},
    {kExtensionTangents, "HAS_TANGENTS"},
    {kToneMapAces, "TONE_MAP_ACES"},
    {kToneMapAgx, "TONE_MAP_AGX"},
    {kToneMapNone, "TONE_MAP_NONE"},
    {kEnvironmentLight, "ENVIRONMENT_LIGHT"},
};

// The sampler uniform of each material slot, in slot (= texture unit) order.
constexpr const char* kSlotSamplers[pbr::kMaterialSlotCount] = {"u_base_color_texture", "u_metallic_roughness_texture",
                                                                "u_normal_texture", "u_occlusion_texture",
                                                                "u_emissive_texture"};

void bind_block(const GladGLContext& gl, GLuint program, const char* block, GLuint binding) {
  const GLuint index = gl.GetUniformBlockIndex(program, block);
  if (index != GL_INVALID_INDEX) gl.UniformBlockBinding(program, index, binding);
}

void find_uniforms(PbrProgram& p) {
  const GlProgram& g = p.program;
  p.model_view = g.uniform_location("u_model_view");
  p.normal_matrix = g.uniform_location("u_normal_matrix");
  p.handedness = g.uniform_location("u_handedness");
  p.base_color_factor = g.uniform_location("u_base_color_factor");
  p.metallic_factor = g.uniform_location("u_metallic_factor");
  p.roughness_factor = g.uniform_location("u_roughness_factor");
  p.normal_scale = g.uniform_location("u_normal_scale");
  p.occlusion_strength = g.uniform_location("u_occlusion_strength");
  p.emissive = g.uniform_location("u_emissive");
  p.alpha_cutoff = g.uniform_location("u_alpha_cutoff");
  p.double_sided = g.uniform_location("u_double_sided");
  p.uv_transform = g.uniform_location("u_uv_transform[0]");
  p.uv_set = g.uniform_location("u_uv_set[0]");
  p.exposure = g.uniform_location("u_exposure");
  p.linear_output = g.uniform_location("u_linear_output");
  p.joint_base = g.uniform_location("u_joint_base");
  p.morph_count = g.uniform_location("u_morph_count");
  p.morph_weight_base = g.uniform_location("u_morph_weight_base");
  p.morph_vertex_count = g.uniform_location("u_morph_vertex_count");
  p.morph_slots = g.uniform_location("u_morph_slots");
}

}  // namespace

PbrVariant pbr_variant(const Material& m, const Primitive& p) {
  PbrVariant v;
  if (m.unlit) {
    v.features |= kUnlit;
    if (m.base_color_texture.present()) v.features |= kBaseColorTexture;
  } else {
    if (m.base_color_texture.present()) v.features |= kBaseColorTexture;
    if (m.metallic_roughness_texture.present()) v.features |= kMetallicRoughnessTexture;
    if (m.occlusion_texture.present()) v.features |= kOcclusionTexture;
    if (m.emissive_texture.present()) v.features |= kEmissiveTexture;
    if (m.normal_texture.present()) {
      if (!p.tangents.empty()) {
        v.features |= kNormalTexture;
      } else {
        v.normal_map_dropped = true;
      }
    }
  }
  v.features |= material_extension_features(m, p);
  if (!p.colors0.empty()) v.features |= kVertexColor;
  if (m.alpha_mode == AlphaMode::Mask) v.features |= kAlphaMask;
  if (m.alpha_mode == AlphaMode::Blend) v.features |= kAlphaBlend;
  return v;
}

std::string pbr_variant_defines(std::uint32_t features, const std::vector<int>& light_types) {
  std::string defines = pbr::pbr_interface_defines();
  defines += "#define LIGHT_COUNT " + std::to_string(light_types.size()) + "\n";
  if (!light_types.empty()) {
    defines += "#define LIGHT_TYPES ";
    for (std::size_t i = 0; i < light_types.size(); ++i) defines += (i ? ", " : "") + std::to_string(light_types[i]);
    defines += "\n";
  }
  if (features & (kAnyTexture | kExtensionTextures)) defines += "#define HAS_UV\n";
  if (features & kAnyMaterialExtension) defines += "#define MATERIAL_EXTENSIONS\n";
  for (const FeatureName& f : kFeatureNames) {
    if (features & f.bit) defines += std::string("#define ") + f.define + "\n";
  }
  return defines;
}

std::string pbr_variant_name(std::uint32_t features) {
  std::string name = "pbr";
  for (const FeatureName& f : kFeatureNames) {
    if (features & f.bit) name += std::string(name.size() == 3 ? "[" : ",") + f.define;
  }
  if (name.size() > 3) name += "]";
  return name;
}

std::string with_defines(std::string_view source, const std::string& defines) {
  const std::size_t eol = source.find('\n');
  const std::size_t split = eol == std::string_view::npos ? source.size() : eol + 1;
  std::string out(source.substr(0, split));
  if (eol == std::string_view::npos) out += '\n';
  out += defines;
  out += "#line 2\n";
  out += source.substr(split);
  return out;
}

namespace {

// The embedded file named `name`, with its source-string number for #line; nullptr when unknown.
const shaders::ShaderFile* find_shader_file(std::string_view name, int* number) {
  int index = 0;
  for (const shaders::ShaderFile& file : shaders::kShaderFiles) {
    ++index;
    if (name == file.name) {
      *number = index;
      return &file;
    }
  }
  return nullptr;
}

// NAME when `line` is `#include "NAME"` (spaces allowed after '#' and before the quote), else empty.
std::string_view include_name(std::string_view line) {
  std::size_t i = line.find_first_not_of(" \t");
  if (i == std::string_view::npos || line[i] != '#') return {};
  i = line.find_first_not_of(" \t", i + 1);
  if (i == std::string_view::npos || line.substr(i, 7) != "include") return {};
  const std::size_t open = line.find('"', i + 7);
  const std::size_t close = open == std::string_view::npos ? open : line.find('"', open + 1);
  if (close == std::string_view::npos) return {};
  return line.substr(open + 1, close - open - 1);
}

std::string piece_text(std::string_view name, bool nested) {
  int number = 0;
  const shaders::ShaderFile* file = nested ? nullptr : find_shader_file(name, &number);
  if (!file) {
    return std::string("#error ") + (nested ? "nested #include of " : "unknown #include ") + std::string(name) + "\n";
  }
  std::string text = "#line 1 " + std::to_string(number) + "\n";
  for (std::string_view rest = file->text; !rest.empty();) {
    const std::size_t eol = rest.find('\n');
    const std::string_view line = rest.substr(0, eol);
    const std::string_view nested_name = include_name(line);
    text += nested_name.empty() ? std::string(line) + "\n" : piece_text(nested_name, true);
    rest = eol == std::string_view::npos ? std::string_view{} : rest.substr(eol + 1);
  }
  return text;
}

}  // namespace

std::string expand_includes(std::string_view source) {
  std::string out;
  int line_number = 0;
  for (std::string_view rest = source; !rest.empty();) {
    const std::size_t eol = rest.find('\n');
    const std::string_view line = rest.substr(0, eol);
    ++line_number;
    const std::string_view name = include_name(line);
    if (name.empty()) {
      out += line;
      if (eol != std::string_view::npos) out += '\n';
    } else {
      out += piece_text(name, false);
      out += "#line " + std::to_string(line_number + 1) + " 0\n";
    }
    rest = eol == std::string_view::npos ? std::string_view{} : rest.substr(eol + 1);
  }
  return out;
}

Result<PbrProgram> build_pbr_program(GlContext& context, std::uint32_t features, const std::vector<int>& light_types,
                                     std::string_view fragment) {
  const std::string defines = pbr_variant_defines(features, light_types);
  const std::string vs = with_defines(expand_includes(shaders::kPbrVert), defines);
  const std::string fs = with_defines(expand_includes(fragment.empty() ? shaders::kPbrFrag : fragment), defines);
  const ShaderStage stages[] = {{GL_VERTEX_SHADER, vs}, {GL_FRAGMENT_SHADER, fs}};
  Result<GlProgram> built = build_program(context, pbr_variant_name(features), stages);
  if (!built) return fail(built.error());

  const GladGLContext& gl = context.gl();
  PbrProgram p;
  p.features = features;
  p.program = std::move(*built);
  const GLuint id = p.program.id();
  // Attribute locations are fixed in the shader (layout qualifiers); blocks get fixed bindings.
  bind_block(gl, id, "Camera", pbr::kCameraBlockBinding);
  bind_block(gl, id, "Lights", pbr::kLightsBlockBinding);
  bind_block(gl, id, "Shadows", pbr::kShadowBlockBinding);
  bind_block(gl, id, "Shadows", pbr::kShadowBlockBinding);
  find_uniforms(p);
  gl.UseProgram(id);
  for (int unit = 0; unit < pbr::kMaterialSlotCount; ++unit) {
    const GLint loc = p.program.uniform_location(kSlotSamplers[unit]);
    if (loc >= 0) gl.Uniform1i(loc, unit);
  }
  if (const GLint loc = p.program.uniform_location("u_deform_data"); loc >= 0) {
    gl.Uniform1i(loc, static_cast<GLint>(pbr::kDeformDataTextureUnit));
  }
  if (const GLint loc = p.program.uniform_location("u_morph_deltas"); loc >= 0) {
    gl.Uniform1i(loc, static_cast<GLint>(pbr::kDeformMorphTextureUnit));
  }
  if (const GLint loc = p.program.uniform_location("u_shadow_maps"); loc >= 0)
    gl.Uniform1i(loc, static_cast<GLint>(pbr::kShadowMapTextureUnit));
  if (features & kAnyMaterialExtension) p.mx = find_material_extension_uniforms(gl, p.program);
  bind_environment_interface(gl, p.program);
  gl.UseProgram(0);
  return p;
}

Result<GlProgram> build_unpremultiply_program(GlContext& context) {
  const ShaderStage stages[] = {{GL_VERTEX_SHADER, shaders::kFullscreenVert},
                                {GL_FRAGMENT_SHADER, shaders::kUnpremultiplyFrag}};
  Result<GlProgram> built = build_program(context, "unpremultiply", stages);
  if (!built) return built;
  const GladGLContext& gl = context.gl();
  gl.UseProgram(built->id());
  gl.Uniform1i(built->uniform_location("u_frame"), static_cast<GLint>(pbr::kStagingTextureUnit));
  gl.UseProgram(0);
  return built;
}

}  // namespace flythrough
