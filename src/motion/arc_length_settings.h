// ArcLengthSettings: which arc-length method a path uses and its accuracy or sample count (the
// methods are described in arc_length.h). Plain data, kept apart from arc_length.h so PathSpec
// (path_spec.h) can carry a path file's "arc_length" choice without the curve types.
//
//   ArcLengthSettings three_js;                     // three.js's getPointAt scheme
//   three_js.method = ArcLengthMethod::ChordTable;  // chord_samples 200, lookup linear
//   auto arc = make_arc_length(curve, three_js);    // arc_length.h
#pragma once

#include "motion/root_finding.h"

namespace flythrough {

enum class ArcLengthMethod { ChordTable, AdaptiveChord, Gauss, AdaptiveGauss };
enum class TableLookup { Round, Linear };

struct ArcLengthSettings {
  ArcLengthMethod method = ArcLengthMethod::AdaptiveGauss;
  // ChordTable
  int chord_samples = 200;  // table intervals over the whole curve (the peers' typical 200)
  TableLookup lookup = TableLookup::Linear;
  // AdaptiveChord
  double chord_tolerance = 1e-6;  // allowed chord-sum change on halving, relative to the segment
  int chord_max_depth = 24;
  // Gauss, AdaptiveGauss
  int gauss_order = 8;       // points per interval (exact for degree-15 polynomials)
  int gauss_intervals = 1;   // Gauss: equal intervals per segment
  double tolerance = 1e-13;  // AdaptiveGauss: relative error per segment
  int max_depth = 40;        // AdaptiveGauss: halvings of a segment
  RootFinder root_finder = RootFinder::NewtonBisection;
  double inverse_tolerance = 1e-12;  // |s(param(s)) - s| <= this * L
  int max_iterations = 100;          // root-finder iterations per inverse
};

}  // namespace flythrough
