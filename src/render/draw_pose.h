// DrawPose: the renderer's part for rigid node animation (scene/pose.h). It moves each draw to its
// node's world matrix in a ScenePose: world, normal matrix, winding, world bounds (so frustum culling
// and the near-to-far and back-to-front sort keys follow the motion) and the scene's world bounds
// (so the clip planes fit the posed scene), and the scene's lights to their nodes. An empty pose
// puts back the rest pose exactly as uploaded (the same bytes as a renderer that never got a pose).
// Private to src/render; SceneRenderer::set_pose calls it.
//
//   DrawPose pose;
//   pose.apply(scene_pose, impl.gpu.primitive_bounds, impl.opaque, impl.blend, impl.gpu.world_bounds,
//              impl.lights);
#pragma once

#include "render/camera_view.h"
#include "render/gpu_scene.h"
#include "scene/pose.h"
#include "scene/scene.h"

#include <vector>

namespace flythrough {

class DrawPose {
 public:
  // Places the draws and lights as `pose` says (node_world by glTF node index; draws and lights of
  // nodes past its size, and all of them when it is empty, take their rest placement).
  // `primitive_bounds`: GpuScene::primitive_bounds.
  void apply(const ScenePose& pose, const std::vector<DoubleAabb>& primitive_bounds, std::vector<DrawItem>& opaque,
             std::vector<DrawItem>& blend, DoubleAabb& world_bounds, std::vector<Light>& lights);

 private:
  static void place(const ScenePose& pose, const std::vector<DoubleAabb>& primitive_bounds, const DrawItem& rest,
                    DrawItem& item);

  bool posed_ = false;  // the rest copies below are taken
  std::vector<DrawItem> rest_opaque_, rest_blend_;
  DoubleAabb rest_world_bounds_;
  std::vector<Light> rest_lights_;
};

}  // namespace flythrough
