#include "scene/animate.h"

#include "scene/deform.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>

namespace flythrough {

AnimationSelection all_animations(const Scene& scene) {
  AnimationSelection all;
  for (std::size_t i = 0; i < scene.animations.size(); ++i) all.push_back({static_cast<int>(i)});
  return all;
}

glm::dquat slerp_shortest(const glm::dquat& a_in, const glm::dquat& b_in, double u) {
  const glm::dquat a = glm::normalize(a_in);
  glm::dquat b = glm::normalize(b_in);
  double d = glm::dot(a, b);
  if (d < 0) {  // q and -q are the same rotation: take the shorter way round
    b = -b;
    d = -d;
  }
  if (d > 0.9995) return glm::normalize(a * (1 - u) + b * u);  // nearly parallel: sin(theta) ~ 0
  const double theta = std::acos(std::min(d, 1.0));
  const double s = std::sin(theta);
  return glm::normalize(a * (std::sin((1 - u) * theta) / s) + b * (std::sin(u * theta) / s));
}

double hermite(double p0, double m0, double p1, double m1, double u) {
  const double u2 = u * u, u3 = u2 * u;
  return (2 * u3 - 3 * u2 + 1) * p0 + (u3 - 2 * u2 + u) * m0 + (-2 * u3 + 3 * u2) * p1 + (u3 - u2) * m1;
}

namespace {

// Element e of the sampler (the value of key e for LINEAR/STEP; CUBICSPLINE has 3 per key).
const float* element(const AnimationSampler& s, std::size_t e) {
  return s.values.data() + e * static_cast<std::size_t>(s.components);
}

void copy_key(const AnimationSampler& s, std::size_t key, std::span<double> out) {
  const float* v = element(s, s.interpolation == Interpolation::CubicSpline ? 3 * key + 1 : key);
  for (int c = 0; c < s.components; ++c) out[static_cast<std::size_t>(c)] = v[c];
}

void normalize_rotation(std::span<double> q) {
  const double len = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  if (!(len > 0)) {
    q[0] = q[1] = q[2] = 0;
    q[3] = 1;
    return;
  }
  for (double& c : q) c /= len;
}

}  // namespace

void sample(const AnimationSampler& s, double t, bool rotation, std::span<double> out) {
  const std::size_t keys = s.times.size();
  const std::size_t per_key = s.interpolation == Interpolation::CubicSpline ? 3 : 1;
  // A sampler built in memory may be inconsistent (the loader's are not): leave `out` as it is.
  if (keys == 0 || s.components <= 0 || out.size() < static_cast<std::size_t>(s.components) ||
      s.values.size() < keys * per_key * static_cast<std::size_t>(s.components))
    return;
  if (!(t > s.times.front()) || keys == 1) {  // before the first key (or NaN): the first value
    copy_key(s, 0, out);
  } else if (t >= s.times.back()) {
    copy_key(s, keys - 1, out);
  } else {
    const std::size_t k =
        static_cast<std::size_t>(std::upper_bound(s.times.begin(), s.times.end(), t) - s.times.begin()) - 1;
    const double t0 = s.times[k], t1 = s.times[k + 1];
    const double u = (t - t0) / (t1 - t0);
    if (s.interpolation == Interpolation::Step) {
      copy_key(s, k, out);
    } else if (s.interpolation == Interpolation::Linear && rotation) {
      const float* a = element(s, k);
      const float* b = element(s, k + 1);
      const glm::dquat q = slerp_shortest(glm::dquat(a[3], a[0], a[1], a[2]), glm::dquat(b[3], b[0], b[1], b[2]), u);
      out[0] = q.x, out[1] = q.y, out[2] = q.z, out[3] = q.w;
      return;
    } else if (s.interpolation == Interpolation::Linear) {
      const float* a = element(s, k);
      const float* b = element(s, k + 1);
      for (int c = 0; c < s.components; ++c) out[static_cast<std::size_t>(c)] = a[c] + (double(b[c]) - a[c]) * u;
    } else {
      const double d = t1 - t0;  // glTF tangents are per second: scale them to the interval
      const float* p0 = element(s, 3 * k + 1);
      const float* m0 = element(s, 3 * k + 2);
      const float* m1 = element(s, 3 * (k + 1));
      const float* p1 = element(s, 3 * (k + 1) + 1);
      for (int c = 0; c < s.components; ++c)
        out[static_cast<std::size_t>(c)] = hermite(p0[c], d * m0[c], p1[c], d * m1[c], u);
    }
  }
  if (rotation) normalize_rotation(out);
}

double animation_time(const Animation& animation, const AnimationPlay& play, double t) {
  const double u = std::max(0.0, t - play.offset) * play.speed;
  if (!play.loop || !(animation.end_time > 0)) return u;
  return u - animation.end_time * std::floor(u / animation.end_time);
}

namespace {

// A node's local transform while a pose is built: the rest TRS, overwritten by channels.
struct LocalTrs {
  glm::dvec3 translation;
  glm::dquat rotation;
  glm::dvec3 scale;
};

// Nodes given by a matrix are never animated (the loader drops such channels).
glm::dmat4 local_matrix(const SceneNode& node, const LocalTrs& trs) {
  if (node.has_matrix) return node.matrix;
  // The loader's formula, so an unanimated node gets its rest matrix bit for bit.
  return glm::translate(glm::dmat4(1.0), trs.translation) * glm::mat4_cast(trs.rotation) *
         glm::scale(glm::dmat4(1.0), trs.scale);
}

void apply_channel(const AnimationChannel& c, const AnimationSampler& s, double u, LocalTrs& trs,
                   std::vector<float>& weights) {
  std::array<double, 4> v{};
  if (c.path == AnimationPath::Weights) {
    if (s.components <= 0) return;
    std::vector<double> w(static_cast<std::size_t>(s.components));
    sample(s, u, false, w);
    weights.assign(w.begin(), w.end());
    return;
  }
  // Start from the current value, so a sampler that writes nothing leaves the node as it is.
  if (c.path == AnimationPath::Translation) v = {trs.translation.x, trs.translation.y, trs.translation.z, 0};
  else if (c.path == AnimationPath::Scale) v = {trs.scale.x, trs.scale.y, trs.scale.z, 0};
  else v = {trs.rotation.x, trs.rotation.y, trs.rotation.z, trs.rotation.w};
  sample(s, u, c.path == AnimationPath::Rotation, v);
  if (c.path == AnimationPath::Translation) trs.translation = glm::dvec3(v[0], v[1], v[2]);
  else if (c.path == AnimationPath::Scale) trs.scale = glm::dvec3(v[0], v[1], v[2]);
  else trs.rotation = glm::dquat(v[3], v[0], v[1], v[2]);
}

}  // namespace

void evaluate_pose(const Scene& scene, const AnimationSelection& selection, double t, ScenePose& out) {
  const std::size_t n = scene.nodes.size();
  std::vector<LocalTrs> local(n);
  for (std::size_t i = 0; i < n; ++i)
    local[i] = {scene.nodes[i].translation, scene.nodes[i].rotation, scene.nodes[i].scale};
  out.node_world.assign(n, glm::mat4(1.0f));
  out.node_weights.resize(n);
  for (std::vector<float>& w : out.node_weights) w.clear();
  // Bit k of written[node]: path k already set by a lower-indexed animation.
  std::vector<std::uint8_t> written(n, 0);
  AnimationSelection order = selection;
  std::stable_sort(order.begin(), order.end(),
                   [](const AnimationPlay& a, const AnimationPlay& b) { return a.animation < b.animation; });
  for (const AnimationPlay& play : order) {
    if (play.animation < 0 || static_cast<std::size_t>(play.animation) >= scene.animations.size()) continue;
    const Animation& a = scene.animations[static_cast<std::size_t>(play.animation)];
    const double u = animation_time(a, play, t);
    for (const AnimationChannel& c : a.channels) {
      const std::uint8_t bit = static_cast<std::uint8_t>(1u << static_cast<unsigned>(c.path));
      const std::size_t node = static_cast<std::size_t>(c.node);
      if (node >= n || c.sampler < 0 || static_cast<std::size_t>(c.sampler) >= a.samplers.size() ||
          (written[node] & bit) != 0)
        continue;
      written[node] |= bit;
      apply_channel(c, a.samplers[static_cast<std::size_t>(c.sampler)], u, local[node], out.node_weights[node]);
    }
  }
  // Parents before children, from the drawn roots, in double as the loader does.
  std::vector<glm::dmat4> world(n);
  std::vector<int> stack(scene.root_nodes.rbegin(), scene.root_nodes.rend());
  for (int r : scene.root_nodes) {
    const std::size_t ri = static_cast<std::size_t>(r);
    world[ri] = local_matrix(scene.nodes[ri], local[ri]);
  }
  while (!stack.empty()) {
    const std::size_t i = static_cast<std::size_t>(stack.back());
    stack.pop_back();
    out.node_world[i] = glm::mat4(world[i]);
    for (int c : scene.nodes[i].children) {
      const std::size_t ci = static_cast<std::size_t>(c);
      world[ci] = world[i] * local_matrix(scene.nodes[ci], local[ci]);
      stack.push_back(c);
    }
  }
}

ScenePose evaluate_pose(const Scene& scene, const AnimationSelection& selection, double t) {
  ScenePose pose;
  evaluate_pose(scene, selection, t, pose);
  return pose;
}

Aabb pose_bounds(const Scene& scene, const ScenePose& pose) {
  // Each draw's conservative box in the pose: rigid, skinned, morphed and instanced alike.
  const std::vector<glm::mat4>& node_world =
      pose.node_world.size() == scene.node_world.size() ? pose.node_world : scene.node_world;
  static const std::vector<float> kDefaults;
  Aabb bounds;
  for (const DrawInstance& d : scene.draws) {
    const bool weighted = d.node >= 0 && static_cast<std::size_t>(d.node) < pose.node_weights.size();
    const Aabb box = deformed_bounds(scene, d, node_world,
                                     weighted ? pose.node_weights[static_cast<std::size_t>(d.node)] : kDefaults);
    if (!box.empty()) bounds.add(box);
  }
  return bounds;
}

double selection_length(const Scene& scene, const AnimationSelection& selection) {
  double length = 0;
  for (const AnimationPlay& play : selection) {
    if (play.animation < 0 || static_cast<std::size_t>(play.animation) >= scene.animations.size()) continue;
    const double end = scene.animations[static_cast<std::size_t>(play.animation)].end_time;
    length = std::max(length, play.offset + end / play.speed);
  }
  return length;
}

Aabb animated_bounds(const Scene& scene, const AnimationSelection& selection, int samples) {
  Aabb bounds = scene.bounds;
  if (selection.empty()) return bounds;
  const double length = selection_length(scene, selection);
  // Unlooped, so the last sample is each animation's last key rather than its first again.
  AnimationSelection once = selection;
  for (AnimationPlay& play : once) play.loop = false;
  ScenePose pose;
  const int n = std::max(samples, 2);
  for (int k = 0; k < n; ++k) {
    evaluate_pose(scene, once, length * k / (n - 1), pose);
    bounds.add(pose_bounds(scene, pose));
  }
  return bounds;
}

}  // namespace flythrough
