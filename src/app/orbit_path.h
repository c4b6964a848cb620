// The automatic path for a scene given without one: a level orbit around the center of its
// bounds, a full turn, looking at the center. Its distance follows the model round the orbit: at
// each knot, the one where the bounding box's projected corners reach `fill` of the half-frame on
// the worst view between its neighbours, so the model never clips and fills most of the limiting
// image dimension from every side (tests/app/orbit_path_test.cpp, tests/app/orbit_coverage.py).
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
  int knots = 24;           // Hermite knots, 15 degrees apart: a constant distance is round to ~1e-6
  double elevation = 0.35;  // camera height above the center, in bounding-sphere radii at sphere fit
  double fill = 0.88;       // largest |NDC| of a box corner on the worst angle (1 = frame edge)
  double aspect = 16.0 / 9; // image width / height it is framed for (render's default 1280x720)
};

PathSpec orbit_path(const Aabb& bounds, const OrbitSettings& settings = {});

}  // namespace flythrough
