// GpuDeform: the GPU side of skins, morph targets and EXT_mesh_gpu_instancing, a part of the
// renderer next to gpu_scene.h. At upload it adds the JOINTS/WEIGHTS attributes to the primitives'
// vertex arrays, puts each morphed primitive's deltas in an RGBA32F texture, each instanced draw's
// matrices in a buffer, and tags the deformed DrawItems (DrawItem::deform, deform_features). Per
// pose (SceneRenderer::set_pose; without one, the rest pose) it writes every skinned draw's joint
// matrices (jointMatrix = node_world[joint] * inverseBind) and every morphed draw's weights into one
// RGBA32F texture and recomputes the deformed draws' culling bounds (scene/deform.h: conservative).
// shaders/skinning.glsl reads all of it.
//
//   Result<GpuDeform> deform = GpuDeform::upload(context, scene, gpu, warnings);  // after GpuScene::upload
//   deform.apply_pose(gl, pose, opaque, blend, gpu.world_bounds);          // before drawing a frame
//   if (item.deform >= 0) deform.draw(gl, program, item, gpu.primitives[item.primitive]);
#pragma once

#include "render/gl_context.h"
#include "render/gl_objects.h"
#include "render/gpu_scene.h"
#include "render/pbr_program.h"
#include "scene/pose.h"
#include "scene/scene.h"

#include <glm/vec4.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace flythrough {

struct GpuMorph {
  GlTexture deltas;  // texel (target * slots + slot) * vertex_count + vertex
  int targets = 0;
  int vertex_count = 0;
  glm::ivec4 slots{-1, -1, -1, 0};  // POSITION, NORMAL, TANGENT slot (-1 none), slots per target
};

struct DeformedDraw {
  DrawInstance draw;         // the scene's draw (skin, default weights, instances, node)
  int joint_base = -1;       // first texel of its skin's joint matrices in the data texture
  int weight_base = -1;      // first texel of its morph weights
  int instance_buffer = -1;  // into GpuDeform::instance_buffers
};

struct GpuDeform {
  Scene shapes;  // the scene's skins, node_world and primitives' bounds only (no vertex data), for bounds
  std::vector<DeformedDraw> draws;     // DrawItem::deform indexes these
  std::vector<GpuMorph> morphs;        // by primitive (targets 0: none)
  std::vector<GlBuffer> skin_buffers;  // JOINTS/WEIGHTS of the skinned primitives
  std::vector<GlBuffer> instance_buffers;
  std::vector<std::int64_t> skin_base;  // by skin: first texel of its joint matrices, -1 when no draw uses it
  GlTexture data;                       // joint matrices (4 texels: the rows) and weights of the pose
  int data_texels = 0;
  std::vector<glm::vec4> texels;  // scratch for the data texture

  // An error when the data texture (joint matrices once per skin, morph weights per draw) needs more
  // than GL_MAX_TEXTURE_SIZE rows of pbr::kDeformTextureWidth texels.
  static Result<GpuDeform> upload(GlContext& context, const Scene& scene, GpuScene& gpu,
                                  std::vector<std::string>& warnings);

  // Writes the pose's joint matrices and weights (null: the rest pose) and recomputes the bounds of
  // the deformed items in `opaque` and `blend` and then `world_bounds`.
  void apply_pose(const GladGLContext& gl, const ScenePose* pose, std::vector<DrawItem>& opaque,
                  std::vector<DrawItem>& blend, DoubleAabb& world_bounds);

  // Draws a deformed item: its uniforms, textures and instance attribute, then the (instanced) draw.
  void draw(const GladGLContext& gl, const PbrProgram& program, const DrawItem& item, const GpuPrimitive& prim) const;
};

}  // namespace flythrough
