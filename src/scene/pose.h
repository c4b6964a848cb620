// ScenePose: the state of a scene's nodes at one moment, as the renderer draws it. The animation
// evaluator (scene/animate.h) makes one per frame time; SceneRenderer::set_pose takes it. A pose is
// indexed by glTF node index, like Scene::nodes and Scene::node_world (the rest pose). Rigid draws
// move to pose.node_world[draw.node]; skins take their joints' matrices from it, morphed meshes
// their node's weights (an empty inner vector: the mesh's or node's defaults).
//
//   flythrough::ScenePose pose = flythrough::evaluate_pose(scene, selection, t);
//   renderer.set_pose(pose);
//   pose.node_world[3] = pose.node_world[3] * glm::rotate(glm::mat4(1), 0.5f, {0, 0, 1});
//   renderer.set_pose(pose);  // joint 3 bends
#pragma once

#include <glm/mat4x4.hpp>

#include <vector>

namespace flythrough {

struct ScenePose {
  std::vector<glm::mat4> node_world;  // world matrix per glTF node index (size = glTF node count)
  std::vector<std::vector<float>>
      node_weights;  // morph weights per glTF node index; empty inner vector = the mesh's/node's defaults
};

}  // namespace flythrough
