// The environment's sun (environment_sun.h) against closed forms: one bright texel gives back its
// excess times its solid angle at its own direction, a disc its cap's irradiance, direction and
// radius; the clamped map plus the sun light together keep the irradiance of the original map;
// maps under the threshold are left alone; the light turns with the environment.
#include "render/environment_map.h"
#include "render/environment_sun.h"
#include "render/studio_environment.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>

namespace flythrough {
namespace {

constexpr double kPi = std::numbers::pi;

HdrImage sky_of(int width, const std::function<glm::vec3(glm::vec3)>& radiance) {
  HdrImage image{width, width / 2, {}};
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const glm::vec3 c =
          radiance(equirect_direction({(x + 0.5f) / float(image.width), (y + 0.5f) / float(image.height)}));
      image.rgb.insert(image.rgb.end(), {c.x, c.y, c.z});
    }
  return image;
}

float largest(const HdrImage& image) { return *std::max_element(image.rgb.begin(), image.rgb.end()); }

TEST(EnvironmentSun, NothingAboveTheThresholdLeavesTheMapAlone) {
  HdrImage studio = studio_environment(256);
  const HdrImage before = studio;
  // The studio's brightest panel is 6 plus the room: under EEVEE's default threshold of 10.
  EXPECT_FALSE(extract_sun(studio, kDefaultSunThreshold).has_value()) << "studio max " << largest(studio);
  EXPECT_EQ(studio.rgb, before.rgb);
  HdrImage sky = sky_of(64, [](glm::vec3) { return glm::vec3(1e4f); });
  EXPECT_FALSE(extract_sun(sky, 0.0f).has_value());  // 0: extraction off
  EXPECT_EQ(largest(sky), 1e4f);
}

// One texel at (80, 20) of 128 x 64 with radiance 1e5 in red, 5e4 in green, 5 in blue, threshold 10:
// the excess (1e5 - 10, 5e4 - 10, 0) times the texel's solid angle (2 pi / 128)(cos th0 - cos th1)
// (the exact area; extract_sun uses the midpoint sin rule, 0.02% off for a 2.8-degree row). The
// direction is the texel center's. Tolerance 1e-3 relative: float sums and the midpoint rule.
TEST(EnvironmentSun, OneTexelGivesItsExcessTimesItsSolidAngle) {
  HdrImage sky = sky_of(128, [](glm::vec3 d) { return glm::vec3(0.5f + 0.5f * d.y); });
  const int sx = 80, sy = 20;
  float* px = &sky.rgb[(std::size_t(sy) * 128 + sx) * 3];
  px[0] = 1e5f, px[1] = 5e4f, px[2] = 5.0f;
  const auto sun = extract_sun(sky, 10.0f);
  ASSERT_TRUE(sun.has_value());
  const double solid_angle = 2.0 * kPi / 128.0 * (std::cos(kPi * sy / 64.0) - std::cos(kPi * (sy + 1) / 64.0));
  EXPECT_NEAR(sun->irradiance.x, (1e5 - 10.0) * solid_angle, 1e-3 * 1e5 * solid_angle);
  EXPECT_NEAR(sun->irradiance.y, (5e4 - 10.0) * solid_angle, 1e-3 * 5e4 * solid_angle);
  EXPECT_EQ(sun->irradiance.z, 0.0f);
  const glm::vec3 center = equirect_direction({(sx + 0.5f) / 128.0f, (sy + 0.5f) / 64.0f});
  EXPECT_GT(glm::dot(sun->direction, center), 1.0f - 1e-6f);
  EXPECT_EQ(sun->texels, 1);
  EXPECT_EQ(px[0], 10.0f);  // clamped per channel
  EXPECT_EQ(px[1], 10.0f);
  EXPECT_EQ(px[2], 5.0f);
  EXPECT_LE(largest(sky), 10.0f);
}

// A disc of radius 4 degrees at azimuth 30, elevation 50, radiance 2e3 over a sky of 1, on 1024 x
// 512 (0.35-degree texels): E = (2e3 - 10) * 2 pi (1 - cos 4 deg); the mean direction is the disc's
// center; the radius comes back from the mean cosine. Tolerances: 1.5% on E and 0.25 degrees on the
// direction, 0.3 degrees on the radius: the disc's rim is cut on whole texels (632 texels inside,
// measured 0.2% under E, 0.005 degrees under the radius).
TEST(EnvironmentSun, ADiscGivesItsCapsIrradianceDirectionAndRadius) {
  const double radius = 4.0 * kPi / 180.0, az = 30.0 * kPi / 180.0, el = 50.0 * kPi / 180.0;
  const glm::vec3 center(float(std::cos(el) * std::cos(az)), float(std::sin(el)), float(std::cos(el) * std::sin(az)));
  HdrImage sky =
      sky_of(1024, [&](glm::vec3 d) { return glm::vec3(glm::dot(d, center) > std::cos(radius) ? 2e3f : 1.0f); });
  const auto sun = extract_sun(sky, 10.0f);
  ASSERT_TRUE(sun.has_value());
  const double expected = (2e3 - 10.0) * 2.0 * kPi * (1.0 - std::cos(radius));
  std::printf("disc: E %.4f (expected %.4f), %d texels, off %.3f deg, radius %.3f deg\n", sun->irradiance.x, expected,
              sun->texels, glm::degrees(std::acos(std::min(1.0f, glm::dot(sun->direction, center)))),
              glm::degrees(sun->angular_radius));
  EXPECT_NEAR(sun->irradiance.x, expected, 0.015 * expected);
  EXPECT_GT(glm::dot(sun->direction, center), std::cos(0.25 * kPi / 180.0));
  EXPECT_NEAR(glm::degrees(sun->angular_radius), 4.0, 0.3);
}

// What the sun takes out it gives back: for every normal, E of the clamped map + E_sun max(0, n.s)
// equals E of the original map. Tolerance 3% of the largest irradiance, as
// IrradianceMap.ASunGivesAClampedCosineWithoutRinging: the original's irradiance map is bilinear
// between texels 5.6 degrees apart, and wrong by up to that near the sun's terminator, where the
// sun's own term is exact (2.3% measured).
TEST(EnvironmentSun, ClampedMapPlusSunKeepsTheIrradiance) {
  const glm::vec3 center = glm::normalize(glm::vec3(0.6f, 0.65f, 0.45f));
  const HdrImage original = sky_of(512, [&](glm::vec3 d) {
    return glm::dot(d, center) > std::cos(3.0 * kPi / 180.0) ? glm::vec3(3e4f, 2.8e4f, 2.5e4f)
                                                             : glm::vec3(0.2f, 0.3f, 0.5f) * (1.2f + d.y);
  });
  HdrImage clamped = original;
  const auto sun = extract_sun(clamped, 10.0f);
  ASSERT_TRUE(sun.has_value());
  const HdrImage e_original = irradiance_map(resample_equirect(original, 128), kIrradianceMapWidth);
  const HdrImage e_clamped = irradiance_map(resample_equirect(clamped, 128), kIrradianceMapWidth);
  const float peak = evaluate_irradiance(e_original, center).x;
  float worst = 0.0f;
  for (int i = 0; i < 300; ++i) {  // a Fibonacci sphere of normals
    const float y = 1.0f - 2.0f * (float(i) + 0.5f) / 300.0f, r = std::sqrt(1.0f - y * y);
    const float phi = float(i) * 2.39996323f;
    const glm::vec3 n(r * std::cos(phi), y, r * std::sin(phi));
    const glm::vec3 sum =
        evaluate_irradiance(e_clamped, n) + sun->irradiance * std::max(0.0f, glm::dot(n, sun->direction));
    const glm::vec3 d = glm::abs(sum - evaluate_irradiance(e_original, n));
    worst = std::max(worst, std::max({d.x, d.y, d.z}) / peak);
  }
  std::printf("clamped + sun vs original: worst %.4f of the peak irradiance %.3f\n", worst, peak);
  EXPECT_LT(worst, 0.03f);
}

// The light travels away from the sun, turned with the environment: --environment-rotation 90
// (counter-clockwise seen from above) takes a sun at +X to -Z, as the background turns
// (EnvironmentRenderTest.BackgroundShowsTheEnvironmentTurnedByTheRotation); the intensity scales it.
TEST(EnvironmentSun, LightTurnsAndScalesWithTheEnvironment) {
  EnvironmentSun sun;
  sun.direction = {1.0f, 0.0f, 0.0f};
  sun.irradiance = {4.0f, 2.0f, 1.0f};
  const Light light = environment_sun_light(sun, {.rotation_deg = 90.0f, .intensity = 0.5f});
  EXPECT_EQ(light.type, Light::Type::Directional);
  EXPECT_NEAR(light.direction.x, 0.0f, 1e-6f);
  EXPECT_NEAR(light.direction.z, 1.0f, 1e-6f);  // travels toward +Z, from the sun at -Z
  EXPECT_NEAR(light.intensity, 2.0f, 1e-6f);
  EXPECT_EQ(light.color, glm::vec3(1.0f, 0.5f, 0.25f));
}

// The reader clamps radiance at kMaxEnvironmentRadiance (an RGBE exponent of 255 was 1.7e38 and
// made an infinite sun); a whole map at that clamp still gives a finite sun, and a finite prefilter.
TEST(EnvironmentSun, AMapAtTheReadersClampGivesAFiniteSun) {
  HdrImage sky = sky_of(64, [](glm::vec3) { return glm::vec3(kMaxEnvironmentRadiance); });
  const std::optional<EnvironmentSun> sun = extract_sun(sky, kDefaultSunThreshold);
  ASSERT_TRUE(sun.has_value());
  EXPECT_TRUE(std::isfinite(sun->irradiance.x) && std::isfinite(sun->angular_radius));
  EXPECT_TRUE(std::isfinite(glm::length(sun->direction)));
  HdrImage bright = sky_of(64, [](glm::vec3 d) { return glm::vec3(d.y > 0.99f ? kMaxEnvironmentRadiance : 1.0f); });
  const PrefilteredEnvironment env =
      prefilter_environment(bright, {.width = 64, .levels = 3, .samples = 8, .sun_threshold = kDefaultSunThreshold});
  ASSERT_TRUE(env.sun.has_value());
  EXPECT_TRUE(std::isfinite(env.sun->irradiance.x));
  for (const HdrImage& level : env.levels)
    for (float v : level.rgb) ASSERT_TRUE(std::isfinite(v));
  for (float v : env.irradiance.rgb) ASSERT_TRUE(std::isfinite(v));
}

}  // namespace
}  // namespace flythrough
