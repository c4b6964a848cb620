// A reference arc length to compare the methods of arc_length.h against, computed independently of
// them: its own Gauss-Legendre nodes (Newton on the Legendre recurrence in long double), its own
// Hermite derivative, composite quadrature on equal pieces with long-double sums. Not for motion:
// it is slow to build and large (pieces x segments doubles), and it has no inverse.
//
//   const ReferenceArcLength ref(curve);                  // 16 points on 1024 pieces per segment
//   double error = std::abs(ref.s_at(arc->param_at(s)) - s) / ref.length();
//   const ReferenceArcLength check(curve, kCheckOrder, kCheckPieces);   // its own resolution check
#pragma once

#include "motion/curve.h"

#include <vector>

namespace flythrough {

// 16 points on 1024 pieces: path (d) of docs/arc-length.md has a near-cusp (speed down to 6e-4 of its
// segment maximum) that 64 pieces resolve only to ~1e-13 L; 1024 agree with the 2048-piece check
// (20 points) to ~1e-15 L on every path measured there. Memory: 8 KB per segment.
inline constexpr int kReferenceOrder = 16, kReferencePieces = 1024;
inline constexpr int kCheckOrder = 20, kCheckPieces = 2048;

// Legendre nodes and weights on [-1, 1], computed here rather than by quadrature.h.
struct ReferenceRule {
  std::vector<double> nodes, weights;
};
ReferenceRule reference_rule(int order);

// |dP/du| from the Hermite basis derivatives, not HermiteSegment::derivative.
double reference_speed(const HermiteSegment& segment, double u);

// Composite Gauss-Legendre of `order` points on `pieces` equal pieces per segment; s(param) is the
// sum of the whole pieces before param plus one more rule application on the last partial piece.
class ReferenceArcLength {
 public:
  explicit ReferenceArcLength(const MotionCurve& curve, int order = kReferenceOrder, int pieces = kReferencePieces);

  double length() const { return length_; }
  double s_at(double param) const;  // param clamped into [0, param_end]

 private:
  MotionCurve curve_;
  ReferenceRule rule_;
  int pieces_;
  std::vector<double> cumulative_;  // s at the start of each piece, segment-major
  double length_ = 0;
};

}  // namespace flythrough
