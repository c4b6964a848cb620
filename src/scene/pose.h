// ScenePose: the state of a scene's nodes at one moment, as the renderer draws it
// (SceneRenderer::set_pose). Animation evaluation fills it; without one, the rest pose
// (Scene::node_world and each draw's default morph weights) is drawn.
//
//   flythrough::ScenePose pose;
//   pose.node_world = scene.node_world;                       // the rest pose
//   pose.node_world[3] = pose.node_world[3] * glm::rotate(glm::mat4(1), 0.5f, {0, 0, 1});
//   renderer.set_pose(pose);                                  // joint 3 bends
#pragma once

#include <glm/mat4x4.hpp>

#include <vector>

namespace flythrough {

struct ScenePose {
  std::vector<glm::mat4> node_world;              // world matrix per glTF node index (size = glTF node count)
  std::vector<std::vector<float>> node_weights;   // morph weights per glTF node index; empty inner vector = the mesh's/node's defaults
};

}  // namespace flythrough
