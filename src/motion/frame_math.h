// The vector steps that camera frames are built from, shared by Orientation (frames.h) and by the
// tests' reference frame table: the frame type, orthonormalization, the Frenet up, one
// double-reflection transport step and the roll curve. Pure functions of their arguments.
//
//   CameraFrame f = orthonormal(curve.unit_tangent(param), dvec3(0, 1, 0));
//   std::optional<dvec3> up = frenet_up(curve, param, 1e-9);   // nullopt on a straight span
//   CameraFrame g = rmf_step(curve, f, param, next_param, 1e-9);
#pragma once

#include "motion/curve.h"
#include "motion/monotone_cubic.h"
#include "motion/path_spec.h"

#include <optional>
#include <vector>

namespace flythrough {

struct CameraFrame {
  dvec3 forward{0, 0, -1};
  dvec3 up{0, 1, 0};
  dvec3 right() const;
};

// Rotates v about the unit axis by angle (radians), right-handed (Rodrigues).
dvec3 rotate_about(const dvec3& v, const dvec3& axis, double angle);

// v made perpendicular to unit n and normalized; nullopt when v is parallel to n (|sin| <= tol).
std::optional<dvec3> perpendicular_unit(const dvec3& v, const dvec3& n, double tolerance);

// Signed angle from a to b about unit axis n (both projected onto the plane normal to n).
double signed_angle(const dvec3& a, const dvec3& b, const dvec3& n);

// The up of the first frame when world up is unusable: +Z, or +X if forward is along Z.
dvec3 first_frame_up(const dvec3& forward, double tolerance);

// The notes' v = w x (P' x P''), normalized; nullopt where P' and P'' are parallel or P'' = 0.
std::optional<dvec3> frenet_up(const MotionCurve& curve, double param, double tolerance);

// Makes (forward, up) orthonormal to rounding: the contract callers rely on. The result's forward
// is exactly glm::normalize(forward).
CameraFrame orthonormal(const dvec3& forward, const dvec3& up);

// One double-reflection step (Wang, Juttler, Zheng, Liu 2008): the frame `from` at curve
// parameter from_param carried to param.
CameraFrame rmf_step(const MotionCurve& curve, const CameraFrame& from, double from_param, double param,
                     double tolerance);

// Roll keys in degrees over time as a curve in radians; nullopt when the path has no roll.
std::optional<MonotoneCubic> roll_curve(const std::vector<ScalarKey>& keys);

// The frame rolled by angle radians: positive turns up toward the camera's right.
CameraFrame rolled(const CameraFrame& frame, double angle);

}  // namespace flythrough
