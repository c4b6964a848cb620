// Arc length s(param) of a MotionCurve and its inverse param(s), by every method the lecture notes
// describe, each with an explicit accuracy or sample count. Tables are immutable values built once.
//
//   auto arc = make_arc_length(curve);                 // the exact default (adaptive Gauss)
//   double L = arc->length();
//   double param = arc->param_at(0.5 * L);             // halfway along the path in distance
//
// Methods:
//   ChordTable     forward differencing: chord sums at `chord_samples` uniform params over the whole
//                  curve, looked up by rounding or by linear interpolation (the notes' two lookups).
//   AdaptiveChord  chords refined where length(a, m) + length(m, b) differs from length(a, b), or
//                  where length(a, m) differs from half of it, by more than chord_tolerance
//                  (relative to the segment length); linear lookups.
//   Gauss          fixed-order Gauss-Legendre on `gauss_intervals` equal intervals per segment.
//   AdaptiveGauss  error-controlled Gauss-Legendre per segment (default): intervals aligned to the
//                  knots, refined until halving changes an interval's length by < tolerance.
// Gauss and AdaptiveGauss evaluate s inside an interval by quadrature and invert with `root_finder`
// to |s(param(s)) - s| <= inverse_tolerance * L. The chord tables interpolate both ways.
#pragma once

#include "motion/arc_length_settings.h"
#include "motion/curve.h"
#include "motion/root_finding.h"

#include <memory>
#include <string>
#include <vector>

namespace flythrough {

class ArcLength {
 public:
  virtual ~ArcLength() = default;
  virtual double length() const = 0;
  // Arc length from param 0 to param (clamped into [0, param_end]).
  virtual double s_at(double param) const = 0;
  // The param whose arc length is s (clamped into [0, length()]).
  virtual double param_at(double s) const = 0;
  // Entries in the table (breakpoints): the memory the method costs.
  virtual size_t table_size() const = 0;
};

std::unique_ptr<const ArcLength> make_arc_length(const MotionCurve& curve, const ArcLengthSettings& settings = {});

// Names used by the CLI, benchmarks and docs: "chord-table", "adaptive-chord", "gauss",
// "adaptive-gauss"; "bisection", "newton", "secant", "newton-bisection".
std::string to_string(ArcLengthMethod method);
std::string to_string(RootFinder finder);

// Speed |dP/du| of a segment, the arc-length integrand.
double segment_speed(const HermiteSegment& segment, double u);

}  // namespace flythrough
