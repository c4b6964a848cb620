// The automatic orbit of a box whose float size and center overflow (corners near +-3e38): every knot,
// tangent and the center stay finite, and CameraPath builds from it (issue 13: it printed `null`).
// Scenes that large are refused by the loader; orbit_path takes any box, so it must not make NaN.
#include "app/orbit_path.h"

#include "motion/camera_path.h"

#include <gtest/gtest.h>

#include <cmath>

namespace flythrough {
namespace {

bool finite(const dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

TEST(OrbitOverflow, HugeFiniteBoxGivesAFiniteOrbit) {
  Aabb box;
  box.add(glm::vec3(-3e38f));
  box.add(glm::vec3(3e38f));
  ASSERT_FALSE(std::isfinite(box.size().x)) << "the float size must overflow for this test to mean anything";
  const PathSpec spec = orbit_path(box);
  EXPECT_TRUE(finite(spec.orientation.center));
  for (const KnotSpec& k : spec.curve.points) {
    EXPECT_TRUE(finite(k.p));
    EXPECT_TRUE(k.out && finite(*k.out));
  }
  const CameraPath path = CameraPath::build(spec).value();
  EXPECT_TRUE(std::isfinite(path.length()));
  EXPECT_TRUE(finite(path.at(0.5 * path.duration()).position));
}

TEST(OrbitOverflow, NonFiniteKnotsAreRefusedBeforeTheArcLengthBuild) {
  PathSpec spec = orbit_path(Aabb{});
  spec.curve.points[1].p.x = std::nan("");
  const Result<CameraPath> path = CameraPath::build(spec);
  ASSERT_FALSE(path);
  EXPECT_EQ(path.error().what, "CameraPath: a knot or tangent is not finite");
}

}  // namespace
}  // namespace flythrough
