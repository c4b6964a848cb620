#include "render/shadow_maps.h"

#include "render/embedded_shaders.h"
#include "render/pbr_program.h"
#include "render/pbr_shader_interface.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <array>
#include <string>
#include <utility>

namespace flythrough {

namespace {

bool casts(const ShadowOptions& options, const Light& light) {
  return light.type != Light::Type::Point || options.point_lights;
}

// Layers of a shadowed light: one map, or one per cube face (a point light that casts none keeps
// one unused layer, as before point shadows, so the other lights' layers do not move).
int light_layers(const ShadowOptions& options, const Light& light) {
  return light.type == Light::Type::Point && options.point_lights ? kPointFaces : 1;
}

int shadowed_lights(const ShadowOptions& options, const std::vector<Light>& lights) {
  return options.enabled ? std::min(static_cast<int>(lights.size()), pbr::kShadowMaxLights) : 0;
}

// One entry of the Shadows block (shaders/shadows.glsl's struct ShadowMap), std140.
struct ShadowStd140 {
  float eye_to_map[16];
  float params[4];
  float light_position[4];
  float light_direction[4];
};
static_assert(sizeof(ShadowStd140) == 112);

// Clip space [-1, 1] to texture coordinates and window depth [0, 1].
const glm::dmat4 kClipToMap =
    glm::translate(glm::dmat4(1.0), glm::dvec3(0.5)) * glm::scale(glm::dmat4(1.0), glm::dvec3(0.5));

Result<GlProgram> build_depth_program(GlContext& context, bool mask) {
  const std::string defines = pbr::pbr_interface_defines() + (mask ? "#define ALPHA_MASK\n" : "");
  const std::string vs = with_defines(shaders::kShadowDepthVert, defines);
  const std::string fs = with_defines(shaders::kShadowDepthFrag, defines);
  const ShaderStage stages[] = {{GL_VERTEX_SHADER, vs}, {GL_FRAGMENT_SHADER, fs}};
  return build_program(context, mask ? "shadow_depth[ALPHA_MASK]" : "shadow_depth", stages);
}

}  // namespace

int shadow_layer_count(const ShadowOptions& options, const std::vector<Light>& lights) {
  int layers = 0;
  bool any = false;
  for (int i = 0; i < shadowed_lights(options, lights); ++i) {
    const Light& light = lights[static_cast<std::size_t>(i)];
    layers += light_layers(options, light);
    any = any || casts(options, light);
  }
  return any ? layers : 0;
}

std::uint32_t shadow_feature(const ShadowOptions& options, const std::vector<Light>& lights, bool software_rasterizer) {
  if (shadow_layer_count(options, lights) == 0) return 0u;
  const int taps = options.filter_taps > 0 ? options.filter_taps : software_rasterizer ? 1 : 4;
  std::uint32_t bits = taps > 1 ? kShadows | kShadowSoft : kShadows;
  for (int i = 0; i < shadowed_lights(options, lights); ++i) {
    const Light& light = lights[static_cast<std::size_t>(i)];
    if (light.type == Light::Type::Point && casts(options, light)) bits |= kShadowPoint;
  }
  return bits;
}

Status ShadowMaps::build_programs(GlContext& context) {
  if (opaque_program_) return {};
  for (bool mask : {false, true}) {
    Result<GlProgram> built = build_depth_program(context, mask);
    if (!built) return fail(built.error());
    DepthProgram p;
    p.program = std::move(*built);
    const GlProgram& g = p.program;
    p.model_view_projection = g.uniform_location("u_model_view_projection");
    p.uv_transform = g.uniform_location("u_uv_transform");
    p.uv_set = g.uniform_location("u_uv_set");
    p.vertex_color = g.uniform_location("u_vertex_color");
    p.base_color_factor = g.uniform_location("u_base_color_factor");
    p.alpha_cutoff = g.uniform_location("u_alpha_cutoff");
    p.has_texture = g.uniform_location("u_has_texture");
    const GladGLContext& gl = context.gl();
    gl.UseProgram(g.id());
    const GLint texture = g.uniform_location("u_base_color_texture");
    if (texture >= 0) gl.Uniform1i(texture, 0);  // the base color slot's unit, as in the PBR programs
    gl.UseProgram(0);
    (mask ? mask_program_ : opaque_program_) = std::move(p);
  }
  return {};
}

Status ShadowMaps::ensure_objects(GlContext& context, int size, int layers) {
  if (maps_ && size_ == size && layers_ == layers) return {};
  const GladGLContext& gl = context.gl();
  drain_gl_errors(gl, 64);
  maps_ = GlTexture(context);
  if (!fbo_) fbo_ = GlFramebuffer(context);
  if (!block_) block_ = GlBuffer(context);
  gl.BindTexture(GL_TEXTURE_2D_ARRAY, maps_.id());
  gl.TexImage3D(GL_TEXTURE_2D_ARRAY, 0, GL_DEPTH_COMPONENT32F, size, size, layers, 0, GL_DEPTH_COMPONENT, GL_FLOAT,
                nullptr);
  gl.TexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAX_LEVEL, 0);
  gl.TexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  gl.TexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  // Outside the map nothing is known to cast: the border's depth 1 compares as lit.
  gl.TexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
  gl.TexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER);
  const GLfloat border[4] = {1.0f, 1.0f, 1.0f, 1.0f};
  gl.TexParameterfv(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_BORDER_COLOR, border);
  gl.TexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
  gl.TexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
  gl.BindTexture(GL_TEXTURE_2D_ARRAY, 0);
  const GLenum error = gl.GetError();
  if (error != GL_NO_ERROR) {
    maps_ = GlTexture();
    return fail("", "",
                "renderer: shadow maps " + std::to_string(size) + "x" + std::to_string(size) + "x" +
                    std::to_string(layers) + " failed: " + gl_error_name(error));
  }
  size_ = size;
  layers_ = layers;
  cached_.assign(static_cast<std::size_t>(layers), std::nullopt);
  return {};
}

void ShadowMaps::render_map(GlContext& context, const ShadowFrame& frame, int layer, const glm::dmat4& world_to_clip) {
  const GladGLContext& gl = context.gl();
  gl.FramebufferTextureLayer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, maps_.id(), 0, layer);
  gl.Clear(GL_DEPTH_BUFFER_BIT);
  const FrustumPlanes light_frustum = frustum_planes(world_to_clip);
  const DepthProgram* current = nullptr;
  for (const DrawItem& item : frame.casters) {
    if (box_outside_frustum(light_frustum, item.bounds)) continue;
    const GpuMaterial& m = frame.gpu.materials[static_cast<std::size_t>(item.material)];
    const GpuPrimitive& prim = frame.gpu.primitives[static_cast<std::size_t>(item.primitive)];
    const bool mask = m.alpha_mode == AlphaMode::Mask;
    const DepthProgram& program = mask ? *mask_program_ : *opaque_program_;
    if (&program != current) {
      gl.UseProgram(program.program.id());
      current = &program;
    }
    if (mask) {
      gl.Uniform4fv(program.base_color_factor, 1, &m.base_color_factor.x);
      gl.Uniform1f(program.alpha_cutoff, m.alpha_cutoff);
      gl.Uniform1i(program.has_texture, m.textures[0] != 0 ? 1 : 0);
      gl.Uniform1i(program.vertex_color, prim.has_colors ? 1 : 0);
      gl.UniformMatrix3fv(program.uv_transform, 1, GL_FALSE, &m.uv_transforms[0][0][0]);
      gl.Uniform1i(program.uv_set, m.uv_sets[0]);
      gl.BindTexture(GL_TEXTURE_2D, m.textures[0]);
      gl.BindSampler(0, m.samplers[0]);
    }
    const glm::mat4 mvp(world_to_clip * item.world);
    gl.UniformMatrix4fv(program.model_view_projection, 1, GL_FALSE, &mvp[0][0]);
    gl.BindVertexArray(prim.vao.id());
    gl.DrawElements(GL_TRIANGLES, prim.index_count, prim.index_type, nullptr);
    ++draw_calls_;
  }
}

void ShadowMaps::fit_layers(const ShadowFrame& frame, int size) {
  const std::array<glm::dvec3, 8> view_corners = frustum_corners(frame.frustum);
  projections_.assign(static_cast<std::size_t>(layers_), std::nullopt);
  first_layer_.clear();
  int layer = 0;
  for (int k = 0; k < shadowed_lights(frame.options, frame.lights); ++k) {
    const Light& light = frame.lights[static_cast<std::size_t>(k)];
    first_layer_.push_back(layer);
    const DoubleAabb& bounds = frame.gpu.world_bounds;
    if (light.type == Light::Type::Directional) {
      projections_[static_cast<std::size_t>(layer)] =
          fit_directional_shadow(bounds, light.direction, &view_corners, size);
    } else if (light.type == Light::Type::Spot) {
      projections_[static_cast<std::size_t>(layer)] =
          fit_spot_shadow(bounds, light.position, light.direction, light.outer_cone_angle, size);
    } else if (casts(frame.options, light)) {
      for (int face = 0; face < kPointFaces; ++face) {
        projections_[static_cast<std::size_t>(layer + face)] =
            fit_point_shadow(bounds, light.position, light.range, face, size);
      }
    }
    layer += light_layers(frame.options, light);
  }
}

void ShadowMaps::upload_block(GlContext& context, const ShadowFrame& frame) {
  std::array<ShadowStd140, pbr::kShadowMaxLights> block{};
  const glm::dmat4 eye_to_world = glm::inverse(frame.view);
  const ShadowOptions& o = frame.options;
  for (std::size_t k = 0; k < first_layer_.size(); ++k) {
    const int first = first_layer_[k];
    const std::optional<ShadowProjection>& p = projections_[static_cast<std::size_t>(first)];
    ShadowStd140& out = block[k];
    out.light_position[3] = static_cast<float>(first);  // the light's first layer (SHADOW_POINT programs)
    if (!p) {
      out.eye_to_map[15] = 1.0f;  // no map: every point maps to (0, 0, 0), which the border lights
      continue;
    }
    const Light& light = frame.lights[k];
    const bool point = light.type == Light::Type::Point;  // with a map: casting
    // A point light's coordinates: the world-axes offset from the light; the shader picks the face.
    const glm::mat4 m(point ? p->view * eye_to_world : kClipToMap * p->projection * p->view * eye_to_world);
    std::copy(&m[0][0], &m[0][0] + 16, out.eye_to_map);
    out.params[0] = static_cast<float>(p->texel_world);
    out.params[1] = point ? 2.0f : p->perspective ? 1.0f : 0.0f;
    out.params[2] = o.normal_offset_texels;
    out.params[3] = o.filter_radius_texels / static_cast<float>(size_);
    const glm::dvec3 eye = glm::dvec3(frame.view * glm::dvec4(glm::dvec3(light.position), 1.0));
    out.light_position[0] = static_cast<float>(eye.x);
    out.light_position[1] = static_cast<float>(eye.y);
    out.light_position[2] = static_cast<float>(eye.z);
    glm::dvec3 dir = glm::dmat3(frame.view) * glm::dvec3(light.direction);
    dir = glm::length(dir) > 0.0 ? glm::normalize(dir) : glm::dvec3(0.0, 0.0, -1.0);
    out.light_direction[0] = static_cast<float>(dir.x);
    out.light_direction[1] = static_cast<float>(dir.y);
    out.light_direction[2] = static_cast<float>(dir.z);
    if (point) {
      // Face 0 (+x): the depth terms in row z, the widening in row x (shadow_fit.h).
      out.light_direction[0] = static_cast<float>(p->projection[0][2]);
      out.light_direction[1] = static_cast<float>(p->projection[3][2]);
      out.light_direction[2] = static_cast<float>(p->projection[1][0]);
    }
  }
  const GladGLContext& gl = context.gl();
  gl.BindBuffer(GL_UNIFORM_BUFFER, block_.id());
  gl.BufferData(GL_UNIFORM_BUFFER, sizeof block, block.data(), GL_STREAM_DRAW);
  gl.BindBuffer(GL_UNIFORM_BUFFER, 0);
  gl.BindBufferBase(GL_UNIFORM_BUFFER, pbr::kShadowBlockBinding, block_.id());
}

Status ShadowMaps::prepare(GlContext& context, const ShadowFrame& frame) {
  draw_calls_ = 0;
  const int layers = shadow_layer_count(frame.options, frame.lights);
  if (layers == 0) return {};
  const int size = std::clamp(frame.options.map_size, 64, 8192);
  if (Status made = ensure_objects(context, size, layers); !made) return made;
  if (Status built = build_programs(context); !built) return built;
  fit_layers(frame, size);
  const glm::vec2 bias(frame.options.slope_bias, frame.options.constant_bias);
  const GladGLContext& gl = context.gl();
  bool pass_started = false;
  for (int k = 0; k < layers; ++k) {
    const std::optional<ShadowProjection>& p = projections_[static_cast<std::size_t>(k)];
    if (!p) continue;
    const glm::dmat4 world_to_clip = p->projection * p->view;
    std::optional<glm::dmat4>& cached = cached_[static_cast<std::size_t>(k)];
    if (cached && *cached == world_to_clip && cached_bias_ == bias) continue;
    if (!pass_started) {
      // Depth-only state: every triangle casts (no culling, so open and one-sided meshes do too).
      gl.BindFramebuffer(GL_FRAMEBUFFER, fbo_.id());
      gl.DrawBuffer(GL_NONE);
      gl.ReadBuffer(GL_NONE);
      gl.Viewport(0, 0, size, size);
      gl.Disable(GL_SCISSOR_TEST);
      gl.Disable(GL_BLEND);
      gl.Disable(GL_CULL_FACE);
      gl.Enable(GL_DEPTH_TEST);
      gl.DepthFunc(GL_LESS);
      gl.DepthMask(GL_TRUE);
      gl.ClearDepth(1.0);
      gl.Enable(GL_POLYGON_OFFSET_FILL);
      gl.PolygonOffset(frame.options.slope_bias, frame.options.constant_bias);
      gl.ActiveTexture(GL_TEXTURE0);
      gl.VertexAttrib4f(pbr::kTexcoord0Attribute, 0.0f, 0.0f, 0.0f, 1.0f);
      gl.VertexAttrib4f(pbr::kTexcoord1Attribute, 0.0f, 0.0f, 0.0f, 1.0f);
      pass_started = true;
    }
    render_map(context, frame, k, world_to_clip);
    cached = world_to_clip;
  }
  cached_bias_ = bias;
  if (pass_started) {
    gl.Disable(GL_POLYGON_OFFSET_FILL);
    gl.BindTexture(GL_TEXTURE_2D, 0);
    gl.BindSampler(0, 0);
    gl.BindVertexArray(0);
    gl.UseProgram(0);
  }
  upload_block(context, frame);
  gl.ActiveTexture(GL_TEXTURE0 + pbr::kShadowMapTextureUnit);
  gl.BindTexture(GL_TEXTURE_2D_ARRAY, maps_.id());
  gl.BindSampler(pbr::kShadowMapTextureUnit, 0);
  gl.ActiveTexture(GL_TEXTURE0);
  bound_ = true;
  return {};
}

void ShadowMaps::unbind(GlContext& context) {
  if (!bound_) return;
  const GladGLContext& gl = context.gl();
  gl.ActiveTexture(GL_TEXTURE0 + pbr::kShadowMapTextureUnit);
  gl.BindTexture(GL_TEXTURE_2D_ARRAY, 0);
  gl.ActiveTexture(GL_TEXTURE0);
  bound_ = false;
}

}  // namespace flythrough
