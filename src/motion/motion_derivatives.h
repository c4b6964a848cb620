// Motion derivatives of a CameraPath, through the exact arc-length chain rather than finite differences of
// positions: the eye's velocity, acceleration and jerk (p', p'', p''' in time), the camera frame's angular
// velocity and acceleration, the fov rate, and the one-sided limits of all of it at the inner knots and at the
// ease's blend points, where a C1 curve or a piecewise ease lets the acceleration jump. What `flythrough check`
// reports (docs/check.md).
//
//   MotionDerivatives d = motion_derivatives(path, 2.5);             // at t = 2.5 s
//   double g = glm::length(d.acceleration);                         // units / s^2
//   for (const MotionJump& j : knot_jumps(path)) { ... j.acceleration_jump ... }
//
// The chain (arc-length timing): s(t) = L e(t / T) from the ease's closed-form derivatives, u(s) the curve
// parameter from the arc-length inverse, g(u) = |C'(u)|, so du/dt = s' / g and
//   u'' = (s'' - g' u'^2) / g,   u''' = (s''' - g'' u'^3 - 3 g' u' u'') / g,
//   p' = C' u',   p'' = C'' u'^2 + C' u'',   p''' = C''' u'^3 + 3 C'' u' u'' + C' u'''
// (C''' is constant on a cubic segment). Knot-times timing differentiates the monotone cubic u(t) instead.
// Angular velocity w = 1/2 sum_i e_i x e_i' over (forward, up, right): the frames of the orientation modes
// are defined on tables and by fallbacks, so e_i' is a central difference of the exact frames with step
// kFrameStep (error O(h^2): below 1e-6 relative on the closed forms of tests/motion; rounding ~1e-12 / h);
// w' is the central difference of w.
#pragma once

#include "motion/camera_path.h"

#include <string>
#include <vector>

namespace flythrough {

// Which limit at a point where the motion is only C1 (a knot, a blend point of the ease).
enum class Side { Before, After };

// Central-difference step of the frame derivatives, seconds.
inline constexpr double kFrameStep = 1e-4;

struct MotionDerivatives {
  double t = 0;
  dvec3 position{0};
  dvec3 velocity{0};              // units / s
  dvec3 acceleration{0};          // units / s^2
  dvec3 jerk{0};                  // units / s^3
  dvec3 angular_velocity{0};      // rad / s, world axes
  dvec3 angular_acceleration{0};  // rad / s^2
  double fov_rate = 0;            // degrees / s
};

// At time t (clamped into [0, duration]); `side` picks the limit where t sits on a knot or a blend point
// (After by default: the segment that starts there, as MotionCurve::locate does).
MotionDerivatives motion_derivatives(const CameraPath& path, double t, Side side = Side::After);

// The angular velocity alone (rad/s), from frames at t and on `side` only: a one-sided second-order difference.
dvec3 one_sided_angular_velocity(const CameraPath& path, double t, Side side);

// The ease's normalized distance e(tau) and its first three derivatives in tau = t / duration.
struct EaseDerivatives {
  double d1 = 0, d2 = 0, d3 = 0;
};
EaseDerivatives ease_derivatives(const EaseSpec& ease, double tau, Side side = Side::After);

// A point where the acceleration may jump, with the one-sided limits' difference there.
struct MotionJump {
  int knot = -1;     // the knot index (u = knot), or -1 for an ease point
  std::string kind;  // "knot", "ease-start", "ease-blend", "ease-end"
  double time = 0;
  double acceleration_jump = 0;      // |p''(t+) - p''(t-)|, units / s^2 (ends: from or to rest)
  double angular_velocity_jump = 0;  // |w(t+) - w(t-)|, rad / s
};

// The time at which the camera reaches curve parameter `param` (knot-times: the key; arc length: the
// ease inverted by bisection to 1e-12 of the duration).
double time_at_param(const CameraPath& path, double param);

// Every inner knot (closed paths: every knot but the seam's first), in order.
std::vector<MotionJump> knot_jumps(const CameraPath& path);

// The ease's start and end (from and to rest) and blend points (sine-line-sine k1, k2; parabolic t1, t2;
// velocity sample times); none in knot-times timing.
std::vector<MotionJump> ease_jumps(const CameraPath& path);

}  // namespace flythrough
