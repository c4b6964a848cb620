// MotionCurve: the camera's path in space, a chain of cubic Hermite segments between consecutive
// knots (closed: also last to first). The global parameter `param` runs from 0 to segment_count();
// segment i covers [i, i + 1] with its own local parameter u = param - i.
//
//   Result<MotionCurve> curve = MotionCurve::from_knots(spec.points, TangentRule::Centripetal, /*closed=*/false);
//   dvec3 p = curve->position(1.5);   // halfway (in u) along the second segment
#pragma once

#include "base/error.h"
#include "motion/hermite.h"
#include "motion/path_spec.h"

#include <span>
#include <vector>

namespace flythrough {

// Where a global parameter falls: segment index and local parameter u in [0, 1].
struct SegmentPoint {
  int index = 0;
  double u = 0;
};

class MotionCurve {
 public:
  // Tangents not given by a knot come from the Catmull-Rom family picked by `rule`; open ends use
  // the phantom points 2 P0 - P1 and 2 P[n-1] - P[n-2]. Needs >= 2 knots (closed: >= 3) and no
  // consecutive duplicates: callers validate (the path parser does); too few knots is an Error.
  // Continuity::C2 takes the tangents of the C2 spline with the rule's knot spacing (c2_spline.h).
  static Result<MotionCurve> from_knots(std::span<const KnotSpec> knots, TangentRule rule, bool closed,
                                        Continuity continuity = Continuity::C1);
  // The segments as given; none is an Error.
  static Result<MotionCurve> from_segments(std::vector<HermiteSegment> segments, bool closed);

  int segment_count() const { return static_cast<int>(segments_.size()); }
  const HermiteSegment& segment(int i) const { return segments_[static_cast<size_t>(i)]; }
  const std::vector<HermiteSegment>& segments() const { return segments_; }
  bool closed() const { return closed_; }
  double param_end() const { return static_cast<double>(segments_.size()); }

  // Clamps param into [0, param_end()]; an integer param i < count starts segment i.
  SegmentPoint locate(double param) const;

  dvec3 position(double param) const;
  dvec3 derivative(double param) const;  // dP/dparam (= dP/du of the segment)
  dvec3 second_derivative(double param) const;
  // Unit tangent; at a cusp (P' = 0) the limit direction of the tangent, from P'' or P'''.
  dvec3 unit_tangent(double param) const;

  // Largest coordinate magnitude of the knots: the scale that relative tolerances refer to.
  double scale() const { return scale_; }

 private:
  MotionCurve(std::vector<HermiteSegment> segments, bool closed);  // segments not empty

  std::vector<HermiteSegment> segments_;
  bool closed_ = false;
  double scale_ = 1;
};

// Tangents of the Catmull-Rom family at knot P1 of the span P0, P1, P2 (Barry-Goldman form):
// the arriving tangent (for the segment P0 -> P1) and the leaving one (for P1 -> P2), each in its
// segment's local parameter. alpha = 0 (uniform), 0.5 (centripetal), 1 (chordal).
struct KnotTangents {
  dvec3 in{0}, out{0};
};
KnotTangents catmull_rom_tangents(const dvec3& p0, const dvec3& p1, const dvec3& p2, double alpha);

// The knot-interval exponent of each rule: 0, 0.5, 1.
double tangent_alpha(TangentRule rule);

}  // namespace flythrough
