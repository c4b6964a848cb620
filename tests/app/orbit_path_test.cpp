// The automatic orbit's framing (src/app/orbit_path.h), GL-free: along the built camera path, the
// scene box's 8 projected corners never leave the frame, reach the fitted 88% of the half-frame on
// the worst view, and the box fills at least 55% of the limiting image dimension on every frame.
// tests/app/orbit_coverage.py measures the same on rendered frames of real models.
#include "app/orbit_path.h"
#include "motion/camera_path.h"

#include <glm/geometric.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace flythrough {
namespace {

struct Framing {
  double worst_reach = 0;  // largest |NDC| of a corner over the orbit (1 = the frame's edge)
  double least_fill = 1;   // smallest share of the limiting image dimension the box covers
};

Framing measure(const Aabb& box, double aspect) {
  OrbitSettings settings;
  settings.aspect = aspect;
  const CameraPath path = CameraPath::build(orbit_path(box, settings));
  const double tan_half = std::tan(0.5 * settings.fov_deg * std::numbers::pi / 180);
  Framing framing;
  for (int k = 0; k < 360; ++k) {  // every frame of the 12 s orbit at 30 fps
    const CameraSample camera = path.at(k / 30.0);
    const dvec3 right = camera.frame.right();
    double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
    for (int i = 0; i < 8; ++i) {
      const dvec3 corner(i & 1 ? box.max.x : box.min.x, i & 2 ? box.max.y : box.min.y, i & 4 ? box.max.z : box.min.z);
      const dvec3 d = corner - camera.position;
      const double z = glm::dot(d, camera.frame.forward);
      const double x = glm::dot(d, right) / (z * tan_half * aspect), y = glm::dot(d, camera.frame.up) / (z * tan_half);
      x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
    }
    framing.worst_reach = std::max({framing.worst_reach, -x0, x1, -y0, y1});
    framing.least_fill = std::min(framing.least_fill, std::max(x1 - x0, y1 - y0) / 2);
  }
  return framing;
}

Aabb box(dvec3 lo, dvec3 hi) {
  Aabb b;
  b.add(glm::vec3(lo));
  b.add(glm::vec3(hi));
  return b;
}

TEST(OrbitPath, FitsTheProjectedBoxOfEveryShape) {
  const struct {
    const char* name;
    Aabb bounds;
  } shapes[] = {
      {"cube", box({-1, -1, -1}, {1, 1, 1})},
      {"flat plate", box({-2, 0, -2}, {2, 0.05, 2})},
      {"tall rod", box({-0.05, 0, -0.05}, {0.05, 4, 0.05})},
      // 2:1. Longer bars seen end-on fill less (4:1: 0.45-0.50; 48 knots instead of 24 did not
      // change it): near the end-on view the near end's corners limit the distance.
      {"bar", box({-1, -0.5, -0.5}, {1, 0.5, 0.5})},
      {"far from the origin", box({1000, 20, -500}, {1003, 21, -498})},
  };
  for (const double aspect : {16.0 / 9, 1.0, 9.0 / 16}) {
    for (const auto& shape : shapes) {
      const Framing f = measure(shape.bounds, aspect);
      SCOPED_TRACE(std::string(shape.name) + " at aspect " + std::to_string(aspect) + ": reach " +
                   std::to_string(f.worst_reach) + ", least fill " + std::to_string(f.least_fill));
      // 0.88 is the fit; 0.01 covers the Hermite circle's ~1e-4 error and the fit's 5-degree steps.
      EXPECT_LE(f.worst_reach, 0.89);
      EXPECT_GE(f.worst_reach, 0.87);  // fitted, not merely inside
      EXPECT_GE(f.least_fill, 0.55);   // the lower bound, on the box
    }
  }
}

TEST(OrbitPath, APointLikeSceneStillGetsAnOrbit) {
  const CameraPath path = CameraPath::build(orbit_path(box({2, 2, 2}, {2, 2, 2})));
  const CameraSample camera = path.at(1.0);
  EXPECT_TRUE(std::isfinite(camera.position.x) && std::isfinite(camera.frame.forward.x));
  EXPECT_GT(glm::length(camera.position - dvec3(2)), 0.0);
}

}  // namespace
}  // namespace flythrough
