// The automatic path for a scene given without one: a level orbit around the center of its
// bounds, a full turn. At each knot the camera is aimed at the middle of what it sees (the
// projected extent of the scene's visible points, not the center of its box) and set at the
// distance where those points reach `fill` of the half-frame on the worst view between the knot's
// neighbours, so the model fills most of the limiting image dimension from every side and never
// clips (tests/app/orbit_path_test.cpp, tests/app/orbit_coverage.py). The aims are keyed
// rotations (orientation mode "keyed", slerped between knots): a long row of objects seen end-on
// is centered on its near end instead of hanging below the middle of the frame.
//
//   PathSpec spec = orbit_path({scene.bounds, framing_points(scene)});  // `flythrough path orbit SCENE`
#pragma once

#include "motion/path_spec.h"
#include "scene/scene.h"

#include <vector>

namespace flythrough {

struct OrbitSettings {
  double duration = 12;  // seconds for the full turn
  double fps = kDefaultFps;
  double fov_deg = 50;
  int knots = 36;            // Hermite knots, 10 degrees apart: slerped aims between them stay within ~5% of centered
  double elevation = 0.35;   // camera height above the center, in bounding-sphere radii at sphere fit
  double fill = 0.8;         // largest |NDC| of a visible point on the worst view (1 = frame edge)
  double aspect = 16.0 / 9;  // image width / height it is framed for (render's default 1280x720)
};

// A point the orbit must keep in the frame. A zero normal: seen from every side; else seen only
// from the side the unit normal points to (a culled back face does not count).
struct FramingPoint {
  dvec3 position{0};
  dvec3 normal{0};
};

struct OrbitTarget {
  Aabb bounds;                       // sets the orbit's center, radius and height
  std::vector<FramingPoint> points;  // what is framed; empty: the box's 8 corners, seen from everywhere
};

PathSpec orbit_path(const OrbitTarget& target, const OrbitSettings& settings = {});
inline PathSpec orbit_path(const Aabb& bounds, const OrbitSettings& settings = {}) {
  return orbit_path(OrbitTarget{bounds, {}}, settings);
}

}  // namespace flythrough
