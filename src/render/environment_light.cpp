#include "render/environment_light.h"

#include "render/embedded_shaders.h"
#include "render/pbr_program.h"
#include "render/pbr_shader_interface.h"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/mat3x3.hpp>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace flythrough {

namespace {

// The Environment block of shaders/environment.glsl, std140.
struct EnvironmentStd140 {
  float env_from_eye[16];
  float params[4];
};
static_assert(sizeof(EnvironmentStd140) == 80);

constexpr float kHalfMax = 65504.0f;  // the largest finite half float

void upload_chain(const GladGLContext& gl, const PrefilteredEnvironment& env) {
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 0);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, GLint(env.levels.size()) - 1);
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 4);
  std::vector<float> clamped;
  for (std::size_t k = 0; k < env.levels.size(); ++k) {
    const HdrImage& level = env.levels[k];
    // Half floats end at 65504: a brighter texel (a captured sun) would become inf, and the tone
    // mapper's inf / inf a black NaN pixel where a mirror reflects it or the background shows it.
    clamped.assign(level.rgb.begin(), level.rgb.end());
    for (float& c : clamped) c = std::min(c, kHalfMax);
    gl.TexImage2D(GL_TEXTURE_2D, GLint(k), GL_RGB16F, level.width, level.height, 0, GL_RGB, GL_FLOAT, clamped.data());
  }
  // u wraps round the horizon; v stops at the poles.
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
}

// RGB32F: no half-float clamp, and the shader reads what evaluate_irradiance does.
void upload_irradiance(const GladGLContext& gl, const HdrImage& map) {
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 4);
  gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGB32F, map.width, map.height, 0, GL_RGB, GL_FLOAT, map.rgb.data());
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
}

void upload_brdf_table(const GladGLContext& gl) {
  const std::vector<glm::vec2> table = specular_brdf_table(kBrdfTableSize, kBrdfTableSamples);
  gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RG16F, kBrdfTableSize, kBrdfTableSize, 0, GL_RG, GL_FLOAT, table.data());
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
}

Result<GlProgram> build_background_program(GlContext& context) {
  const std::string fs = expand_includes(shaders::kEnvironmentBackgroundFrag);
  const ShaderStage stages[] = {{GL_VERTEX_SHADER, shaders::kFullscreenVert}, {GL_FRAGMENT_SHADER, fs}};
  Result<GlProgram> built = build_program(context, "environment_background", stages);
  if (!built) return built;
  bind_environment_interface(context.gl(), *built);
  context.gl().UseProgram(0);
  return built;
}

}  // namespace

DefaultLighting default_lighting_beside(const DefaultLighting& lighting, bool environment) {
  DefaultLighting out = lighting;
  if (environment) out.enabled_when_scene_has_none = false;
  return out;
}

void bind_environment_interface(const GladGLContext& gl, const GlProgram& program) {
  const GLuint id = program.id();
  const GLuint index = gl.GetUniformBlockIndex(id, "Environment");
  if (index != GL_INVALID_INDEX) gl.UniformBlockBinding(id, index, pbr::kEnvironmentBlockBinding);
  gl.UseProgram(id);
  const GLint specular = program.uniform_location("u_environment_specular");
  if (specular >= 0) gl.Uniform1i(specular, GLint(pbr::kEnvironmentSpecularTextureUnit));
  const GLint brdf = program.uniform_location("u_environment_brdf");
  if (brdf >= 0) gl.Uniform1i(brdf, GLint(pbr::kEnvironmentBrdfTextureUnit));
  const GLint irradiance = program.uniform_location("u_environment_irradiance");
  if (irradiance >= 0) gl.Uniform1i(irradiance, GLint(pbr::kEnvironmentIrradianceTextureUnit));
}

Result<EnvironmentLight> EnvironmentLight::create(GlContext& context,
                                                  std::shared_ptr<const PrefilteredEnvironment> environment) {
  EnvironmentLight light;
  if (!environment) return light;
  if (environment->levels.empty()) return fail("", "", "environment \"" + environment->name + "\" has no levels");
  const GladGLContext& gl = context.gl();
  drain_gl_errors(gl, 64);
  light.specular_ = GlTexture(context);
  gl.BindTexture(GL_TEXTURE_2D, light.specular_.id());
  upload_chain(gl, *environment);
  light.brdf_ = GlTexture(context);
  gl.BindTexture(GL_TEXTURE_2D, light.brdf_.id());
  upload_brdf_table(gl);
  light.irradiance_ = GlTexture(context);
  gl.BindTexture(GL_TEXTURE_2D, light.irradiance_.id());
  upload_irradiance(gl, environment->irradiance);
  gl.BindTexture(GL_TEXTURE_2D, 0);
  light.block_ = GlBuffer(context);
  Result<GlProgram> background = build_background_program(context);
  if (!background) return fail(background.error());
  light.background_ = std::move(*background);
  light.viewport_ = light.background_.uniform_location("u_viewport");
  light.tan_half_fov_ = light.background_.uniform_location("u_tan_half_fov");
  light.lod_ = light.background_.uniform_location("u_lod");
  light.exposure_ = light.background_.uniform_location("u_exposure");
  light.tone_mapper_ = light.background_.uniform_location("u_tone_mapper");
  if (const GLenum error = gl.GetError(); error != GL_NO_ERROR) {
    return fail("", "",
                "environment \"" + environment->name + "\": uploading to the GPU failed: " + gl_error_name(error));
  }
  light.environment_ = std::move(environment);
  return light;
}

float EnvironmentLight::blurred_lod() const {
  return environment_ ? 0.5f * float(environment_->levels.size() - 1) : 0.0f;
}

bool EnvironmentLight::draws_background(const EnvironmentOptions& options, bool transparent) const {
  return active() && !transparent && options.background != EnvironmentBackground::Color;
}

float EnvironmentLight::background_lod(const EnvironmentOptions& options) const {
  return options.background == EnvironmentBackground::Blurred ? blurred_lod() : 0.0f;
}

void EnvironmentLight::begin_frame(const GladGLContext& gl, const glm::dmat4& view, const EnvironmentOptions& options) {
  if (!active()) return;
  EnvironmentStd140 block{};
  // Eye to world is the view's transposed rotation; the environment turned by +rotation is read at
  // the world direction turned by -rotation.
  const glm::mat3 eye_to_world = glm::transpose(glm::mat3(view));
  const glm::mat3 unturn(glm::rotate(glm::mat4(1.0f), glm::radians(-options.rotation_deg), glm::vec3(0, 1, 0)));
  const glm::mat4 env_from_eye(unturn * eye_to_world);
  std::copy(&env_from_eye[0][0], &env_from_eye[0][0] + 16, block.env_from_eye);
  block.params[0] = options.intensity;
  block.params[1] = float(environment_->levels.size() - 1);
  block.params[2] = blurred_lod();
  gl.BindBuffer(GL_UNIFORM_BUFFER, block_.id());
  gl.BufferData(GL_UNIFORM_BUFFER, sizeof block, &block, GL_STREAM_DRAW);
  gl.BindBuffer(GL_UNIFORM_BUFFER, 0);
  gl.BindBufferBase(GL_UNIFORM_BUFFER, pbr::kEnvironmentBlockBinding, block_.id());
  gl.ActiveTexture(GL_TEXTURE0 + pbr::kEnvironmentSpecularTextureUnit);
  gl.BindTexture(GL_TEXTURE_2D, specular_.id());
  gl.BindSampler(pbr::kEnvironmentSpecularTextureUnit, 0);
  gl.ActiveTexture(GL_TEXTURE0 + pbr::kEnvironmentBrdfTextureUnit);
  gl.BindTexture(GL_TEXTURE_2D, brdf_.id());
  gl.BindSampler(pbr::kEnvironmentBrdfTextureUnit, 0);
  gl.ActiveTexture(GL_TEXTURE0 + pbr::kEnvironmentIrradianceTextureUnit);
  gl.BindTexture(GL_TEXTURE_2D, irradiance_.id());
  gl.BindSampler(pbr::kEnvironmentIrradianceTextureUnit, 0);
  gl.ActiveTexture(GL_TEXTURE0);
}

void EnvironmentLight::draw_background(const GladGLContext& gl, const EnvironmentBackgroundPass& pass) {
  if (!active()) return;
  const double tan_y = std::tan(glm::radians(pass.fov_y_deg) / 2.0);
  const double aspect = double(pass.width) / double(pass.height);
  gl.UseProgram(background_.id());
  gl.Uniform2f(viewport_, float(pass.width), float(pass.height));
  gl.Uniform2f(tan_half_fov_, float(tan_y * aspect), float(tan_y));
  gl.Uniform1f(lod_, pass.lod);
  gl.Uniform1f(exposure_, pass.exposure);
  gl.Uniform1i(tone_mapper_, pass.tone_mapper);
  gl.Disable(GL_DEPTH_TEST);
  gl.DepthMask(GL_FALSE);
  gl.Disable(GL_CULL_FACE);
  gl.BindVertexArray(pass.empty_vao);
  gl.DrawArrays(GL_TRIANGLES, 0, 3);
  gl.BindVertexArray(0);
  gl.DepthMask(GL_TRUE);
  gl.Enable(GL_DEPTH_TEST);
  gl.UseProgram(0);
}

void EnvironmentLight::end_frame(const GladGLContext& gl) {
  if (!active()) return;
  for (GLuint unit : {pbr::kEnvironmentSpecularTextureUnit, pbr::kEnvironmentBrdfTextureUnit,
                      pbr::kEnvironmentIrradianceTextureUnit}) {
    gl.ActiveTexture(GL_TEXTURE0 + unit);
    gl.BindTexture(GL_TEXTURE_2D, 0);
  }
  gl.ActiveTexture(GL_TEXTURE0);
}

}  // namespace flythrough
