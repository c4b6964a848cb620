// Camera math for drawing a scene: the view matrix of a camera pose, perspective projections,
// near/far clip planes chosen from the scene's bounds so that neither a large terrain nor a small
// model clips or z-fights, and the view frustum's planes for culling boxes. Pure math in double
// precision, no GL.
//
//   flythrough::ViewCamera camera{.position = {0, 2, 10}, .forward = {0, 0, -1}, .fov_y_deg = 50};
//   flythrough::ClipPlanes clip = flythrough::clip_planes(scene.bounds, camera, {.aspect = 16.0 / 9});
//   glm::dmat4 view_projection =
//       flythrough::projection_matrix(camera.fov_y_deg, 16.0 / 9, clip) * flythrough::view_matrix(camera);
//   flythrough::FrustumPlanes frustum = flythrough::frustum_planes(view_projection);
//   if (flythrough::box_outside_frustum(frustum, draw_bounds)) { /* skip the draw */ }
#pragma once

#include "scene/scene.h"

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <array>
#include <limits>

namespace flythrough {

// A pinhole camera pose in world space. `forward` and `up` need not be unit length or orthogonal;
// up only picks the roll (it is made orthogonal to forward), and when it is parallel to forward
// another axis is used (see view_matrix).
struct ViewCamera {
  glm::dvec3 position{0.0};
  glm::dvec3 forward{0.0, 0.0, -1.0};
  glm::dvec3 up{0.0, 1.0, 0.0};
  double fov_y_deg = 60.0;  // vertical field of view, degrees, in (0, 180)
};

// Distances along the view direction (eye-space -z) of the near and far planes, 0 < near < far.
struct ClipPlanes {
  double near_plane = 0.1;
  double far_plane = 1000.0;
};

// Far / near of a 24-bit fixed-point depth buffer with the standard OpenGL projection: at the far
// plane one depth step is about far * ratio / 2^24 = 0.06 % of the distance, which keeps coplanar-ish
// surfaces 1 m apart distinct at 1.6 km.
inline constexpr double kDepth24FarOverNear = 1.0e4;
// Far / near with reversed-Z (depth 1 at near, 0 at far) into a 32-bit float depth buffer: the float
// exponent cancels the 1/z of perspective, so precision stays about 2^-23 relative over the whole
// range; 1e6 keeps a 1 cm near plane with a 10 km far plane.
inline constexpr double kReversedZFarOverNear = 1.0e6;

struct ClipPlaneOptions {
  // Upper bound on far / near, from the depth buffer's precision (see the constants above).
  double max_far_over_near = kDepth24FarOverNear;
  // far = (largest eye depth of a bounds corner) * far_margin; > 1 so rounding never clips the
  // farthest corner.
  double far_margin = 1.01;
  // near = (smallest eye depth of a bounds corner) * near_margin when the whole box is in front of
  // the eye; < 1 for the same reason.
  double near_margin = 0.9;
};

// Near and far planes that contain `scene_bounds` as seen from `camera`, with as much depth
// precision as possible. Works on eye depths d(p) = dot(p - eye, forward) of the 8 box corners, which
// bound the depth of every point inside (depth is linear, so its extremes over a box are at corners):
//   far  = max d * far_margin;
//   near = max(far / max_far_over_near, min d * near_margin)   (the second term only when min d > 0,
//          i.e. the box lies wholly in front of the eye; inside it or beside it, the ratio decides).
// So a camera inside a huge terrain gets near = far / ratio, a far-away or small model gets tight
// planes around it, and far / near never exceeds the depth buffer's ratio. Degenerate cases give
// valid planes too: empty bounds (nothing to draw) give near 0.1, far 1000; bounds wholly behind the
// eye (max d <= 0, nothing visible) give far = distance to the farthest corner * far_margin (1 when
// that is 0) and near = far / max_far_over_near. Option values out of range (ratio <= 1, far_margin
// < 1, near_margin outside (0, 1]) mean their defaults.
ClipPlanes clip_planes(const Aabb& scene_bounds, const ViewCamera& camera, const ClipPlaneOptions& options = {});

// World-to-eye matrix, right-handed: the camera at the origin looking down -Z with +Y up (OpenGL).
// forward and up are normalized and orthogonalized (up keeps only its part perpendicular to
// forward); if up is (nearly) parallel to forward, world +Y, else +Z, stands in for it. A zero
// forward looks down world -Z.
glm::dmat4 view_matrix(const ViewCamera& camera);

// OpenGL perspective projection (clip-space z in [-w, w]: depth -1 at near, +1 at far), for a
// vertical field of view in degrees and aspect = width / height:
//   [ f/aspect 0  0            0           ]
//   [ 0        f  0            0           ]     f = 1 / tan(fov_y / 2),  n, f_ = near, far
//   [ 0        0  (f_+n)/(n-f_) 2 f_ n/(n-f_) ]
//   [ 0        0  -1           0           ]
glm::dmat4 projection_matrix(double fov_y_deg, double aspect, ClipPlanes clip);

// Reversed-Z projection for glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE): depth 1 at near, 0 at far,
// third row [0 0 n/(f_-n) f_ n/(f_-n)]; draw with a GL_GREATER depth test and clear depth to 0.
glm::dmat4 projection_matrix_reversed_z(double fov_y_deg, double aspect, ClipPlanes clip);

// An axis-aligned box in double precision (world bounds of draws far from the origin keep their
// precision); default-made it is empty and add() grows it.
struct DoubleAabb {
  glm::dvec3 min{std::numeric_limits<double>::max()};
  glm::dvec3 max{-std::numeric_limits<double>::max()};
  bool empty() const { return min.x > max.x; }
  void add(const glm::dvec3& p);
};

// The six planes (a, b, c, d), with a x + b y + c z + d >= 0 inside, of the frustum of a clip matrix
// (projection * view): left, right, bottom, top, near, far (Gribb and Hartmann's row sums).
using FrustumPlanes = std::array<glm::dvec4, 6>;
FrustumPlanes frustum_planes(const glm::dmat4& clip);

// True when `box` lies wholly outside one of the planes (tested at the corner farthest inside it):
// conservative, a box near a frustum corner may be kept although it is outside.
bool box_outside_frustum(const FrustumPlanes& planes, const DoubleAabb& box);

// Distance from `p` to the box corner farthest from it.
double farthest_corner_distance(const DoubleAabb& box, const glm::dvec3& p);

}  // namespace flythrough
