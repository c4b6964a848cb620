// A small valid test path for the viewer's unit tests: five knots in a zigzag, 10 s, as the parser
// returns it (up normalized, everything valid).
//
//   PathEditor editor(zigzag());
//   ViewerState state({.path = zigzag(true, TimingMode::KnotTimes)}, log);
#pragma once

#include "motion/path_spec.h"
#include "pathfile/path_file.h"

#include <variant>
#include <vector>

namespace flythrough {

inline PathSpec zigzag(bool closed = false, TimingMode timing = TimingMode::ArcLength) {
  PathSpec spec;
  spec.duration = 10;
  spec.curve.type = TangentRule::Centripetal;
  spec.curve.closed = closed;
  for (dvec3 p : {dvec3(0, 0, 0), dvec3(4, 1, 0), dvec3(8, 0, 3), dvec3(12, 2, 3), dvec3(14, 0, -2)})
    spec.curve.points.push_back(KnotSpec{p, {}, {}});
  spec.timing.mode = timing;
  if (timing == TimingMode::KnotTimes) {
    spec.timing.times = closed ? std::vector<double>{0, 2, 3.5, 5, 8, 10} : std::vector<double>{0, 2, 3.5, 7, 10};
  }
  // What the parser returns: up stored normalized, everything valid.
  auto parsed = parse_path(write_path_json(spec), "zigzag");
  return parsed->spec;
}

}  // namespace flythrough
