// evaluate_pose (scene/animate.h) for a scene with 1,000+ animation channels: 334 nodes in a 4-ary
// tree, each with translation, rotation and scale channels of 30 keys (1,002 channels), LINEAR,
// STEP or CUBICSPLINE. Target: well under 1 ms per pose (issue 11). Not a test: it prints timings.
//
//   build/bench/animation/animation_bench --benchmark_min_time=0.5
#include "scene/animate.h"

#include <benchmark/benchmark.h>

#include <cmath>

namespace {

using namespace flythrough;

constexpr int kNodes = 334;
constexpr int kKeys = 30;

AnimationSampler make_sampler(Interpolation interpolation, int components, int seed) {
  AnimationSampler s;
  s.interpolation = interpolation;
  s.components = components;
  const int per_key = interpolation == Interpolation::CubicSpline ? 3 : 1;
  for (int k = 0; k < kKeys; ++k) {
    s.times.push_back(0.1f * float(k));
    for (int e = 0; e < per_key; ++e)
      for (int c = 0; c < components; ++c)
        s.values.push_back(std::sin(0.37f * float(k + c + seed)) + (c == 3 ? 2.0f : 0.0f));
  }
  return s;
}

Scene make_scene(Interpolation interpolation) {
  Scene scene;
  scene.nodes.resize(kNodes);
  for (int i = 0; i < kNodes; ++i) {
    SceneNode& n = scene.nodes[static_cast<std::size_t>(i)];
    n.reached = true;
    if (i > 0) {
      n.parent = (i - 1) / 4;
      scene.nodes[static_cast<std::size_t>(n.parent)].children.push_back(i);
    }
  }
  scene.root_nodes = {0};
  scene.node_world.assign(kNodes, glm::mat4(1.0f));
  Animation a;
  a.name = "bench";
  for (int i = 0; i < kNodes; ++i) {
    const int base = static_cast<int>(a.samplers.size());
    a.samplers.push_back(make_sampler(interpolation, 3, i));
    a.samplers.push_back(make_sampler(interpolation, 4, i + 1));
    a.samplers.push_back(make_sampler(interpolation, 3, i + 2));
    a.channels.push_back({base, i, AnimationPath::Translation});
    a.channels.push_back({base + 1, i, AnimationPath::Rotation});
    a.channels.push_back({base + 2, i, AnimationPath::Scale});
  }
  a.end_time = 0.1 * (kKeys - 1);
  scene.animations.push_back(std::move(a));
  return scene;
}

void evaluate(benchmark::State& state, Interpolation interpolation) {
  const Scene scene = make_scene(interpolation);
  const AnimationSelection all = all_animations(scene);
  ScenePose pose;
  double t = 0;
  for (auto _ : state) {
    evaluate_pose(scene, all, t, pose);
    benchmark::DoNotOptimize(pose.node_world.data());
    t += 1.0 / 30;  // successive frames: a new interval search each time
  }
  state.counters["channels"] = double(scene.animations[0].channels.size());
}

void BM_PoseLinear(benchmark::State& state) { evaluate(state, Interpolation::Linear); }
void BM_PoseStep(benchmark::State& state) { evaluate(state, Interpolation::Step); }
void BM_PoseCubicSpline(benchmark::State& state) { evaluate(state, Interpolation::CubicSpline); }

BENCHMARK(BM_PoseLinear)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PoseStep)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PoseCubicSpline)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
