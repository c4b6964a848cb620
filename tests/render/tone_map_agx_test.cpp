// AgX in tone_map.h (the C++ twin of shaders/tone_map.glsl's agx()) on the grey axis, where its
// matrices cancel (each row of the Rec.2020, inset and outset matrices sums to 1) and it reduces to
// the sigmoid polynomial of the log2 encoding, computed here independently in double.
#include "render/tone_map.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace flythrough {
namespace {

double agx_grey(double x) {
  const double t = std::clamp((std::log2(x) + 12.47393) / (4.026069 + 12.47393), 0.0, 1.0);
  const double p = 15.5 * std::pow(t, 6) - 40.14 * std::pow(t, 5) + 31.96 * std::pow(t, 4) - 6.868 * std::pow(t, 3) +
                   0.4298 * t * t + 0.1191 * t - 0.00232;
  return std::clamp(std::pow(std::max(p, 0.0), 2.2), 0.0, 1.0);
}

// Tolerance 2e-3: the 4-digit Rec.2020 matrices' rows sum to 1 within 1e-4, float rounding.
TEST(ToneMapAgx, GreyFollowsTheSigmoidOfTheLogEncoding) {
  for (double x : {0.001, 0.01, 0.05, 0.18, 0.5, 1.0, 2.0, 8.0}) {
    const glm::vec3 out = tone_map_agx(glm::vec3(float(x)));
    EXPECT_NEAR(out.x, agx_grey(x), 2e-3) << x;
    EXPECT_NEAR(out.y, out.x, 2e-3) << x;
    EXPECT_NEAR(out.z, out.x, 2e-3) << x;
  }
  // Middle grey lands near the middle of the display range, black at 0, highlights roll to white.
  EXPECT_NEAR(tone_map_agx(glm::vec3(0.18f)).x, agx_grey(0.18), 1e-3);
  EXPECT_EQ(tone_map_agx(glm::vec3(0.0f)).x, 0.0f);
  EXPECT_GT(tone_map_agx(glm::vec3(100.0f)).x, 0.99f);
}

TEST(ToneMapAgx, IsMonotoneAndDesaturatesBrightColors) {
  float previous = -1.0f;
  for (float x = 0.001f; x < 64.0f; x *= 1.25f) {
    const float y = tone_map_agx(glm::vec3(x)).x;
    EXPECT_GE(y, previous) << x;
    previous = y;
  }
  // A saturated red that bright comes out toward white: its green rises well above 0.
  const glm::vec3 red = tone_map_agx({8.0f, 0.0f, 0.0f});
  EXPECT_GT(red.x, red.y);
  EXPECT_GT(red.y, 0.1f);
  EXPECT_EQ(tone_map(ToneMapper::Agx, {8.0f, 0.0f, 0.0f}), red);
}

}  // namespace
}  // namespace flythrough
