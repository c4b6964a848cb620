// Animation evaluation, GL-free: the value of a glTF sampler at a time (LINEAR with shortest-arc
// slerp for rotations, STEP, CUBICSPLINE with tangents scaled by the key interval, rotations
// normalized after; before the first key the first value, after the last the last), which
// animations play and on what clock (AnimationPlay), and the pose of a whole scene at scene time t
// (evaluate_pose): a pure function of t, so frame ranges and farm chunks draw the same frames.
//
//   flythrough::AnimationSelection play = flythrough::all_animations(scene);   // each from 0, looping
//   flythrough::ScenePose pose = flythrough::evaluate_pose(scene, play, 2.5);  // at 2.5 s
//   renderer.set_pose(pose);
//
// Timing rules (docs/animation.md): an animation's own time is u = max(0, t - offset) * speed,
// wrapped into [0, end_time) when it loops (end_time > 0), held at its last key when it does not.
// Where two playing animations drive the same property (translation, rotation, scale, weights) of
// the same node, the lowest animation index wins.
#pragma once

#include "scene/animation.h"
#include "scene/pose.h"
#include "scene/scene.h"

#include <glm/gtc/quaternion.hpp>

#include <span>
#include <vector>

namespace flythrough {

struct AnimationPlay {
  int animation = 0;  // index into Scene::animations
  double offset = 0;  // scene time (s) at which it starts; before it, its first pose
  double speed = 1;   // > 0: animation seconds per scene second
  bool loop = true;   // false: hold the last key after end_time
};
using AnimationSelection = std::vector<AnimationPlay>;

// Every animation of the scene, each from scene time 0 at speed 1, looping.
AnimationSelection all_animations(const Scene& scene);

// Shortest-arc spherical interpolation of unit quaternions a -> b at u in [0, 1], normalized.
glm::dquat slerp_shortest(const glm::dquat& a, const glm::dquat& b, double u);

// The cubic Hermite value at u in [0, 1] from p0 with (interval-scaled) out-tangent m0 to p1 with
// in-tangent m1: glTF's CUBICSPLINE basis.
double hermite(double p0, double m0, double p1, double m1, double u);

// Writes sampler `s` at time `t` into `out` (s.components values); rotations (`rotation` true) are
// interpolated as quaternions and come out normalized. A sampler whose values do not match its
// keys, or an `out` too short, leaves `out` unchanged.
void sample(const AnimationSampler& s, double t, bool rotation, std::span<double> out);

// An animation's own time at scene time t under `play` (the rules in the header comment).
double animation_time(const Animation& animation, const AnimationPlay& play, double t);

// The scene's pose at scene time t: node_world for every glTF node (identity where not reached),
// node_weights set for the nodes whose weights an animation drives. `out` keeps its storage.
void evaluate_pose(const Scene& scene, const AnimationSelection& selection, double t, ScenePose& out);
ScenePose evaluate_pose(const Scene& scene, const AnimationSelection& selection, double t);

// World bounds of the scene's draws with their nodes placed as in `pose` (rigidly).
Aabb pose_bounds(const Scene& scene, const ScenePose& pose);

// The scene time after which the selection repeats or holds: the longest offset + end_time / speed
// (0 for an empty selection).
double selection_length(const Scene& scene, const AnimationSelection& selection);

// The bounds of the scene over its animation: the rest bounds and pose_bounds at `samples` evenly
// spaced times over [0, selection_length] (both ends included, each animation played once, not
// looped). Sampled: a motion between samples may reach a little past it.
Aabb animated_bounds(const Scene& scene, const AnimationSelection& selection, int samples = 121);

}  // namespace flythrough
