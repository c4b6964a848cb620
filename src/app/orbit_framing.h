// What the automatic orbit frames (src/app/orbit_path.h): the scene's triangles as points, each
// tagged with the side it can be seen from, so that a view is fitted to the geometry it shows and
// not to the box around it (a one-sided wall seen from behind is invisible: the renderer culls it).
//
//   PathSpec orbit = orbit_path(orbit_target(scene, all_animations(scene)));
#pragma once

#include "app/orbit_path.h"
#include "scene/animate.h"
#include "scene/scene.h"

#include <vector>

namespace flythrough {

// The world-space vertices of every drawn triangle in the rest pose, merged onto the centers of a
// grid^3 lattice of cells over the scene's bounds (half a cell, 1/64 of the box at grid 32, is far
// below the frame margin), one point per cell and face direction. A single-sided material's point
// carries its face's normal rounded to one of the 124 directions with components in {-1, -0.5, 0,
// 0.5, 1}; a double-sided one's has none. Empty when a draw is skinned or morphed (its rest
// vertices are not the stored ones): frame the box then.
std::vector<FramingPoint> framing_points(const Scene& scene, int grid = 32);

// What render's and `path orbit`'s orbit frames: the scene's points in its rest pose; with
// animations playing, the box over the animation (sampled), so moving parts stay in the frame.
OrbitTarget orbit_target(const Scene& scene, const AnimationSelection& playing);

}  // namespace flythrough
