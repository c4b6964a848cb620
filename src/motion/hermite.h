// HermiteSegment: one cubic Hermite piece P(u), u in [0, 1], from p0 to p1 with tangents m0, m1
// (dP/du at u = 0 and u = 1). The building block of MotionCurve.
//
//   HermiteSegment seg{{0, 0, 0}, {1, 0, 0}, {1, 0, 0}, {1, 0, 0}};
//   dvec3 mid = seg.position(0.5);   // (0.5, 0, 0): a straight line at unit speed
#pragma once

#include <glm/vec3.hpp>

namespace flythrough {

using dvec3 = glm::dvec3;

struct HermiteSegment {
  dvec3 p0{0}, p1{0};  // end points
  dvec3 m0{0}, m1{0};  // dP/du at u = 0 and u = 1

  // Power-basis coefficients: P(u) = a u^3 + b u^2 + c u + d.
  dvec3 a() const { return 2.0 * p0 - 2.0 * p1 + m0 + m1; }
  dvec3 b() const { return -3.0 * p0 + 3.0 * p1 - 2.0 * m0 - m1; }

  dvec3 position(double u) const {
    const double u2 = u * u, u3 = u2 * u;
    return (2 * u3 - 3 * u2 + 1) * p0 + (u3 - 2 * u2 + u) * m0 + (-2 * u3 + 3 * u2) * p1 + (u3 - u2) * m1;
  }
  dvec3 derivative(double u) const { return (3 * u * u) * a() + (2 * u) * b() + m0; }
  dvec3 second_derivative(double u) const { return (6 * u) * a() + 2.0 * b(); }
  dvec3 third_derivative() const { return 6.0 * a(); }
};

}  // namespace flythrough
