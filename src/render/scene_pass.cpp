#include "render/scene_renderer_impl.h"

#include "render/pass_outputs.h"

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>

#include <algorithm>
#include <tuple>

namespace flythrough {

void SceneRenderer::Impl::bind_material(const PbrProgram& program, const GpuMaterial& m, DrawState& state) {
  const GladGLContext& gl = context->gl();
  gl.Uniform4fv(program.base_color_factor, 1, &m.base_color_factor.x);
  gl.Uniform1f(program.metallic_factor, m.metallic);
  gl.Uniform1f(program.roughness_factor, m.roughness);
  gl.Uniform1f(program.normal_scale, m.normal_scale);
  gl.Uniform1f(program.occlusion_strength, m.occlusion_strength);
  gl.Uniform3fv(program.emissive, 1, &m.emissive.x);
  gl.Uniform1f(program.alpha_cutoff, m.alpha_cutoff);
  gl.Uniform1i(program.double_sided, m.double_sided ? 1 : 0);
  gl.UniformMatrix3fv(program.uv_transform, pbr::kMaterialSlotCount, GL_FALSE, &m.uv_transforms[0][0][0]);
  gl.Uniform1iv(program.uv_set, pbr::kMaterialSlotCount, m.uv_sets.data());
  for (int k = 0; k < pbr::kMaterialSlotCount; ++k) {
    if (m.textures[k] == 0) continue;
    if (state.textures[k] != m.textures[k]) {
      gl.ActiveTexture(GL_TEXTURE0 + k);
      gl.BindTexture(GL_TEXTURE_2D, m.textures[k]);
      state.textures[k] = m.textures[k];
    }
    if (state.samplers[k] != m.samplers[k]) {
      gl.BindSampler(static_cast<GLuint>(k), m.samplers[k]);
      state.samplers[k] = m.samplers[k];
    }
  }
  if (program.features & kAnyMaterialExtension) bind_material_extensions(gl, program.mx, m.ext);
  const int want_cull = m.double_sided ? 0 : 1;
  if (want_cull != state.cull) {
    if (want_cull) gl.Enable(GL_CULL_FACE);
    else gl.Disable(GL_CULL_FACE);
    state.cull = want_cull;
  }
}

void SceneRenderer::Impl::draw_items(const std::vector<const DrawItem*>& items, const glm::dmat4& view) {
  const GladGLContext& gl = context->gl();
  const glm::dmat3 view_rotation(view);
  DrawState state;
  for (const DrawItem* item : items) {
    const PbrProgram& program = programs[item->program];
    if (item->program != state.program) {
      gl.UseProgram(program.program.id());
      gl.Uniform1f(program.exposure, options.exposure);
      gl.Uniform1i(program.linear_output, options.linear_output ? 1 : 0);
      state.program = item->program;
      state.material = -1;  // material uniforms live in the program
    }
    if (item->material != state.material) {
      state.material = item->material;
      bind_material(program, gpu.materials[item->material], state);
    }
    const int want_cw = item->flips_winding ? 1 : 0;
    if (want_cw != state.clockwise) {
      gl.FrontFace(want_cw ? GL_CW : GL_CCW);
      state.clockwise = want_cw;
    }
    // Eye-space transforms multiplied in double: precision stays where the camera is.
    const glm::mat4 model_view(view * item->world);
    const glm::mat3 normal_matrix(view_rotation * item->normal_world);
    gl.UniformMatrix4fv(program.model_view, 1, GL_FALSE, &model_view[0][0]);
    gl.UniformMatrix3fv(program.normal_matrix, 1, GL_FALSE, &normal_matrix[0][0]);
    gl.Uniform1f(program.handedness, item->flips_winding ? -1.0f : 1.0f);
    const GpuPrimitive& prim = gpu.primitives[item->primitive];
    if (item->primitive != state.primitive) {
      gl.BindVertexArray(prim.vao.id());
      state.primitive = item->primitive;
    }
    if (item->deform >= 0) {
      deform.draw(gl, program, *item, prim);  // skins, morphs, instances: render/deform.h
    } else {
      gl.DrawElements(GL_TRIANGLES, prim.index_count, prim.index_type, nullptr);
    }
    stats.draw_calls += 1;
    stats.triangles += item->triangles;
  }
}

FrameCamera SceneRenderer::Impl::frame_camera(const ViewCamera& camera, int width, int height, bool float_depth) const {
  FrameCamera frame;
  // Reversed-Z needs float depth: fixed point would keep its precision at the near plane again.
  frame.reversed_z = options.reversed_z && clip_control && float_depth;
  frame.position = camera.position;
  const double aspect = double(width) / double(height);
  Aabb bounds;
  if (!gpu.world_bounds.empty()) {
    bounds.add(glm::vec3(gpu.world_bounds.min));
    bounds.add(glm::vec3(gpu.world_bounds.max));
  }
  ClipPlaneOptions clip_options;
  clip_options.max_far_over_near = frame.reversed_z ? kReversedZFarOverNear : kDepth24FarOverNear;
  const ClipPlanes clip = clip_planes(bounds, camera, clip_options);
  frame.view = view_matrix(camera);
  const glm::dmat4 cull_projection = projection_matrix(camera.fov_y_deg, aspect, clip);
  frame.projection =
      glm::mat4(frame.reversed_z ? projection_matrix_reversed_z(camera.fov_y_deg, aspect, clip) : cull_projection);
  frame.frustum = frustum_planes(cull_projection * frame.view);
  return frame;
}

// The Camera and Lights uniform blocks; fails when the programs fail to recompile for the lights.
Status SceneRenderer::Impl::upload_frame_uniforms(const FrameCamera& frame, const std::vector<Light>& lit_by) {
  const GladGLContext& gl = context->gl();
  gl.BindBuffer(GL_UNIFORM_BUFFER, camera_ubo.id());
  gl.BufferData(GL_UNIFORM_BUFFER, sizeof(glm::mat4), &frame.projection[0][0], GL_STREAM_DRAW);
  if (Status compiled = ensure_programs(lit_by); !compiled) return compiled;
  const HemisphereFill fill{options.ambient * options.ambient_sky_color,
                            options.ambient * options.ambient_ground_color};
  pack_light_block(lit_by, frame.view, fill, light_data);
  gl.BindBuffer(GL_UNIFORM_BUFFER, lights_ubo.id());
  gl.BufferData(GL_UNIFORM_BUFFER, static_cast<GLsizeiptr>(light_data.size() * sizeof(LightStd140)), light_data.data(),
                GL_STREAM_DRAW);
  gl.BindBuffer(GL_UNIFORM_BUFFER, 0);
  gl.BindBufferBase(GL_UNIFORM_BUFFER, pbr::kCameraBlockBinding, camera_ubo.id());
  gl.BindBufferBase(GL_UNIFORM_BUFFER, pbr::kLightsBlockBinding, lights_ubo.id());
  environment.begin_frame(gl, frame.view, options.environment_options);
  return {};
}

// Everything the scene pass relies on, set here; then the clear.
void SceneRenderer::Impl::begin_scene_pass(GLuint destination, int width, int height, bool reversed_z) {
  const GladGLContext& gl = context->gl();
  gl.BindFramebuffer(GL_FRAMEBUFFER, destination);
  gl.Viewport(0, 0, width, height);
  gl.Disable(GL_SCISSOR_TEST);
  gl.Disable(GL_STENCIL_TEST);
  gl.Disable(GL_FRAMEBUFFER_SRGB);
  gl.Disable(GL_SAMPLE_ALPHA_TO_COVERAGE);
  gl.Disable(GL_POLYGON_OFFSET_FILL);
  gl.Disable(GL_BLEND);
  gl.PolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  gl.CullFace(GL_BACK);
  gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  gl.DepthMask(GL_TRUE);
  gl.Enable(GL_DEPTH_TEST);
  gl.Enable(GL_MULTISAMPLE);
  if (reversed_z) {
    gl.ClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);
    gl.ClearDepth(0.0);
    gl.DepthFunc(GL_GREATER);
  } else {
    gl.ClearDepth(1.0);
    gl.DepthFunc(GL_LESS);
  }
  // The framebuffer holds display values (no GL_FRAMEBUFFER_SRGB), so the background is exact.
  glm::vec3 background = glm::clamp(options.background_srgb, 0.0f, 1.0f);
  if (options.linear_output) background = linear_background(background);  // pass_outputs.h
  if (options.transparent) {
    gl.ClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  } else {
    gl.ClearColor(background.x, background.y, background.z, 1.0f);
  }
  gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  // Attributes a primitive lacks read these constants: UV (0, 0).
  gl.VertexAttrib4f(pbr::kTexcoord0Attribute, 0.0f, 0.0f, 0.0f, 1.0f);
  gl.VertexAttrib4f(pbr::kTexcoord1Attribute, 0.0f, 0.0f, 0.0f, 1.0f);
}

// u_tone_mapper of environment_background.frag (tone_map.glsl, TONE_MAP_UNIFORM).
static_assert(static_cast<int>(ToneMapper::PbrNeutral) == 0 && static_cast<int>(ToneMapper::Aces) == 1 &&
              static_cast<int>(ToneMapper::None) == 2 && static_cast<int>(ToneMapper::Agx) == 3);

void SceneRenderer::Impl::draw_opaque(const FrameCamera& frame) {
  visible.clear();
  opaque_order.clear();
  for (const DrawItem& item : opaque) {
    if (box_outside_frustum(frame.frustum, item.bounds)) {
      ++stats.culled;
    } else {
      opaque_order.emplace_back(farthest_corner_distance(item.bounds, frame.position), &item);
    }
  }
  // Near to far by each draw's farthest bounds corner (large enclosing draws like a ground plane go
  // last): llvmpipe then skips shading hidden fragments (early depth test; measured 51 vs 346 ms
  // for 10 stacked fullscreen quads at 720p without MSAA; with MSAA llvmpipe tests depth late).
  // Opaque before MASK, whose discard defeats the early test.
  std::stable_sort(opaque_order.begin(), opaque_order.end(), [&](const auto& a, const auto& b) {
    const bool mask_a = gpu.materials[a.second->material].alpha_mode == AlphaMode::Mask;
    const bool mask_b = gpu.materials[b.second->material].alpha_mode == AlphaMode::Mask;
    return std::tie(mask_a, a.first) < std::tie(mask_b, b.first);
  });
  for (const auto& [distance, item] : opaque_order) visible.push_back(item);
  draw_items(visible, frame.view);
}

// BLEND: back to front by the distance of the world bounds' center, no depth writes.
void SceneRenderer::Impl::draw_blend(const FrameCamera& frame) {
  const GladGLContext& gl = context->gl();
  blend_order.clear();
  for (const DrawItem& item : blend) {
    if (box_outside_frustum(frame.frustum, item.bounds)) {
      ++stats.culled;
    } else {
      blend_order.emplace_back(glm::length(item.center - frame.position), &item);
    }
  }
  if (blend_order.empty()) return;
  std::stable_sort(blend_order.begin(), blend_order.end(),
                   [](const auto& a, const auto& b) { return a.first > b.first; });
  visible.clear();
  for (const auto& [distance, item] : blend_order) visible.push_back(item);
  gl.Enable(GL_BLEND);
  gl.BlendEquation(GL_FUNC_ADD);
  gl.BlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);  // premultiplied
  gl.DepthMask(GL_FALSE);
  draw_items(visible, frame.view);
  gl.DepthMask(GL_TRUE);
  gl.Disable(GL_BLEND);
}

// KHR_materials_transmission: the opaque frame so far is captured, then the transmissive draws,
// near to far like the opaque ones, refract it. Not drawn into the capture: a transmissive surface
// behind another is not seen through it (the Khronos Sample Viewer's limit too).
Status SceneRenderer::Impl::draw_transmissive(const FrameCamera& frame, GLuint destination, int width, int height) {
  visible.clear();
  opaque_order.clear();
  for (const DrawItem& item : transmissive) {
    if (box_outside_frustum(frame.frustum, item.bounds)) ++stats.culled;
    else opaque_order.emplace_back(farthest_corner_distance(item.bounds, frame.position), &item);
  }
  if (opaque_order.empty()) return {};
  if (Status captured = background.capture(*context, destination, width, height); !captured) return captured;
  std::stable_sort(opaque_order.begin(), opaque_order.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& [distance, item] : opaque_order) visible.push_back(item);
  draw_items(visible, frame.view);
  return {};
}

// Back to GL defaults for anything drawn after us.
void SceneRenderer::Impl::end_scene_pass(bool reversed_z) {
  const GladGLContext& gl = context->gl();
  if (reversed_z) gl.ClipControl(GL_LOWER_LEFT, GL_NEGATIVE_ONE_TO_ONE);
  gl.ClearDepth(1.0);
  gl.DepthFunc(GL_LESS);
  gl.Disable(GL_DEPTH_TEST);
  gl.Disable(GL_CULL_FACE);
  gl.FrontFace(GL_CCW);
  for (int k = 0; k < pbr::kMaterialSlotCount; ++k) {
    gl.ActiveTexture(GL_TEXTURE0 + k);
    gl.BindTexture(GL_TEXTURE_2D, 0);
    gl.BindSampler(static_cast<GLuint>(k), 0);
  }
  if (material_extensions_used) unbind_material_extensions(gl);
}

// Transparent output: resolve a copy, then write it back un-premultiplied (straight alpha).
Status SceneRenderer::Impl::unpremultiply_pass(GLuint destination, int width, int height) {
  if (Status staged = ensure_staging(width, height); !staged) return staged;
  const GladGLContext& gl = context->gl();
  gl.BindFramebuffer(GL_READ_FRAMEBUFFER, destination);
  gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, staging.fbo.id());
  gl.BlitFramebuffer(0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  gl.BindFramebuffer(GL_FRAMEBUFFER, destination);
  gl.UseProgram(unpremultiply.id());
  gl.ActiveTexture(GL_TEXTURE0 + pbr::kStagingTextureUnit);
  gl.BindSampler(pbr::kStagingTextureUnit, 0);
  gl.BindTexture(GL_TEXTURE_2D, staging.color.id());
  gl.BindVertexArray(empty_vao.id());
  gl.DrawArrays(GL_TRIANGLES, 0, 3);
  gl.BindTexture(GL_TEXTURE_2D, 0);
  gl.ActiveTexture(GL_TEXTURE0);
  return {};
}

Status SceneRenderer::Impl::render(GLuint destination, int width, int height, bool float_depth,
                                   const ViewCamera& camera) {
  const GladGLContext& gl = context->gl();
  stats = {};
  if (pose_dirty) {
    deform.apply_pose(gl, has_pose ? &pose : nullptr, opaque, blend, gpu.world_bounds);
    pose_dirty = false;
  }
  const FrameCamera frame = frame_camera(camera, width, height, float_depth);
  const std::vector<Light> lit_by = frame_light_list();  // once a frame: uniforms and shadow maps
  if (Status uploaded = upload_frame_uniforms(frame, lit_by); !uploaded) return uploaded;
  if (Status shadowed = shadows.prepare(*context, {gpu, opaque, lit_by, frame.view, frame.frustum, options.shadows});
      !shadowed)
    return shadowed;
  begin_scene_pass(destination, width, height, frame.reversed_z);
  // The background's program picks the tone mapper by a uniform (one pass; the scene's compile it
  // in), whose codes are ToneMapper's order (static_asserts above).
  const int background_tone_mapper = static_cast<int>(options.tone_mapper);
  if (environment.draws_background(options.environment_options, options.transparent))
    environment.draw_background(gl, {width, height, camera.fov_y_deg, options.exposure, background_tone_mapper,
                                     environment.background_lod(options.environment_options), empty_vao.id()});
  draw_opaque(frame);
  Status ok = draw_transmissive(frame, destination, width, height);
  draw_blend(frame);
  end_scene_pass(frame.reversed_z);
  shadows.unbind(*context);
  environment.end_frame(gl);
  // Linear output stays premultiplied, as OpenEXR stores alpha.
  if (ok && options.transparent && !options.linear_output) ok = unpremultiply_pass(destination, width, height);
  gl.BindFramebuffer(GL_FRAMEBUFFER, destination);
  gl.Viewport(0, 0, width, height);
  gl.BindVertexArray(0);
  gl.UseProgram(0);
  return ok;
}

}  // namespace flythrough
