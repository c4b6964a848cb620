#include "render/pass_outputs.h"

#include "render/embedded_shaders.h"
#include "render/scene_renderer.h"
#include "render/scene_renderer_impl.h"
#include "render/tone_map.h"

#include <glm/mat3x3.hpp>

#include <algorithm>
#include <cstring>

namespace flythrough {

glm::vec3 linear_background(glm::vec3 srgb) { return {srgb_decode(srgb.x), srgb_decode(srgb.y), srgb_decode(srgb.z)}; }

namespace {

GlRenderbuffer storage(GlContext& context, GLenum format, int samples, int width, int height) {
  const GladGLContext& gl = context.gl();
  GlRenderbuffer rb(context);
  gl.BindRenderbuffer(GL_RENDERBUFFER, rb.id());
  if (samples > 1) gl.RenderbufferStorageMultisample(GL_RENDERBUFFER, samples, format, width, height);
  else gl.RenderbufferStorage(GL_RENDERBUFFER, format, width, height);
  return rb;
}

Status complete(const GladGLContext& gl, GLuint fbo, const char* which, const PassTargetDesc& desc) {
  gl.BindFramebuffer(GL_FRAMEBUFFER, fbo);
  const GLenum status = gl.CheckFramebufferStatus(GL_FRAMEBUFFER);
  const GLenum error = gl.GetError();
  if (status == GL_FRAMEBUFFER_COMPLETE && error == GL_NO_ERROR) return {};
  return fail("", "",
              std::string("pass target: ") + which + " framebuffer " + std::to_string(desc.width) + "x" +
                  std::to_string(desc.height) + " failed: " +
                  (error != GL_NO_ERROR ? gl_error_name(error) : "incomplete (status " + std::to_string(status) + ")"));
}

// glReadPixels of one attachment into `image` (`channels` of GL_RGBA or GL_RED), rows flipped to top first.
void read_attachment(const GladGLContext& gl, GLuint fbo, GLenum attachment, int channels, FloatImage& image, int width,
                     int height) {
  image = make_float_image(width, height, channels);
  gl.BindFramebuffer(GL_READ_FRAMEBUFFER, fbo);
  gl.ReadBuffer(attachment);
  gl.PixelStorei(GL_PACK_ALIGNMENT, 4);
  std::vector<float> rows(image.pixels.size());
  gl.ReadPixels(0, 0, width, height, channels == 4 ? GL_RGBA : GL_RED, GL_FLOAT, rows.data());
  const std::size_t stride = std::size_t(width) * std::size_t(channels);
  for (int y = 0; y < height; ++y)
    std::memcpy(image.pixels.data() + std::size_t(y) * stride, rows.data() + std::size_t(height - 1 - y) * stride,
                stride * sizeof(float));
}

}  // namespace

Status PassTarget::create_color() {
  GlContext& context = *context_;
  const GladGLContext& gl = context.gl();
  const int w = desc_.width, h = desc_.height;
  const int samples = std::max(desc_.samples, 1);
  color_rb_ = storage(context, GL_RGBA16F, samples, w, h);
  if (samples > 1) {
    GLint actual = 0;
    gl.GetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_SAMPLES, &actual);
    samples_ = std::max(actual, 1);
  }
  color_depth_rb_ = storage(context, GL_DEPTH_COMPONENT24, samples, w, h);
  color_fbo_ = GlFramebuffer(context);
  gl.BindFramebuffer(GL_FRAMEBUFFER, color_fbo_.id());
  gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_rb_.id());
  gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, color_depth_rb_.id());
  if (Status ok = complete(gl, color_fbo_.id(), "linear color", desc_); !ok) return ok;
  if (samples <= 1) return {};
  resolved_rb_ = storage(context, GL_RGBA16F, 1, w, h);
  resolved_fbo_ = GlFramebuffer(context);
  gl.BindFramebuffer(GL_FRAMEBUFFER, resolved_fbo_.id());
  gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, resolved_rb_.id());
  return complete(gl, resolved_fbo_.id(), "linear color resolve", desc_);
}

Status PassTarget::create_geometry() {
  GlContext& context = *context_;
  const GladGLContext& gl = context.gl();
  normal_depth_rb_ = storage(context, GL_RGBA32F, 1, desc_.width, desc_.height);
  object_rb_ = storage(context, GL_R32F, 1, desc_.width, desc_.height);
  geometry_depth_rb_ = storage(context, GL_DEPTH_COMPONENT24, 1, desc_.width, desc_.height);
  geometry_fbo_ = GlFramebuffer(context);
  gl.BindFramebuffer(GL_FRAMEBUFFER, geometry_fbo_.id());
  gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, normal_depth_rb_.id());
  gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_RENDERBUFFER, object_rb_.id());
  gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, geometry_depth_rb_.id());
  const GLenum buffers[] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
  gl.DrawBuffers(2, buffers);
  return complete(gl, geometry_fbo_.id(), "geometry passes", desc_);
}

Result<PassTarget> PassTarget::create(GlContext& context, const PassTargetDesc& desc) {
  if (desc.width <= 0 || desc.height <= 0)
    return fail(
        "", "",
        "pass target: size " + std::to_string(desc.width) + "x" + std::to_string(desc.height) + " is not positive");
  if (Status current = context.make_current(); !current) return fail(current.error());
  PassTarget t;
  t.context_ = &context;
  t.desc_ = desc;
  drain_gl_errors(context.gl(), kRendererMaxErrorsDrained);
  Status made = desc.linear_color ? t.create_color() : Status();
  if (made && desc.geometry) made = t.create_geometry();
  context.gl().BindRenderbuffer(GL_RENDERBUFFER, 0);
  context.gl().BindFramebuffer(GL_FRAMEBUFFER, 0);
  if (!made) return fail(made.error());
  return t;
}

Status PassTarget::draw(SceneRenderer& renderer, const ViewCamera& camera) {
  if (Status current = context_->make_current(); !current) return current;
  const GladGLContext& gl = context_->gl();
  if (desc_.linear_color) {
    if (!renderer.options().linear_output)
      return fail("", "", "pass target: the renderer was not made with linear_output for the linear color");
    gl.BindFramebuffer(GL_FRAMEBUFFER, color_fbo_.id());
    if (Status drawn = renderer.draw_to_bound_framebuffer(desc_.width, desc_.height, camera); !drawn) return drawn;
    if (samples_ > 1) {
      gl.BindFramebuffer(GL_READ_FRAMEBUFFER, color_fbo_.id());
      gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, resolved_fbo_.id());
      gl.BlitFramebuffer(0, 0, desc_.width, desc_.height, 0, 0, desc_.width, desc_.height, GL_COLOR_BUFFER_BIT,
                         GL_NEAREST);
    }
  }
  if (desc_.geometry) {
    gl.BindFramebuffer(GL_FRAMEBUFFER, geometry_fbo_.id());
    if (Status drawn = renderer.draw_passes_to_bound_framebuffer(desc_.width, desc_.height, camera); !drawn)
      return drawn;
  }
  gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
  return {};
}

Status PassTarget::draw_node_alone(SceneRenderer& renderer, const ViewCamera& camera, int node, FloatImage& object) {
  if (!desc_.geometry) return fail("", "", "pass target: drawing a node alone needs the geometry passes");
  if (Status current = context_->make_current(); !current) return current;
  const GladGLContext& gl = context_->gl();
  gl.BindFramebuffer(GL_FRAMEBUFFER, geometry_fbo_.id());
  renderer.set_pass_node(node);
  const Status drawn = renderer.draw_passes_to_bound_framebuffer(desc_.width, desc_.height, camera);
  renderer.set_pass_node(-1);
  if (!drawn) return drawn;
  drain_gl_errors(gl, kRendererMaxErrorsDrained);
  read_attachment(gl, geometry_fbo_.id(), GL_COLOR_ATTACHMENT1, 1, object, desc_.width, desc_.height);
  gl.ReadBuffer(GL_COLOR_ATTACHMENT0);
  gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
  if (const GLenum error = gl.GetError(); error != GL_NO_ERROR)
    return fail("", "", "pass target: reading a node drawn alone failed: " + gl_error_name(error));
  return {};
}

Status PassTarget::read(PassFrame& frame) {
  if (Status current = context_->make_current(); !current) return current;
  const GladGLContext& gl = context_->gl();
  drain_gl_errors(gl, kRendererMaxErrorsDrained);
  const int w = desc_.width, h = desc_.height;
  if (desc_.linear_color)
    read_attachment(gl, samples_ > 1 ? resolved_fbo_.id() : color_fbo_.id(), GL_COLOR_ATTACHMENT0, 4, frame.color, w,
                    h);
  if (desc_.geometry) {
    read_attachment(gl, geometry_fbo_.id(), GL_COLOR_ATTACHMENT0, 4, frame.normal_depth, w, h);
    read_attachment(gl, geometry_fbo_.id(), GL_COLOR_ATTACHMENT1, 1, frame.object, w, h);
  }
  gl.ReadBuffer(GL_COLOR_ATTACHMENT0);
  gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
  if (const GLenum error = gl.GetError(); error != GL_NO_ERROR)
    return fail("", "", "pass target: reading the passes failed: " + gl_error_name(error));
  return {};
}

// --- The renderer's side: the single-sample geometry draw -------------------------------------

Status SceneRenderer::draw_passes_to_bound_framebuffer(int width, int height, const ViewCamera& camera) {
  Impl& r = *impl_;
  if (width <= 0 || height <= 0) return fail("", "", "renderer: pass size is not positive");
  if (Status current = r.context->make_current(); !current) return current;
  const GLuint destination = static_cast<GLuint>(gl_get_integer(r.context->gl(), GL_DRAW_FRAMEBUFFER_BINDING));
  return r.render_passes(destination, width, height, camera);
}

void SceneRenderer::set_pass_node(int node) { impl_->pass_node = node; }

void SceneRenderer::Impl::draw_pass_items(const FrameCamera& frame) {
  const GladGLContext& gl = context->gl();
  const glm::mat3 eye_to_world(glm::transpose(glm::dmat3(frame.view)));
  DrawState state;
  for (const std::vector<DrawItem>* list : {&opaque, &blend}) {
    for (const DrawItem& item : *list) {
      if (box_outside_frustum(frame.frustum, item.bounds) || (pass_node >= 0 && item.node != pass_node)) continue;
      const PassProgram& pass = pass_programs[item.program];
      const PbrProgram& program = pass.pbr;
      if (item.program != state.program) {
        gl.UseProgram(program.program.id());
        gl.UniformMatrix3fv(pass.eye_to_world, 1, GL_FALSE, &eye_to_world[0][0]);
        state = DrawState{};
        state.program = item.program;
      }
      if (item.material != state.material) {
        state.material = item.material;
        bind_material(program, gpu.materials[item.material], state);
      }
      gl.FrontFace(item.flips_winding ? GL_CW : GL_CCW);
      const glm::mat4 model_view(frame.view * item.world);
      const glm::mat3 normal_matrix(glm::dmat3(frame.view) * item.normal_world);
      gl.UniformMatrix4fv(program.model_view, 1, GL_FALSE, &model_view[0][0]);
      gl.UniformMatrix3fv(program.normal_matrix, 1, GL_FALSE, &normal_matrix[0][0]);
      gl.Uniform1f(program.handedness, item.flips_winding ? -1.0f : 1.0f);
      gl.Uniform1f(pass.object_id, float(std::clamp(item.node + 1, 0, 65535)));
      const GpuPrimitive& prim = gpu.primitives[item.primitive];
      gl.BindVertexArray(prim.vao.id());
      gl.DrawElements(GL_TRIANGLES, prim.index_count, prim.index_type, nullptr);
    }
  }
}

Status SceneRenderer::Impl::render_passes(GLuint destination, int width, int height, const ViewCamera& camera) {
  const GladGLContext& gl = context->gl();
  for (std::size_t i = pass_programs.size(); i < programs.size(); ++i) {
    // Geometry only: no lights, so neither shadow lookups nor the environment, nor tone mapping.
    const std::uint32_t features = programs[i].features & ~(kFrameFeatures | kEnvironmentLight);
    Result<PbrProgram> built = build_pbr_program(*context, features, {}, shaders::kPassesFrag);
    if (!built) return fail(built.error());
    const GLint eye_to_world = built->program.uniform_location("u_passes_eye_to_world");
    const GLint object_id = built->program.uniform_location("u_passes_object_id");
    pass_programs.push_back({std::move(*built), eye_to_world, object_id});
  }
  // Depth24 like the color frame's target: the same projection, so the same geometry per pixel.
  const FrameCamera frame = frame_camera(camera, width, height, false);
  gl.BindBuffer(GL_UNIFORM_BUFFER, camera_ubo.id());
  gl.BufferData(GL_UNIFORM_BUFFER, sizeof(glm::mat4), &frame.projection[0][0], GL_STREAM_DRAW);
  gl.BindBuffer(GL_UNIFORM_BUFFER, 0);
  gl.BindBufferBase(GL_UNIFORM_BUFFER, pbr::kCameraBlockBinding, camera_ubo.id());
  begin_scene_pass(destination, width, height, false);
  const float zero[4] = {0, 0, 0, 0};
  gl.ClearBufferfv(GL_COLOR, 0, zero);
  gl.ClearBufferfv(GL_COLOR, 1, zero);
  draw_pass_items(frame);
  end_scene_pass(false);
  gl.BindVertexArray(0);
  gl.UseProgram(0);
  return {};
}

}  // namespace flythrough
