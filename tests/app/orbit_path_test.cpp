// The automatic orbit's framing (src/app/orbit_path.h), GL-free: along the built camera path (every
// frame, keyed aims slerped between knots), the visible points never leave the frame, reach about
// the fitted 80% of the half-frame, and fill at least 55% of the limiting image dimension.
// tests/app/orbit_coverage.py measures the same on rendered frames of real models.
#include "app/orbit_path.h"
#include "motion/camera_path.h"

#include <glm/geometric.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

namespace flythrough {
namespace {

struct Framing {
  double worst_reach = 0;  // largest |NDC| of a visible point over the orbit (1 = the frame's edge)
  double least_fill = 1;   // smallest share of the limiting image dimension the visible points cover
  double least_distance = 1e300, most_distance = 0;  // eye to the box center
};

std::vector<FramingPoint> corners(dvec3 lo, dvec3 hi) {
  std::vector<FramingPoint> points;
  for (int i = 0; i < 8; ++i)
    points.push_back({dvec3(i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z), dvec3(0)});
  return points;
}

Aabb box_of(const std::vector<FramingPoint>& points) {
  Aabb b;
  for (const FramingPoint& p : points) b.add(glm::vec3(p.position));
  return b;
}

// Every frame of the 12 s orbit at 30 fps, seen as the renderer would: one-sided points only from
// their front.
Framing measure(const std::vector<FramingPoint>& points, double aspect, std::vector<double>* distances = nullptr) {
  OrbitSettings settings;
  settings.aspect = aspect;
  const Aabb bounds = box_of(points);
  const CameraPath path = CameraPath::build(orbit_path(OrbitTarget{bounds, points}, settings)).value();
  const double tan_half = std::tan(0.5 * settings.fov_deg * std::numbers::pi / 180);
  Framing framing;
  for (int k = 0; k < 360; ++k) {
    const CameraSample camera = path.at(k / 30.0);
    const dvec3 right = camera.frame.right();
    double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
    for (const FramingPoint& p : points) {
      if (p.normal != dvec3(0) && glm::dot(camera.position - p.position, p.normal) <= 0) continue;
      const dvec3 d = p.position - camera.position;
      const double z = glm::dot(d, camera.frame.forward);
      const double x = glm::dot(d, right) / (z * tan_half * aspect), y = glm::dot(d, camera.frame.up) / (z * tan_half);
      x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
    }
    framing.worst_reach = std::max({framing.worst_reach, -x0, x1, -y0, y1});
    framing.least_fill = std::min(framing.least_fill, std::max(x1 - x0, y1 - y0) / 2);
    const double distance = glm::length(camera.position - dvec3(bounds.center()));
    if (distances) distances->push_back(distance);
  }
  return framing;
}

TEST(OrbitPath, FitsTheVisiblePointsOfEveryShape) {
  const struct {
    const char* name;
    std::vector<FramingPoint> points;
  } shapes[] = {
      {"cube", corners({-1, -1, -1}, {1, 1, 1})},
      {"flat plate", corners({-2, 0, -2}, {2, 0.05, 2})},
      {"tall rod", corners({-0.05, 0, -0.05}, {0.05, 4, 0.05})},
      {"bar 2:1", corners({-1, -0.5, -0.5}, {1, 0.5, 0.5})},
      // 4:1 seen end-on filled 0.45-0.50 when the camera looked at the box center: the near end
      // hung below the middle of the frame. Aimed at the middle of the projection it is centered.
      {"bar 4:1", corners({-2, -0.5, -0.5}, {2, 0.5, 0.5})},
      {"far from the origin", corners({1000, 20, -500}, {1003, 21, -498})},
  };
  for (const double aspect : {16.0 / 9, 1.0, 9.0 / 16}) {
    for (const auto& shape : shapes) {
      const Framing f = measure(shape.points, aspect);
      SCOPED_TRACE(std::string(shape.name) + " at aspect " + std::to_string(aspect) + ": reach " +
                   std::to_string(f.worst_reach) + ", least fill " + std::to_string(f.least_fill));
      // 0.8 is the fit, on every view the path shows between knots as well (checked there and the
      // knots moved back); 0.9 allows for the views between the 8 checked per interval.
      EXPECT_LE(f.worst_reach, 0.9);
      EXPECT_GE(f.worst_reach, 0.78);  // fitted, not merely inside
      EXPECT_GE(f.least_fill, 0.55);   // the lower bound, on every frame
    }
  }
}

TEST(OrbitPath, AOneSidedWallSeenFromBehindIsNotFramed) {
  // A 0.5 cube (seen from everywhere) in front of a wide wall facing +Z: from the front the wall
  // is in view and sets the distance; from behind it is culled and only the cube is framed, so the
  // camera comes much nearer (the cube's fill, not the wall's box, is what the frame shows).
  std::vector<FramingPoint> points = corners({-0.25, -0.25, -0.25}, {0.25, 0.25, 0.25});
  for (const FramingPoint& p : corners({-3, -1, -1}, {3, 1, -1})) points.push_back({p.position, dvec3(0, 0, 1)});
  std::vector<double> distances;
  const Framing f = measure(points, 16.0 / 9, &distances);
  SCOPED_TRACE("front distance " + std::to_string(distances[0]) + ", back " + std::to_string(distances[180]) +
               ", least fill " + std::to_string(f.least_fill) + ", reach " + std::to_string(f.worst_reach));
  EXPECT_LT(distances[180], 0.5 * distances[0]);  // the cube alone is 1/12 of the wall's width
  EXPECT_LE(f.worst_reach, 0.9);
  // Where the wall turns away the camera is still as far as the wall needed (the distance cannot
  // jump), so the cube alone fills about its share of the wall's width then: 0.5 / 6 * 0.8 ~ 0.07.
  EXPECT_GE(f.least_fill, 0.05);
}

TEST(OrbitPath, APointLikeSceneStillGetsAnOrbit) {
  Aabb point;
  point.add(glm::vec3(2));
  const CameraPath path = CameraPath::build(orbit_path(point)).value();
  const CameraSample camera = path.at(1.0);
  EXPECT_TRUE(std::isfinite(camera.position.x) && std::isfinite(camera.frame.forward.x));
  EXPECT_GT(glm::length(camera.position - dvec3(2)), 0.0);
}

}  // namespace
}  // namespace flythrough
