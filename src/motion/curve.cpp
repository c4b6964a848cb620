#include "motion/curve.h"

#include "motion/c2_spline.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace flythrough {

double tangent_alpha(TangentRule rule) {
  switch (rule) {
    case TangentRule::CatmullRom: return 0.0;
    case TangentRule::Centripetal: return 0.5;
    case TangentRule::Chordal: return 1.0;
  }
  return 0.0;
}

KnotTangents catmull_rom_tangents(const dvec3& p0, const dvec3& p1, const dvec3& p2, double alpha) {
  const double d01 = std::pow(glm::length(p1 - p0), alpha);
  const double d12 = std::pow(glm::length(p2 - p1), alpha);
  // The tangent of the non-uniform spline in its global knot parameter; each segment rescales it
  // to its own local parameter by its knot interval.
  const dvec3 global = (p1 - p0) / d01 - (p2 - p0) / (d01 + d12) + (p2 - p1) / d12;
  return {d01 * global, d12 * global};
}

namespace {

std::vector<KnotTangents> c1_knot_tangents(std::span<const KnotSpec> knots, double alpha, bool closed) {
  const size_t n = knots.size();
  auto point = [&](long i) -> dvec3 {
    if (closed) return knots[static_cast<size_t>((i % long(n) + long(n)) % long(n))].p;
    if (i < 0) return 2.0 * knots[0].p - knots[1].p;
    if (i >= long(n)) return 2.0 * knots[n - 1].p - knots[n - 2].p;
    return knots[static_cast<size_t>(i)].p;
  };
  std::vector<KnotTangents> tangents(n);
  for (size_t i = 0; i < n; ++i) {
    const long li = static_cast<long>(i);
    KnotTangents t = catmull_rom_tangents(point(li - 1), point(li), point(li + 1), alpha);
    if (knots[i].in) t.in = *knots[i].in;
    if (knots[i].out) t.out = *knots[i].out;
    tangents[i] = t;
  }
  return tangents;
}

}  // namespace

Result<MotionCurve> MotionCurve::from_knots(std::span<const KnotSpec> knots, TangentRule rule, bool closed,
                                            Continuity continuity) {
  const size_t n = knots.size();
  if (n < 2 || (closed && n < 3)) return fail("", "", "MotionCurve: too few knots");
  const double alpha = tangent_alpha(rule);
  const std::vector<KnotTangents> tangents =
      continuity == Continuity::C2 ? c2_knot_tangents(knots, alpha, closed) : c1_knot_tangents(knots, alpha, closed);
  // The C2 system is diagonally dominant for any positive intervals; only overflowing input can break it.
  const auto finite = [](const dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); };
  if (continuity == Continuity::C2) {
    for (const KnotTangents& t : tangents)
      if (!finite(t.in) || !finite(t.out)) return fail("", "", "MotionCurve: C2 spline tangents are not finite");
  }
  std::vector<HermiteSegment> segments;
  const size_t count = closed ? n : n - 1;
  for (size_t i = 0; i < count; ++i) {
    const size_t j = (i + 1) % n;
    segments.push_back({knots[i].p, knots[j].p, tangents[i].out, tangents[j].in});
  }
  return MotionCurve(std::move(segments), closed);
}

Result<MotionCurve> MotionCurve::from_segments(std::vector<HermiteSegment> segments, bool closed) {
  if (segments.empty()) return fail("", "", "MotionCurve: no segments");
  return MotionCurve(std::move(segments), closed);
}

MotionCurve::MotionCurve(std::vector<HermiteSegment> segments, bool closed)
    : segments_(std::move(segments)), closed_(closed) {
  double scale = 0;
  for (const auto& s : segments_)
    for (int k = 0; k < 3; ++k) scale = std::max({scale, std::abs(s.p0[k]), std::abs(s.p1[k])});
  scale_ = scale > 0 ? scale : 1;
}

SegmentPoint MotionCurve::locate(double param) const {
  const double end = param_end();
  if (!(param > 0)) return {0, 0.0};
  if (param >= end) return {segment_count() - 1, 1.0};
  const int i = std::min(static_cast<int>(std::floor(param)), segment_count() - 1);
  return {i, param - i};
}

dvec3 MotionCurve::position(double param) const {
  const auto [i, u] = locate(param);
  return segment(i).position(u);
}

dvec3 MotionCurve::derivative(double param) const {
  const auto [i, u] = locate(param);
  return segment(i).derivative(u);
}

dvec3 MotionCurve::second_derivative(double param) const {
  const auto [i, u] = locate(param);
  return segment(i).second_derivative(u);
}

dvec3 MotionCurve::unit_tangent(double param) const {
  const auto [i, u] = locate(param);
  const HermiteSegment& seg = segment(i);
  const dvec3 d1 = seg.derivative(u);
  const double len1 = glm::length(d1);
  // Relative to the segment's size: below this the first derivative carries no direction.
  const double tiny =
      1e-12 * std::max({glm::length(seg.p1 - seg.p0), glm::length(seg.m0), glm::length(seg.m1), 1e-300});
  if (len1 > tiny) return d1 / len1;
  // Cusp: P'(u) ~ P''(u0) (u - u0), so the direction is +P'' leaving and -P'' arriving. We take the
  // side the segment continues into (leaving, except at the segment's very end).
  const double side = u < 1.0 ? 1.0 : -1.0;
  const dvec3 d2 = seg.second_derivative(u);
  if (glm::length(d2) > tiny) return side * glm::normalize(d2);
  // P' ~ P''' (u - u0)^2 / 2 keeps its sign on both sides.
  const dvec3 d3 = seg.third_derivative();
  if (glm::length(d3) > tiny) return glm::normalize(d3);
  // A segment that does not move at all has no direction; the chord is the only sensible one.
  const dvec3 chord = seg.p1 - seg.p0;
  if (glm::length(chord) > 0) return glm::normalize(chord);
  return dvec3(1, 0, 0);
}

}  // namespace flythrough
