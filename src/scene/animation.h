// The node hierarchy and the glTF animations of a Scene, in our own types (scene.h holds them as
// Scene::nodes and Scene::animations; the loader fills both). Nodes keep their local transform as
// the file gives it, so an animated pose can be rebuilt from the rest pose; animations keep their
// samplers' key times and values decoded to float, checked (increasing times, value counts that
// match the keys, channels that name existing nodes). Evaluation is in scene/animate.h.
//
//   for (const flythrough::Animation& a : scene.animations)
//     for (const flythrough::AnimationChannel& c : a.channels)
//       std::cout << a.name << " drives nodes[" << c.node << "] over " << a.end_time << " s\n";
#pragma once

#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <string>
#include <vector>

namespace flythrough {

// A glTF node: its local transform (TRS, or a matrix), parent and children.
struct SceneNode {
  std::string name;           // the glTF name, else "nodes[i]"
  int parent = -1;            // glTF node index, -1 for a root
  std::vector<int> children;  // glTF node indices
  bool has_matrix = false;    // the file gives `matrix` (then TRS is unused, and not animated)
  glm::dmat4 matrix{1.0};
  glm::dvec3 translation{0.0};
  glm::dquat rotation{1.0, 0.0, 0.0, 0.0};  // unit (normalized at load)
  glm::dvec3 scale{1.0};
  int mesh = -1;         // glTF mesh index, -1 for none
  bool reached = false;  // drawn: reached from the loaded scene's roots
};

enum class AnimationPath { Translation, Rotation, Scale, Weights };
enum class Interpolation { Linear, Step, CubicSpline };

// One glTF sampler: key times and the values at them. `values` holds `components` floats per
// element; LINEAR and STEP have one element per key, CUBICSPLINE three (in-tangent, value,
// out-tangent). Rotations are (x, y, z, w) as glTF stores them.
struct AnimationSampler {
  std::vector<float> times;  // strictly increasing, at least one
  std::vector<float> values;
  int components = 0;  // 3 (translation, scale), 4 (rotation), the morph target count (weights)
  Interpolation interpolation = Interpolation::Linear;
};

struct AnimationChannel {
  int sampler = 0;  // index into Animation::samplers
  int node = 0;     // glTF node index, always valid
  AnimationPath path = AnimationPath::Translation;
};

struct Animation {
  std::string name;  // the glTF name, else "animations[i]"
  std::vector<AnimationSampler> samplers;
  std::vector<AnimationChannel> channels;  // channels the loader dropped (warned) are not here
  double end_time = 0;                     // the last key time over all samplers: the length of one loop
};

}  // namespace flythrough
