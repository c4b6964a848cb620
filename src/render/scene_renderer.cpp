#include "render/scene_renderer.h"

#include "render/scene_renderer_impl.h"
#include "scene/validate_scene.h"

#include <algorithm>
#include <map>
#include <tuple>
#include <utility>

namespace flythrough {

namespace {

std::string scene_label(const Scene& scene) {
  return "scene \"" + (scene.source.empty() ? std::string("(in memory)") : scene.source) + "\"";
}

}  // namespace

Status SceneRenderer::Impl::upload(const Scene& scene) {
  gpu = GpuScene::upload(*context, scene, warnings);
  Result<GpuDeform> deformers = GpuDeform::upload(*context, scene, gpu, warnings);
  if (!deformers) return fail(deformers.error());
  deform = std::move(*deformers);
  apply_sampler_anisotropy();
  // Lights first: the programs are compiled for their types.
  lights = scene.lights;
  if (static_cast<int>(lights.size()) > max_lights) {
    warnings.push_back(std::to_string(lights.size()) + " lights, only the first " + std::to_string(max_lights) +
                       " are drawn (RendererOptions::max_lights)");
    lights.resize(static_cast<std::size_t>(max_lights));
  }
  Result<EnvironmentLight> environment_light = EnvironmentLight::create(*context, options.environment);
  if (!environment_light) return fail(environment_light.error());
  environment = std::move(*environment_light);
  const std::vector<Light> lit_by = frame_light_list();
  for (const Light& l : lit_by) program_light_types.push_back(light_type_index(l.type));
  program_frame_features = frame_features(lit_by);
  if (Status built = build_programs(scene); !built) return built;
  deform.apply_pose(context->gl(), nullptr, opaque, blend, gpu.world_bounds);

  // Frame-level objects.
  empty_vao = GlVertexArray(*context);
  camera_ubo = GlBuffer(*context);
  lights_ubo = GlBuffer(*context);
  Result<GlProgram> built = build_unpremultiply_program(*context);
  if (!built) return fail(built.error());
  unpremultiply = std::move(*built);

  const GLenum error = context->gl().GetError();
  if (error != GL_NO_ERROR) {
    return fail("", "", "uploading to the GPU failed: " + gl_error_name(error));  // create() names the scene
  }
  return {};
}

// Compiles the variant of every draw (numbered in draw order) and sorts the draws for drawing.
Status SceneRenderer::Impl::build_programs(const Scene& scene) {
  std::map<std::uint32_t, int> program_index;
  for (DrawItem item : gpu.draws) {
    const Primitive& p = scene.primitives[item.primitive];
    const Material& m = scene.materials[item.material];
    PbrVariant variant = pbr_variant(m, p);
    variant.features |= item.deform_features;
    if (environment.active() && !m.unlit) variant.features |= kEnvironmentLight;
    if (variant.normal_map_dropped) {
      warnings.push_back("primitives[" + std::to_string(item.primitive) + "] \"" + p.name + "\": material \"" + m.name +
                         "\" has a normal map but the primitive has no tangents; drawn without it");
    }
    auto [it, inserted] = program_index.try_emplace(variant.features, static_cast<int>(programs.size()));
    if (inserted) {
      Result<PbrProgram> built =
          build_pbr_program(*context, variant.features | program_frame_features, program_light_types);
      if (!built) return fail(built.error());
      programs.push_back(std::move(*built));
    }
    item.program = it->second;
    material_extensions_used = material_extensions_used || (variant.features & kAnyMaterialExtension) != 0;
    (m.alpha_mode == AlphaMode::Blend             ? blend
     : gpu.materials[item.material].ext.transmits ? transmissive
                                                  : opaque)
        .push_back(item);
  }
  // State order (program, material, mesh): the per-frame near-to-far sort is stable, so draws at
  // equal distances (instances of one mesh in a row) keep it.
  std::stable_sort(opaque.begin(), opaque.end(), [&](const DrawItem& a, const DrawItem& b) {
    const bool mask_a = gpu.materials[a.material].alpha_mode == AlphaMode::Mask;
    const bool mask_b = gpu.materials[b.material].alpha_mode == AlphaMode::Mask;
    return std::tie(mask_a, a.program, a.material, a.primitive) < std::tie(mask_b, b.program, b.material, b.primitive);
  });
  return {};
}

void SceneRenderer::Impl::apply_sampler_anisotropy() {
  if (max_anisotropy_supported <= 1.0f) return;
  const float wanted = options.max_anisotropy > 0.0f ? options.max_anisotropy : software_rasterizer ? 1.0f : 8.0f;
  gpu.set_max_anisotropy(context->gl(), std::clamp(wanted, 1.0f, max_anisotropy_supported));
}

std::vector<Light> SceneRenderer::Impl::frame_light_list() const {
  // An environment replaces the default key light; its sun (when it has one) casts a shadow.
  std::vector<Light> lit_by =
      frame_lights(lights, default_lighting_beside(options.default_lighting, environment.active()));
  const auto& map = environment.environment();
  if (map && map->sun && options.environment_options.intensity > 0.0f)
    lit_by.insert(lit_by.begin(), environment_sun_light(*map->sun, options.environment_options));
  return lit_by;
}

std::uint32_t SceneRenderer::Impl::frame_features(const std::vector<Light>& frame) const {
  const std::uint32_t tone_map = options.tone_mapper == ToneMapper::Aces   ? kToneMapAces
                                 : options.tone_mapper == ToneMapper::Agx  ? kToneMapAgx
                                 : options.tone_mapper == ToneMapper::None ? kToneMapNone
                                                                           : 0u;
  return shadow_feature(options.shadows, frame, software_rasterizer) | tone_map;
}

Status SceneRenderer::Impl::ensure_programs(const std::vector<Light>& frame) {
  std::vector<int> types;
  for (const Light& l : frame) types.push_back(light_type_index(l.type));
  const std::uint32_t wanted = frame_features(frame);
  if (types == program_light_types && wanted == program_frame_features) return {};
  for (PbrProgram& program : programs) {
    Result<PbrProgram> built = build_pbr_program(*context, (program.features & ~kFrameFeatures) | wanted, types);
    if (!built) return fail("", "", built.error().message());
    program = std::move(*built);
  }
  program_light_types = std::move(types);
  program_frame_features = wanted;
  return {};
}

Status SceneRenderer::Impl::ensure_staging(int width, int height) {
  if (staging.fbo && staging.width == width && staging.height == height) return {};
  const GladGLContext& gl = context->gl();
  drain_gl_errors(gl, kRendererMaxErrorsDrained);
  StagingBuffer b;
  b.width = width;
  b.height = height;
  b.fbo = GlFramebuffer(*context);
  b.color = GlTexture(*context);
  gl.BindTexture(GL_TEXTURE_2D, b.color.id());
  gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  gl.BindTexture(GL_TEXTURE_2D, 0);
  gl.BindFramebuffer(GL_FRAMEBUFFER, b.fbo.id());
  gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, b.color.id(), 0);
  const GLenum status = gl.CheckFramebufferStatus(GL_FRAMEBUFFER);
  const GLenum error = gl.GetError();
  if (status != GL_FRAMEBUFFER_COMPLETE || error != GL_NO_ERROR) {
    return fail(
        "", "",
        "renderer: staging framebuffer " + std::to_string(width) + "x" + std::to_string(height) +
            " for transparent output failed: " +
            (error != GL_NO_ERROR ? gl_error_name(error) : "incomplete (status " + std::to_string(status) + ")"));
  }
  staging = std::move(b);
  return {};
}

// -------------------------------------------------------------------------------------------------

SceneRenderer::SceneRenderer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
SceneRenderer::SceneRenderer(SceneRenderer&&) noexcept = default;
SceneRenderer& SceneRenderer::operator=(SceneRenderer&&) noexcept = default;
SceneRenderer::~SceneRenderer() {
  // GL objects are deleted by their handles, each making the context current first.
}

Result<SceneRenderer> SceneRenderer::create(GlContext& context, const Scene& scene, const RendererOptions& options) {
  const std::string label = scene_label(scene);
  if (Status valid = validate_scene(scene); !valid) return fail("", "", label + ": " + valid.error().message());
  if (Status current = context.make_current(); !current)
    return fail("", "", "renderer: cannot make the GL context current: " + current.error().message());
  auto impl = std::make_unique<Impl>();
  impl->context = &context;
  impl->options = options;
  // 1..255: the Lights block holds 64 bytes per light plus a 64-byte header, and GL 3.3 guarantees
  // 16 KiB per block.
  impl->max_lights = std::clamp(options.max_lights, 1, 255);
  const GladGLContext& gl = context.gl();
  impl->clip_control = gl.ARB_clip_control != 0 && gl.ClipControl != nullptr;
  if (gl.ARB_texture_filter_anisotropic || gl.EXT_texture_filter_anisotropic) {
    GLfloat max_aniso = 1.0f;
    gl.GetFloatv(GL_MAX_TEXTURE_MAX_ANISOTROPY, &max_aniso);
    impl->max_anisotropy_supported = max_aniso;
  }
  const std::string renderer_name = context.renderer_string();
  impl->software_rasterizer =
      renderer_name.find("llvmpipe") != std::string::npos || renderer_name.find("softpipe") != std::string::npos;
  if (Status uploaded = impl->upload(scene); !uploaded) {
    return fail("", "", label + ": " + uploaded.error().message());
  }
  return SceneRenderer(std::move(impl));
}

Status SceneRenderer::draw(RenderTarget& target, const ViewCamera& camera) {
  Impl& r = *impl_;
  if (&target.context() != r.context)
    return fail("", "", "renderer: the render target belongs to another GL context than the renderer");
  if (Status current = r.context->make_current(); !current) return current;
  target.bind();
  const Status ok =
      r.render(target.framebuffer(), target.width(), target.height(), target.depth() == DepthFormat::Depth32F, camera);
  target.bind();
  return ok;
}

Status SceneRenderer::draw_to_bound_framebuffer(int width, int height, const ViewCamera& camera) {
  Impl& r = *impl_;
  if (width <= 0 || height <= 0) {
    return fail(
        "", "",
        "renderer: framebuffer size " + std::to_string(width) + "x" + std::to_string(height) + " is not positive");
  }
  if (Status current = r.context->make_current(); !current) return current;
  const GladGLContext& gl = r.context->gl();
  const GLuint destination = static_cast<GLuint>(gl_get_integer(gl, GL_DRAW_FRAMEBUFFER_BINDING));
  // The default framebuffer names its depth buffer GL_DEPTH, a framebuffer object GL_DEPTH_ATTACHMENT.
  const GLenum depth = destination == 0 ? GL_DEPTH : GL_DEPTH_ATTACHMENT;
  GLint object_type = GL_NONE, component_type = GL_NONE;
  gl.GetFramebufferAttachmentParameteriv(GL_DRAW_FRAMEBUFFER, depth, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE,
                                         &object_type);
  if (object_type == GL_NONE) {
    drain_gl_errors(gl, kRendererMaxErrorsDrained);
    return fail("", "", "renderer: the bound framebuffer has no depth buffer");
  }
  gl.GetFramebufferAttachmentParameteriv(GL_DRAW_FRAMEBUFFER, depth, GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE,
                                         &component_type);
  drain_gl_errors(gl, kRendererMaxErrorsDrained);
  return r.render(destination, width, height, component_type == GL_FLOAT, camera);
}

SceneRenderer::Stats SceneRenderer::last_stats() const { return impl_->stats; }
const RendererOptions& SceneRenderer::options() const { return impl_->options; }

void SceneRenderer::set_options(const RendererOptions& options) {
  const int max_lights = impl_->max_lights;  // compiled into the shaders at create()
  impl_->options = options;
  impl_->options.max_lights = max_lights;
  impl_->options.environment = impl_->environment.environment();  // uploaded at create()
  if (impl_->context->make_current()) impl_->apply_sampler_anisotropy();
}

void SceneRenderer::set_pose(const ScenePose& pose) {
  // Rigid draws and lights move now; skins and morphs take the pose at the next draw.
  impl_->draw_pose.apply(pose, impl_->gpu.primitive_bounds, impl_->opaque, impl_->blend, impl_->gpu.world_bounds,
                         impl_->lights);
  impl_->pose = pose;
  impl_->has_pose = true;
  impl_->pose_dirty = true;
  impl_->shadows.invalidate();  // casters may have moved: the cached maps are stale
}

const std::vector<std::string>& SceneRenderer::warnings() const { return impl_->warnings; }
bool SceneRenderer::reversed_z_available() const { return impl_->options.reversed_z && impl_->clip_control; }

}  // namespace flythrough
