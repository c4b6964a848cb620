// The automatic path for a scene given without one: a level orbit around the center of its
// bounds, a full turn, looking at the center, far enough that the bounds fill the view.
//
//   PathSpec spec = orbit_path(scene.bounds);   // `flythrough path orbit SCENE` prints it
#pragma once

#include "motion/path_spec.h"
#include "scene/scene.h"

namespace flythrough {

struct OrbitSettings {
  double duration = 12;  // seconds for the full turn
  double fps = 30;
  double fov_deg = 50;
  int knots = 8;            // Hermite knots on the circle; tangents make it round to ~1e-4
  double elevation = 0.35;  // camera height above the center, in bounding-sphere radii
  double margin = 1.15;     // distance beyond the one that exactly fits the bounding sphere
};

PathSpec orbit_path(const Aabb& bounds, const OrbitSettings& settings = {});

}  // namespace flythrough
