// GL-free tests of image-based lighting's math (src/render/environment_map.h, studio_environment.h)
// against closed forms: the equirectangular mapping of the six axes, the irradiance map of
// environments whose irradiance is known exactly (and of a sun, which rings in SH), the split-sum
// BRDF table against a brute-force integral, and the prefiltered chain of a constant environment.
#include "render/environment_map.h"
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

constexpr float kPi = std::numbers::pi_v<float>;

HdrImage make_environment(int width, const std::function<glm::vec3(glm::vec3)>& radiance) {
  HdrImage image{width, width / 2, {}};
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const glm::vec3 c =
          radiance(equirect_direction({(x + 0.5f) / float(image.width), (y + 0.5f) / float(image.height)}));
      image.rgb.insert(image.rgb.end(), {c.x, c.y, c.z});
    }
  }
  return image;
}

const glm::vec3 kNormals[] = {{1, 0, 0},
                              {-1, 0, 0},
                              {0, 1, 0},
                              {0, -1, 0},
                              {0, 0, 1},
                              {0, 0, -1},
                              glm::normalize(glm::vec3(1, 2, 3)),
                              glm::normalize(glm::vec3(-2, 0.5f, 1))};

// The orientation: u = 0.5 + atan2(z, x) / 2pi, v = acos(y) / pi from the top row.
// Tolerance 1e-6: float rounding of atan2 / acos.
TEST(EquirectMapping, SixAxesLandWhereThreeJsPutsThem) {
  const struct {
    glm::vec3 d;
    glm::vec2 uv;
  } axes[] = {{{1, 0, 0}, {0.5f, 0.5f}},  {{0, 0, 1}, {0.75f, 0.5f}}, {{0, 0, -1}, {0.25f, 0.5f}},
              {{-1, 0, 0}, {1.0f, 0.5f}}, {{0, 1, 0}, {0.5f, 0.0f}},  {{0, -1, 0}, {0.5f, 1.0f}}};
  for (const auto& a : axes) {
    const glm::vec2 uv = equirect_uv(a.d);
    EXPECT_NEAR(std::fmod(uv.x, 1.0f), std::fmod(a.uv.x, 1.0f), 1e-6f) << a.d.x << "," << a.d.y << "," << a.d.z;
    EXPECT_NEAR(uv.y, a.uv.y, 1e-6f);
    // The inverse gives the axis back (the poles' u is arbitrary).
    const glm::vec3 back = equirect_direction(a.uv);
    EXPECT_NEAR(glm::length(back - a.d), 0.0f, 1e-6f);
  }
}

TEST(EquirectMapping, ImageCenterFacesPlusXAndLeftQuarterFacesMinusZ) {
  // A 64x32 image: columns 28..35 of the middle rows bright (the center), columns 12..19 dim.
  HdrImage image = make_environment(64, [](glm::vec3) { return glm::vec3(0.0f); });
  for (int y = 12; y < 20; ++y) {
    for (int x = 28; x < 36; ++x) image.rgb[(y * 64 + x) * 3] = 1.0f;
    for (int x = 12; x < 20; ++x) image.rgb[(y * 64 + x) * 3 + 1] = 1.0f;
  }
  EXPECT_FLOAT_EQ(sample_equirect(image, equirect_uv({1, 0, 0})).x, 1.0f);
  EXPECT_FLOAT_EQ(sample_equirect(image, equirect_uv({0, 0, -1})).y, 1.0f);
  EXPECT_FLOAT_EQ(sample_equirect(image, equirect_uv({0, 0, 1})).x, 0.0f);
}

// The renderer's map (kIrradianceMapWidth wide) of a 128 x 64 environment, as prefiltering makes it.
HdrImage map_of(const std::function<glm::vec3(glm::vec3)>& radiance) {
  return irradiance_map(make_environment(128, radiance), kIrradianceMapWidth);
}

// Constant radiance L: E(n) = pi L for every n. Tolerance 2e-3 relative: the midpoint rule's sum of
// the clamped cosine over 128 x 64 texels (exact solid angles) is pi to about 5e-4; the margin
// covers float sums.
TEST(IrradianceMap, ConstantEnvironmentGivesPiTimesRadiance) {
  const HdrImage map = map_of([](glm::vec3) { return glm::vec3(0.5f, 1.0f, 2.0f); });
  ASSERT_EQ(map.width, kIrradianceMapWidth);
  ASSERT_EQ(map.height, kIrradianceMapWidth / 2 + 1);
  for (glm::vec3 n : kNormals) {
    const glm::vec3 e = evaluate_irradiance(map, n);
    EXPECT_NEAR(e.x, kPi * 0.5f, 2e-3f * kPi * 0.5f);
    EXPECT_NEAR(e.y, kPi * 1.0f, 2e-3f * kPi);
    EXPECT_NEAR(e.z, kPi * 2.0f, 2e-3f * kPi * 2.0f);
  }
}

// L(w) = 1 + w.a: E(n) = pi + (2pi / 3) n.a. L(w) = (w.a)^2: E(n) = pi / 3 + (pi / 6) P2(n.a), which
// is pi / 2 = the integral of cos^3 over the hemisphere at n = a. Tolerance 1e-2 absolute (E ~ 1..5):
// bilinear between texel centers 5.6 degrees apart (h^2 / 8 times E's second derivative, <= 2pi/3)
// plus the 128 x 64 quadrature.
TEST(IrradianceMap, SmoothEnvironmentsMatchTheirClosedForms) {
  const glm::vec3 a = glm::normalize(glm::vec3(0.3f, 0.8f, -0.5f));
  const HdrImage linear = map_of([&](glm::vec3 w) { return glm::vec3(1.0f + glm::dot(w, a)); });
  const HdrImage squared = map_of([&](glm::vec3 w) { return glm::vec3(glm::dot(w, a) * glm::dot(w, a)); });
  for (glm::vec3 n : kNormals) {
    const float c = glm::dot(n, a);
    EXPECT_NEAR(evaluate_irradiance(linear, n).x, kPi + 2.0f * kPi / 3.0f * c, 1e-2f);
    EXPECT_NEAR(evaluate_irradiance(squared, n).x, kPi / 3.0f + kPi / 6.0f * (3.0f * c * c - 1.0f) / 2.0f, 1e-2f);
  }
  EXPECT_NEAR(evaluate_irradiance(squared, a).x, kPi / 2.0f, 1e-2f);
}

// A cosine lobe about +Y, L(d) = max(0, d.y): at a normal gamma from +Y both clamped cosines
// overlap, E(gamma) = (2/3) ((pi - gamma) cos gamma + sin gamma): 2pi/3 up, 2/3 horizontal, 0 down
// (checked against a 400 x 400 midpoint integral). Tolerance 1e-2 absolute (E(up) = 2.09): as above.
TEST(IrradianceMap, CosineLobeEnvironmentMatchesItsClosedForm) {
  const HdrImage map = map_of([](glm::vec3 d) { return glm::vec3(std::max(0.0f, d.y)); });
  const auto exact = [](float gamma) { return 2.0f / 3.0f * ((kPi - gamma) * std::cos(gamma) + std::sin(gamma)); };
  EXPECT_NEAR(evaluate_irradiance(map, {0, 1, 0}).x, 2.0f * kPi / 3.0f, 1e-2f);
  EXPECT_NEAR(evaluate_irradiance(map, {1, 0, 0}).x, 2.0f / 3.0f, 1e-2f);
  EXPECT_NEAR(evaluate_irradiance(map, {0, -1, 0}).x, 0.0f, 1e-2f);
  for (glm::vec3 n : kNormals) {
    EXPECT_NEAR(evaluate_irradiance(map, n).x, exact(std::acos(n.y)), 1e-2f) << n.x << "," << n.y << "," << n.z;
  }
}

// One bright texel (a sun of 1e5, as a captured HDR's): E(n) is that texel's flux times max(0, n.s),
// never negative, and exactly 0 on the far side. Nine SH coefficients fail this: they ring to
// -0.04 flux (clamped to 0) 122 degrees from the sun and give +0.09 flux at 90 degrees.
// Tolerance 3% of the flux: bilinear across the terminator's kink, where max(0, cos) is linear
// on one side only (h / 4 for texels h = 5.6 degrees = 0.1 rad apart), and the texel's extent.
TEST(IrradianceMap, ASunGivesAClampedCosineWithoutRinging) {
  HdrImage sky = make_environment(128, [](glm::vec3) { return glm::vec3(0.0f); });
  const int sx = 80, sy = 20;  // 56 degrees from the zenith
  for (int c = 0; c < 3; ++c) sky.rgb[(std::size_t(sy) * 128 + sx) * 3 + c] = 1e5f;
  const glm::vec3 sun = equirect_direction({(sx + 0.5f) / 128.0f, (sy + 0.5f) / 64.0f});
  const double theta0 = kPi * sy / 64.0, theta1 = kPi * (sy + 1) / 64.0;
  const float flux = float(1e5 * (2.0 * kPi / 128.0) * (std::cos(theta0) - std::cos(theta1)));
  const HdrImage map = irradiance_map(sky, kIrradianceMapWidth);
  float worst = 0.0f;
  constexpr int kCount = 400;  // a Fibonacci sphere of normals
  for (int i = 0; i < kCount; ++i) {
    const float y = 1.0f - 2.0f * (float(i) + 0.5f) / kCount, r = std::sqrt(1.0f - y * y);
    const float phi = float(i) * 2.39996323f;
    const glm::vec3 n(r * std::cos(phi), y, r * std::sin(phi));
    const glm::vec3 e = evaluate_irradiance(map, n);
    ASSERT_GE(std::min({e.x, e.y, e.z}), 0.0f);
    worst = std::max(worst, std::abs(e.x - flux * std::max(0.0f, glm::dot(n, sun))) / flux);
  }
  EXPECT_LT(worst, 0.03f);
  EXPECT_NEAR(evaluate_irradiance(map, sun).x, flux, 0.01f * flux);
  EXPECT_EQ(evaluate_irradiance(map, -sun).x, 0.0f);
  std::printf("sun: worst |E - flux max(0, n.s)| = %.4f flux\n", worst);
}

// The split-sum integral by brute force: a midpoint grid over the hemisphere of l, of
// D(h) V(l, v) (1 - Fc or Fc) n.l, with Fc = (1 - v.h)^5.
glm::vec2 brute_force_brdf(float n_dot_v, float roughness) {
  const double a2 = std::pow(double(roughness), 4.0);
  const glm::dvec3 v(std::sqrt(1.0 - n_dot_v * n_dot_v), 0.0, n_dot_v);
  const int steps = 1024;
  double scale = 0, bias = 0;
  for (int i = 0; i < steps; ++i) {
    const double theta = (i + 0.5) / steps * std::numbers::pi / 2;
    for (int j = 0; j < steps; ++j) {
      const double phi = (j + 0.5) / steps * 2 * std::numbers::pi;
      const glm::dvec3 l(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
      const glm::dvec3 h = glm::normalize(l + v);
      const double nh = h.z, vh = glm::dot(v, h), nl = l.z;
      const double dd = nh * nh * (a2 - 1) + 1;
      const double d = a2 / (std::numbers::pi * dd * dd);
      const double gv = nl * std::sqrt(n_dot_v * n_dot_v * (1 - a2) + a2);
      const double gl = n_dot_v * std::sqrt(nl * nl * (1 - a2) + a2);
      const double vis = 0.5 / (gv + gl);
      const double fc = std::pow(1 - vh, 5.0);
      const double w = d * vis * nl * std::sin(theta) * (std::numbers::pi / 2 / steps) * (2 * std::numbers::pi / steps);
      scale += (1 - fc) * w;
      bias += fc * w;
    }
  }
  return {float(scale), float(bias)};
}

// Tolerance 0.015 absolute (the terms lie in 0..1): 512 Hammersley samples of the GGX lobe, as the
// renderer's table uses, against a 1024 x 1024 grid (itself accurate to ~1e-4 for roughness >= 0.3;
// sharper lobes need a finer grid than a test should take). The worst entry measured is roughness
// 1 at n.v 0.1, 0.0104 off: half of so wide a lobe falls below the horizon and is wasted.
TEST(SpecularBrdf, TableMatchesNumericalIntegration) {
  for (float roughness : {0.3f, 0.5f, 0.75f, 1.0f}) {
    for (float n_dot_v : {0.1f, 0.5f, 0.9f}) {
      const glm::vec2 sampled = integrate_specular_brdf(n_dot_v, roughness, 512);
      const glm::vec2 reference = brute_force_brdf(n_dot_v, roughness);
      EXPECT_NEAR(sampled.x, reference.x, 0.015f) << "roughness " << roughness << " n.v " << n_dot_v;
      EXPECT_NEAR(sampled.y, reference.y, 0.015f) << "roughness " << roughness << " n.v " << n_dot_v;
      EXPECT_LE(sampled.x + sampled.y, 1.0f + 1e-3f);  // no energy from nowhere (F0 = 1)
    }
  }
  // A smooth mirror at normal incidence reflects F0 exactly: scale 1, bias 0 (to 0.01).
  const glm::vec2 mirror = integrate_specular_brdf(1.0f, 0.05f, 512);
  EXPECT_NEAR(mirror.x, 1.0f, 0.01f);
  EXPECT_NEAR(mirror.y, 0.0f, 0.01f);
  // The table's entries are the integral at its texel centers.
  const std::vector<glm::vec2> table = specular_brdf_table(8, 64);
  EXPECT_EQ(table[3 * 8 + 5], integrate_specular_brdf(5.5f / 8, 3.5f / 8, 64));
}

// A constant environment stays that constant at every level (the filter's weights are normalized).
// Tolerance 1e-4 relative: float sums of 64 samples.
TEST(Prefilter, ConstantEnvironmentStaysConstantAtEveryLevel) {
  const PrefilteredEnvironment env =
      prefilter_environment(make_environment(128, [](glm::vec3) { return glm::vec3(0.25f); }),
                            {.width = 128, .levels = 5, .samples = 64, .threads = 2});
  ASSERT_EQ(env.levels.size(), 5u);
  for (std::size_t k = 0; k < env.levels.size(); ++k) {
    EXPECT_EQ(env.levels[k].width, 128 >> k);
    EXPECT_EQ(env.levels[k].height, 64 >> k);
    for (float v : env.levels[k].rgb) ASSERT_NEAR(v, 0.25f, 0.25f * 1e-4f) << "level " << k;
  }
  EXPECT_EQ(env.irradiance.width, kIrradianceMapWidth);
  EXPECT_NEAR(evaluate_irradiance(env.irradiance, {0, 1, 0}).x, kPi * 0.25f, 2e-3f);
}

// A bright spot at +X: each rougher level spreads it wider and dimmer, and it stays at +X.
TEST(Prefilter, RougherLevelsSpreadASpotAboutItsDirection) {
  const glm::vec3 spot = glm::normalize(glm::vec3(1, 0.1f, 0));
  const PrefilteredEnvironment env = prefilter_environment(
      make_environment(256, [&](glm::vec3 d) { return glm::vec3(glm::dot(d, spot) > 0.995f ? 100.0f : 0.0f); }),
      {.width = 256, .levels = 6, .threads = 2});
  float previous_peak = 1e30f;
  for (std::size_t k = 1; k < env.levels.size(); ++k) {
    const HdrImage& level = env.levels[k];
    const float at_spot = sample_equirect(level, equirect_uv(spot)).x;
    const float opposite = sample_equirect(level, equirect_uv(-spot)).x;
    EXPECT_GT(at_spot, opposite) << "level " << k;
    EXPECT_LT(at_spot, previous_peak) << "level " << k;
    previous_peak = at_spot;
  }
}

// Downsampling keeps each region's flux (radiance times solid angle): a 1.5-degree sun at the
// zenith of a 512 x 256 map, halved twice, has the same flux as before, and the irradiance of an
// up-facing surface computed from the 128-wide copy is the sun's. Tolerance 0.5%: the midpoint
// rule for the rows' solid angles. (Equal-weight 2x2 boxes gave 2.5x the irradiance here.)
TEST(Prefilter, DownsamplingKeepsTheFluxNearAPole) {
  const HdrImage sky = make_environment(
      512, [](glm::vec3 d) { return glm::vec3(d.y > std::cos(1.5f * kPi / 180.0f) ? 1000.0f : 0.0f); });
  const auto flux = [](const HdrImage& image) {
    double sum = 0.0;
    for (int y = 0; y < image.height; ++y) {
      const double solid_angle =
          (2.0 * kPi / image.width) * (kPi / image.height) * std::sin(kPi * (y + 0.5) / image.height);
      for (int x = 0; x < image.width; ++x) sum += image.rgb[(std::size_t(y) * image.width + x) * 3] * solid_angle;
    }
    return sum;
  };
  const HdrImage half = downsample_equirect(sky), quarter = downsample_equirect(half);
  const double original = flux(sky);
  std::printf("flux: 512 %.5f, 256 %.5f, 128 %.5f\n", original, flux(half), flux(quarter));
  EXPECT_NEAR(flux(half), original, 0.005 * original);
  EXPECT_NEAR(flux(quarter), original, 0.005 * original);
  const float up = evaluate_irradiance(irradiance_map(quarter, kIrradianceMapWidth), {0, 1, 0}).x;
  EXPECT_NEAR(up, original, 0.005 * original);  // all of the sun within 1.5 degrees of the normal
}

TEST(StudioEnvironment, IsNeutralFiniteAndLitFromTheFrontLeftAbove) {
  const HdrImage studio = studio_environment(256);
  ASSERT_EQ(studio.width, 256);
  ASSERT_EQ(studio.height, 128);
  for (std::size_t i = 0; i < studio.rgb.size(); i += 3) {
    ASSERT_TRUE(std::isfinite(studio.rgb[i]) && studio.rgb[i] >= 0.0f);
    ASSERT_EQ(studio.rgb[i], studio.rgb[i + 1]);
    ASSERT_EQ(studio.rgb[i], studio.rgb[i + 2]);
  }
  const float key = sample_equirect(studio, equirect_uv(glm::normalize(glm::vec3(-0.55f, 0.55f, 0.63f)))).x;
  const float floor = sample_equirect(studio, equirect_uv({0, -1, 0})).x;
  EXPECT_GT(key, 3.0f);
  EXPECT_LT(floor, 0.2f);
  // More light from above than from below, and from the front (+Z) than from behind.
  const HdrImage map = irradiance_map(resample_equirect(studio, 128), kIrradianceMapWidth);
  EXPECT_GT(evaluate_irradiance(map, {0, 1, 0}).x, evaluate_irradiance(map, {0, -1, 0}).x);
  EXPECT_GT(evaluate_irradiance(map, {0, 0, 1}).x, evaluate_irradiance(map, {0, 0, -1}).x);
}

}  // namespace
}  // namespace flythrough
