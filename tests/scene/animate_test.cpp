// Animation evaluation (scene/animate.h) against closed forms: shortest-arc slerp, the CUBICSPLINE
// Hermite basis at key midpoints with interval-scaled tangents, STEP, clamping before the first and
// after the last key, the loop/offset/speed clock, lowest-index-wins and the rest pose.
#include "scene/animate.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <array>
#include <cmath>

namespace flythrough {
namespace {

// 1e-12: a few double operations on values of magnitude ~1 (slerp's acos/sin included).
constexpr double kEps = 1e-12;

AnimationSampler make_sampler(Interpolation interpolation, std::vector<float> times, std::vector<float> values,
                              int components) {
  AnimationSampler s;
  s.interpolation = interpolation;
  s.times = std::move(times);
  s.values = std::move(values);
  s.components = components;
  return s;
}

double at(const AnimationSampler& s, double t) {
  std::array<double, 1> out{};
  sample(s, t, false, out);
  return out[0];
}

TEST(Animate, SlerpHalfwayIsHalfTheAngle) {
  const glm::dquat a(1, 0, 0, 0);
  const double half = 0.5 * glm::radians(90.0);
  const glm::dquat b(std::cos(half), 0, 0, std::sin(half));  // 90 degrees about z
  const glm::dquat q = slerp_shortest(a, b, 0.5);
  EXPECT_NEAR(q.w, std::cos(half / 2), kEps);
  EXPECT_NEAR(q.z, std::sin(half / 2), kEps);
  EXPECT_NEAR(q.x, 0, kEps);
  // At u = 0.25 a quarter of the angle (slerp is uniform in angle, unlike a normalized lerp).
  const glm::dquat quarter = slerp_shortest(a, b, 0.25);
  EXPECT_NEAR(quarter.w, std::cos(half / 4), kEps);
  EXPECT_NEAR(quarter.z, std::sin(half / 4), kEps);
}

TEST(Animate, SlerpTakesTheShortArc) {
  // -b is the same rotation as b: the result must be the same rotation, not the 270-degree way round.
  const glm::dquat a(1, 0, 0, 0);
  const double half = 0.5 * glm::radians(90.0);
  const glm::dquat minus_b(-std::cos(half), 0, 0, -std::sin(half));
  const glm::dquat q = slerp_shortest(a, minus_b, 0.5);
  EXPECT_NEAR(std::abs(q.w), std::cos(half / 2), kEps);
  EXPECT_NEAR(std::abs(q.z), std::sin(half / 2), kEps);
  EXPECT_NEAR(glm::length(q), 1.0, kEps);
}

TEST(Animate, LinearRotationSampleIsSlerpAndNormalized) {
  const double half = 0.5 * glm::radians(120.0);
  // Keys stored unnormalized (x2): the sample must still be unit length.
  const AnimationSampler s = make_sampler(Interpolation::Linear, {0, 2},
                                          {0, 0, 0, 2, 0, 0, float(2 * std::sin(half)), float(2 * std::cos(half))}, 4);
  std::array<double, 4> q{};
  sample(s, 1.0, true, q);
  // 1e-7: the keys are stored as float.
  EXPECT_NEAR(q[3], std::cos(half / 2), 1e-7);
  EXPECT_NEAR(q[2], std::sin(half / 2), 1e-7);
  EXPECT_NEAR(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3], 1.0, kEps);
}

TEST(Animate, LinearAndClamping) {
  const AnimationSampler s = make_sampler(Interpolation::Linear, {1, 3}, {10, 20}, 1);
  EXPECT_NEAR(at(s, 2.0), 15.0, kEps);
  EXPECT_NEAR(at(s, 1.5), 12.5, kEps);
  EXPECT_EQ(at(s, 0.0), 10.0);  // before the first key: the first value
  EXPECT_EQ(at(s, -5.0), 10.0);
  EXPECT_EQ(at(s, 3.0), 20.0);
  EXPECT_EQ(at(s, 99.0), 20.0);  // after the last key: the last value
}

TEST(Animate, StepHoldsEachKeyUntilTheNext) {
  const AnimationSampler s = make_sampler(Interpolation::Step, {0, 1, 2}, {5, 7, 9}, 1);
  EXPECT_EQ(at(s, 0.0), 5.0);
  EXPECT_EQ(at(s, 0.999), 5.0);
  EXPECT_EQ(at(s, 1.0), 7.0);
  EXPECT_EQ(at(s, 1.5), 7.0);
  EXPECT_EQ(at(s, 2.0), 9.0);
  EXPECT_EQ(at(s, 3.0), 9.0);
}

TEST(Animate, CubicSplineMidpointsUseIntervalScaledTangents) {
  // Keys at t = 1 and 3 (interval 2): (in, value, out) triples. p0 = 0, out-tangent b0 = 2 /s;
  // p1 = 1, in-tangent a1 = -1 /s. At the midpoint u = 1/2 the Hermite basis is
  // (1/2, 1/8, 1/2, -1/8): 0/2 + 2*2/8 + 1/2 - (2*-1)/8 = 1.25.
  const AnimationSampler s = make_sampler(Interpolation::CubicSpline, {1, 3}, {9, 0, 2, -1, 1, 9}, 1);
  EXPECT_NEAR(at(s, 2.0), 1.25, kEps);
  // At u = 1/4: h = (27/32, 9/64, 5/32, -3/64): 0 + 9/64*4 + 5/32 + 3/64*2 = 0.8125.
  EXPECT_NEAR(at(s, 1.5), 0.8125, kEps);
  // The ends are the values (not the tangents) and clamp outside.
  EXPECT_EQ(at(s, 1.0), 0.0);
  EXPECT_EQ(at(s, 0.0), 0.0);
  EXPECT_EQ(at(s, 3.0), 1.0);
  EXPECT_EQ(at(s, 4.0), 1.0);
  // Unscaled tangents would give 0.5 + 2/8 + 1/8 = 0.875 at the midpoint: the test tells them apart.
  EXPECT_GT(std::abs(at(s, 2.0) - 0.875), 0.3);
}

TEST(Animate, HermiteBasis) {
  EXPECT_NEAR(hermite(0, 0, 1, 0, 0.5), 0.5, kEps);
  EXPECT_NEAR(hermite(2, 0, 2, 0, 0.3), 2.0, kEps);
  EXPECT_NEAR(hermite(0, 1, 1, 1, 0.37), 0.37, kEps);  // a straight line with matching tangents
}

TEST(Animate, CubicSplineRotationIsNormalizedAfter) {
  // Zero tangents between identity and 90 degrees about z: the component spline leaves the unit
  // sphere between the keys; the sample is normalized.
  const double h = 0.5 * glm::radians(90.0);
  const float c = float(std::cos(h)), sn = float(std::sin(h));
  const AnimationSampler s = make_sampler(Interpolation::CubicSpline, {0, 1},
                                          {0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, sn, c, 0, 0, 0, 0}, 4);
  std::array<double, 4> q{};
  sample(s, 0.5, true, q);
  EXPECT_NEAR(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3], 1.0, kEps);
  // Symmetric at the midpoint: halfway between the keys' components, normalized.
  const double len = std::hypot(0.5 * sn, 0.5 * (1 + c));
  EXPECT_NEAR(q[2], 0.5 * sn / len, 1e-7);
  EXPECT_NEAR(q[3], 0.5 * (1 + c) / len, 1e-7);
}

TEST(Animate, ClockLoopsOffsetsAndSpeeds) {
  Animation a;
  a.end_time = 2;
  EXPECT_NEAR(animation_time(a, {0}, 0.5), 0.5, kEps);
  EXPECT_NEAR(animation_time(a, {0}, 2.5), 0.5, kEps);  // looped
  EXPECT_NEAR(animation_time(a, {0}, 4.0), 0.0, kEps);
  EXPECT_NEAR(animation_time(a, {0, 1.0}, 0.5), 0.0, kEps);  // before its offset: its first pose
  EXPECT_NEAR(animation_time(a, {0, 1.0}, 1.5), 0.5, kEps);
  EXPECT_NEAR(animation_time(a, {0, 0, 2.0}, 1.5), 1.0, kEps);         // twice as fast: 3 s wraps to 1
  EXPECT_NEAR(animation_time(a, {0, 0, 1.0, false}, 7.0), 7.0, kEps);  // no loop: the sampler clamps
}

// Two nodes: a root at x = 1 with a child at y = 2, and animations on the root.
Scene two_nodes() {
  Scene s;
  s.nodes.resize(2);
  s.nodes[0].translation = {1, 0, 0};
  s.nodes[0].children = {1};
  s.nodes[1].translation = {0, 2, 0};
  s.nodes[1].parent = 0;
  s.root_nodes = {0};
  for (SceneNode& n : s.nodes) n.reached = true;
  s.node_world = {glm::mat4(glm::translate(glm::dmat4(1.0), glm::dvec3(1, 0, 0))),
                  glm::mat4(glm::translate(glm::dmat4(1.0), glm::dvec3(1, 2, 0)))};
  return s;
}

Animation moves_root_x(float from, float to) {
  Animation a;
  a.samplers.push_back(make_sampler(Interpolation::Linear, {0, 1}, {from, 0, 0, to, 0, 0}, 3));
  a.channels.push_back({0, 0, AnimationPath::Translation});
  a.end_time = 1;
  return a;
}

TEST(Animate, PoseFollowsTheHierarchy) {
  Scene s = two_nodes();
  Animation spin;
  const double h = 0.5 * glm::radians(90.0);
  spin.samplers.push_back(
      make_sampler(Interpolation::Linear, {0, 1}, {0, 0, 0, 1, 0, 0, float(std::sin(h)), float(std::cos(h))}, 4));
  spin.channels.push_back({0, 0, AnimationPath::Rotation});
  spin.end_time = 1;
  s.animations.push_back(spin);
  const ScenePose pose = evaluate_pose(s, all_animations(s), 0.999999);
  // The root turned ~90 degrees about z: the child's offset (0, 2, 0) now points along -x.
  const glm::vec3 child(pose.node_world[1][3]);
  EXPECT_NEAR(child.x, 1 - 2, 1e-4);  // 1e-4: t is 1e-6 short of the key (float keys)
  EXPECT_NEAR(child.y, 0, 1e-4);
  EXPECT_TRUE(pose.node_weights[0].empty());  // no weights channel: the defaults
}

TEST(Animate, LowestAnimationIndexWins) {
  Scene s = two_nodes();
  s.animations = {moves_root_x(5, 5), moves_root_x(9, 9)};
  EXPECT_EQ(evaluate_pose(s, all_animations(s), 0.5).node_world[0][3].x, 5.0f);
  // Listed the other way round, the lower index still wins.
  EXPECT_EQ(evaluate_pose(s, {{1}, {0}}, 0.5).node_world[0][3].x, 5.0f);
  EXPECT_EQ(evaluate_pose(s, {{1}}, 0.5).node_world[0][3].x, 9.0f);
}

TEST(Animate, NothingPlayingIsTheRestPoseBitForBit) {
  Scene s = two_nodes();
  s.animations = {moves_root_x(5, 7)};
  const ScenePose rest = evaluate_pose(s, {}, 3.0);
  ASSERT_EQ(rest.node_world.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) EXPECT_TRUE(rest.node_world[i] == s.node_world[i]) << i;
}

TEST(Animate, PoseIsAPureFunctionOfTime) {
  Scene s = two_nodes();
  s.animations = {moves_root_x(0, 4)};
  ScenePose reused;
  evaluate_pose(s, all_animations(s), 0.9, reused);
  evaluate_pose(s, all_animations(s), 0.25, reused);
  EXPECT_TRUE(reused.node_world == evaluate_pose(s, all_animations(s), 0.25).node_world);
  EXPECT_NEAR(reused.node_world[1][3].x, 1.0f, 1e-6f);  // 0.25 of 0..4
}

TEST(Animate, AnimatedBoundsCoverTheMotion) {
  Scene s = two_nodes();
  s.primitives.resize(1);
  s.primitives[0].bounds.add(glm::vec3(0));
  s.primitives[0].bounds.add(glm::vec3(1));
  DrawInstance d;
  d.node = 1;
  d.world = s.node_world[1];
  s.draws.push_back(d);
  s.bounds = pose_bounds(s, evaluate_pose(s, {}, 0));
  s.animations = {moves_root_x(-10, 10)};
  const Aabb b = animated_bounds(s, all_animations(s));
  EXPECT_NEAR(b.min.x, -10.0f, 1e-5f);  // the child's box [0, 1] at root x = -10 .. 10
  EXPECT_NEAR(b.max.x, 11.0f, 1e-5f);
  EXPECT_EQ(selection_length(s, all_animations(s)), 1.0);
}

}  // namespace
}  // namespace flythrough
