// Environment maps for image-based lighting, GL-free: the equirectangular mapping, bilinear
// sampling, the split-sum prefiltering (a GGX-filtered mip chain for specular light, a small
// equirectangular map of exact irradiance for diffuse light, the table of the specular BRDF's
// scale and bias on F0) and the options a renderer draws an environment with.
// environment_light.h uploads the result; studio_environment.h makes the built-in environment.
//
// Orientation (three.js's and Blender's after a glTF import): a direction (x, y, z) in glTF axes
// (+Y up) is at u = 0.5 + atan2(z, x) / 2pi, v = acos(y) / pi, v = 0 on the top row: the image's
// center faces +X, its left quarter -Z, its right quarter +Z.
//
//   flythrough::Result<flythrough::HdrImage> sky = flythrough::read_hdr_image("sky.hdr");
//   auto prefiltered = std::make_shared<const flythrough::PrefilteredEnvironment>(
//       flythrough::prefilter_environment(*sky, {}));   // once per process: 0.42 s of CPU for 2k
//   glm::vec3 e = flythrough::evaluate_irradiance(prefiltered->irradiance, {0, 1, 0});  // E(up)
#pragma once

#include "image/hdr_image.h"
#include "render/environment_sun.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <optional>
#include <string>
#include <vector>

namespace flythrough {

// u in [0, 1] (wrapping), v in [0, 1] from the top row, for a unit direction.
glm::vec2 equirect_uv(glm::vec3 direction);
// The unit direction at (u, v); the inverse of equirect_uv.
glm::vec3 equirect_direction(glm::vec2 uv);
// Bilinear at (u, v) between texel centers, u wrapping round, v clamped at the poles' rows.
glm::vec3 sample_equirect(const HdrImage& image, glm::vec2 uv);
// Half the size in each direction: 2x2 texels, their rows weighted by solid angle (sin theta), so
// the flux of every region is kept, near the poles too (odd sizes keep their last column or row).
HdrImage downsample_equirect(const HdrImage& image);
// `width` x width/2: 2x2 boxes while at least twice as large, then bilinear.
HdrImage resample_equirect(const HdrImage& image, int width);

// Irradiance E(n) = the integral of L(l) max(0, n.l) over the sphere, as an equirectangular map
// `width` x (width/2 + 1): the exact cosine convolution of `source` (each of its texels weighted by
// its solid angle), so no ringing and never negative. A constant radiance L gives E = pi L
// everywhere; a Lambert surface reflects albedo E / pi. Column x is at u = (x + 0.5) / width as
// usual, but row y at v = y / (rows - 1), from pole to pole: rows at texel centers would read E
// 2.8 degrees off the pole for an up-facing floor (4% too bright under a 45-degree sun).
// Cost: width x rows x the source's texels (64 x 33 from 128 x 64: 17M multiply-adds).
HdrImage irradiance_map(const HdrImage& source, int width);
// Bilinear in the map at n's (u, v) (v remapped to the rows' layout), as shaders/environment.glsl's
// environment_irradiance.
glm::vec3 evaluate_irradiance(const HdrImage& irradiance_map, glm::vec3 normal);

// The split-sum specular BRDF integral for GGX with height-correlated Smith visibility (as
// shaders/pbr.frag's direct lights) and Schlick Fresnel: the reflectance of the hemisphere is
// F0 * x + y, for perceptual roughness r (alpha = r^2), by importance sampling `samples`
// Hammersley points.
glm::vec2 integrate_specular_brdf(float n_dot_v, float roughness, int samples);
// size x size of those: column i has n_dot_v = (i + 0.5) / size, row j roughness (j + 0.5) / size,
// so linear filtering of a texture of it between texel centers interpolates the integral.
std::vector<glm::vec2> specular_brdf_table(int size, int samples);

// The irradiance map's width: 64 x 33 texels (5.6 degrees apart) keep bilinear error near a sun's
// terminator under 3% of the sun's irradiance (docs/lighting.md measures it; 32 wide: 4%).
inline constexpr int kIrradianceMapWidth = 64;

struct PrefilterSettings {
  int width = 1024;            // level 0 (mirror reflection, the background): width x width / 2
  int levels = 7;              // level k: half the size of k - 1, GGX roughness k / (levels - 1)
  int samples = 64;            // importance samples per texel of the roughest levels (fewer for sharp ones)
  int threads = 0;             // 0: std::thread::hardware_concurrency
  float sun_threshold = 0.0f;  // > 0: radiance above it becomes PrefilteredEnvironment::sun (environment_sun.h)
};

// What the renderer lights with; prefilter once per process and share it (it is immutable).
struct PrefilteredEnvironment {
  std::string name;                   // for messages: the file or "studio"
  std::vector<HdrImage> levels;       // specular chain: level k has roughness k / (levels - 1)
  HdrImage irradiance;                // irradiance_map of a 128-wide copy, kIrradianceMapWidth wide
  std::optional<EnvironmentSun> sun;  // what the maps were clamped of (PrefilterSettings::sun_threshold)
  double seconds = 0.0;               // the prefiltering's wall time
  double cpu_seconds = 0.0;           // and the CPU time of all its threads (the process's, while it ran)
};

// Filtered importance sampling (Krivanek & Colbert 2008): each GGX sample reads a box-filtered
// copy of the source whose texel matches the sample's solid angle, so 16-64 samples a texel give
// no noise. The irradiance map is convolved from a 128-wide copy.
PrefilteredEnvironment prefilter_environment(const HdrImage& source, const PrefilterSettings& settings);

// How the renderer uses an environment (RendererOptions::environment_options).
enum class EnvironmentBackground {
  Color,        // RendererOptions::background_srgb (or transparent)
  Environment,  // the environment itself, as sharp as its level 0
  Blurred,      // a rough level of the chain (roughness 0.5)
};
struct EnvironmentOptions {
  float rotation_deg = 0.0f;  // about +Y, counter-clockwise seen from above
  float intensity = 1.0f;     // linear scale of the environment's radiance
  EnvironmentBackground background = EnvironmentBackground::Color;
};

}  // namespace flythrough
