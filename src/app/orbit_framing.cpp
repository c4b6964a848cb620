#include "app/orbit_framing.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_set>

namespace flythrough {
namespace {

constexpr std::uint32_t kSeenFromBothSides = 125;  // the normal code of a double-sided face

// A face normal rounded to steps of 0.5 per component: code (x + 2) * 25 + (y + 2) * 5 + (z + 2).
std::uint32_t normal_code(const dvec3& n) {
  const auto step = [](double c) { return static_cast<std::uint32_t>(std::clamp(std::lround(2 * c), -2L, 2L) + 2); };
  return step(n.x) * 25 + step(n.y) * 5 + step(n.z);
}

dvec3 code_normal(std::uint32_t code) {
  if (code == kSeenFromBothSides) return dvec3(0);
  const dvec3 n(static_cast<double>(code / 25) - 2, static_cast<double>(code / 5 % 5) - 2,
                static_cast<double>(code % 5) - 2);
  return glm::normalize(n);
}

struct Lattice {
  dvec3 origin, cell;
  int grid;
  std::uint64_t key(const dvec3& p, std::uint32_t normal) const {
    std::uint64_t key = 0;
    for (int a = 0; a < 3; ++a) {
      const double f = cell[a] > 0 ? (p[a] - origin[a]) / cell[a] : 0;
      key = key * grid + static_cast<std::uint64_t>(std::clamp(static_cast<int>(f), 0, grid - 1));
    }
    return key * 126 + normal;
  }
  FramingPoint point(std::uint64_t key) const {
    FramingPoint point;
    point.normal = code_normal(static_cast<std::uint32_t>(key % 126));
    key /= 126;
    for (int a = 2; a >= 0; --a, key /= grid)
      point.position[a] = origin[a] + (static_cast<double>(key % grid) + 0.5) * cell[a];
    return point;
  }
};

}  // namespace

std::vector<FramingPoint> framing_points(const Scene& scene, int grid) {
  if (scene.bounds.empty()) return {};
  const dvec3 lo(scene.bounds.min), hi(scene.bounds.max);
  const Lattice lattice{lo, (hi - lo) / static_cast<double>(grid), grid};
  std::unordered_set<std::uint64_t> cells;
  for (const DrawInstance& draw : scene.draws) {
    if (draw.skin >= 0 || !draw.weights.empty()) return {};
    const Primitive& prim = scene.primitives[draw.primitive];
    const bool both_sides = scene.materials[prim.material].double_sided;
    const std::vector<glm::mat4> one{glm::mat4(1.0f)};
    for (const glm::mat4& instance : draw.instances.empty() ? one : draw.instances) {
      const glm::dmat4 world = glm::dmat4(draw.world) * glm::dmat4(instance);
      // The front of a mirrored draw's triangle is the other side of its world-space winding.
      const double front = glm::determinant(world) < 0 ? -1 : 1;
      for (std::size_t i = 0; i + 2 < prim.indices.size(); i += 3) {
        dvec3 v[3];
        for (int k = 0; k < 3; ++k) v[k] = dvec3(world * glm::dvec4(dvec3(prim.positions[prim.indices[i + k]]), 1));
        const dvec3 n = glm::cross(v[1] - v[0], v[2] - v[0]);
        const double length = glm::length(n);
        if (!(length > 0)) continue;  // a degenerate triangle draws nothing
        const std::uint32_t code = both_sides ? kSeenFromBothSides : normal_code(front * n / length);
        for (const dvec3& p : v) cells.insert(lattice.key(p, code));
      }
    }
  }
  // Sorted keys: the same points in the same order on every standard library.
  std::vector<std::uint64_t> keys(cells.begin(), cells.end());
  std::sort(keys.begin(), keys.end());
  std::vector<FramingPoint> points;
  points.reserve(keys.size());
  for (const std::uint64_t key : keys) points.push_back(lattice.point(key));
  return points;
}

OrbitTarget orbit_target(const Scene& scene, const AnimationSelection& playing) {
  if (!playing.empty()) return {animated_bounds(scene, playing), {}};
  return {scene.bounds, framing_points(scene)};
}

}  // namespace flythrough
