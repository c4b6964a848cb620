// C2 knot tangents: the interpolating cubic spline through a curve's knots whose acceleration is
// continuous at every inner knot, with the knot spacing of the curve's TangentRule (intervals
// |P[i+1] - P[i]|^alpha). The result is one tangent pair per knot in each segment's local parameter,
// so MotionCurve builds the same Hermite segments as for C1 curves (docs/path-format.md, "continuity").
//
//   std::vector<KnotTangents> t = c2_knot_tangents(spec.curve.points, 0.5, /*closed=*/false);
//   HermiteSegment seg{P[0], P[1], t[0].out, t[1].in};   // segment 0, C2 with segment 1
#pragma once

#include "motion/path_spec.h"

#include <span>
#include <vector>

namespace flythrough {

struct KnotTangents;

// Natural ends (zero second derivative) for an open curve unless the end knot gives its tangent
// (clamped); periodic when closed. An inner knot that gives a tangent (in, out or both) splits the
// spline there: each side ends clamped to the tangent given for that side, natural where none is.
// Needs >= 2 knots (closed: >= 3), consecutive knots distinct (the path parser checks both).
std::vector<KnotTangents> c2_knot_tangents(std::span<const KnotSpec> knots, double alpha, bool closed);

// One C2 run of knots q[0..m] with intervals h[0..m-1] (> 0): dP/dx at each knot, x the knot-spacing
// parameter. start / end: the given dP/dx there (clamped), or null for a natural end.
std::vector<dvec3> c2_open_derivatives(std::span<const dvec3> q, std::span<const double> h, const dvec3* start,
                                       const dvec3* end);
// The periodic run: q[0..n-1] with h[i] from q[i] to q[(i + 1) % n]; n >= 3.
std::vector<dvec3> c2_periodic_derivatives(std::span<const dvec3> q, std::span<const double> h);

}  // namespace flythrough
