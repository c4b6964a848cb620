// Small builders shared by the motion tests.
#pragma once

#include "motion/camera_path.h"
#include "motion/path_spec.h"

#include <glm/geometric.hpp>

#include <ostream>
#include <vector>

// In glm's namespace so that gtest finds it by argument-dependent lookup.
namespace glm {
inline std::ostream& operator<<(std::ostream& os, const dvec3& v) {
  return os << "(" << v.x << ", " << v.y << ", " << v.z << ")";
}
}  // namespace glm

namespace flythrough {

inline KnotSpec knot(double x, double y, double z) { return KnotSpec{{x, y, z}, {}, {}}; }

inline PathSpec path_through(std::vector<dvec3> points, double duration = 10, bool closed = false) {
  PathSpec spec;
  spec.duration = duration;
  spec.curve.closed = closed;
  for (const auto& p : points) spec.curve.points.push_back(KnotSpec{p, {}, {}});
  return spec;
}

// Knots on a helix of radius r and pitch per turn, `per_turn` knots per turn.
inline std::vector<dvec3> helix_points(double r, double pitch, int per_turn, int turns) {
  std::vector<dvec3> points;
  for (int i = 0; i <= per_turn * turns; ++i) {
    const double a = 2 * 3.14159265358979323846 * i / per_turn;
    points.push_back({r * std::cos(a), pitch * i / per_turn, r * std::sin(a)});
  }
  return points;
}

}  // namespace flythrough
