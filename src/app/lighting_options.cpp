#include "app/lighting_options.h"

#include "app/option_checks.h"
#include "image/hdr_image.h"
#include "render/studio_environment.h"

#include <glm/trigonometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <mutex>

namespace flythrough {

namespace {

// 2:1 within a row: some captures are 2048 x 1025.
bool two_to_one(const HdrImage& image) { return std::abs(image.width - 2 * image.height) <= 2; }

Result<std::shared_ptr<const PrefilteredEnvironment>> load_environment(const std::string& spec, float sun_threshold) {
  if (spec == "none") return std::shared_ptr<const PrefilteredEnvironment>();
  if (spec == "studio") return studio_prefiltered(sun_threshold);
  std::vector<Warning> warnings;
  Result<HdrImage> image = read_hdr_image(spec, &warnings);
  for (const Warning& w : warnings) std::cerr << "flythrough: warning: " << w.message() << "\n";
  if (!image) return fail(image.error());
  if (!two_to_one(*image))
    return fail(spec, "",
                "an equirectangular environment is twice as wide as high, this one is " + std::to_string(image->width) +
                    "x" + std::to_string(image->height));
  auto env = std::make_shared<PrefilteredEnvironment>(prefilter_environment(*image, {.sun_threshold = sun_threshold}));
  env->name = spec;
  return std::shared_ptr<const PrefilteredEnvironment>(std::move(env));
}

}  // namespace

void add_lighting_options(CLI::App* sub, LightingArguments& a) {
  sub->add_option("--environment", a.environment,
                  "Image-based lighting: FILE.hdr, FILE.exr (equirectangular 2:1), studio (built in) or none "
                  "(the default key light and hemisphere fill) (default: the path file's \"environment\", else studio)")
      ->check(non_empty("--environment none turns it off"));
  sub->add_option("--environment-rotation", a.rotation_deg,
                  "Turn the environment about +Y by DEG degrees (counter-clockwise seen from above)")
      ->check(number_in(-36000, 36000))
      ->capture_default_str();
  sub->add_option("--environment-intensity", a.intensity, "Linear scale of the environment's light")
      ->check(non_negative_number())
      ->capture_default_str();
  sub->add_option("--environment-sun-threshold", a.sun_threshold,
                  "Radiance above X (the image's own units) leaves the environment map and lights as a "
                  "shadow-casting sun, as EEVEE's sun threshold; 0 keeps it in the map (no environment shadow)")
      ->check(non_negative_number())
      ->capture_default_str();
  sub->add_option("--tone-map", a.tone_map, "Tone mapper: neutral (Khronos PBR Neutral), aces, agx or none (clamp)")
      ->capture_default_str();
}

std::optional<ToneMapper> parse_tone_map(const std::string& name) {
  if (name == "neutral") return ToneMapper::PbrNeutral;
  if (name == "aces") return ToneMapper::Aces;
  if (name == "agx") return ToneMapper::Agx;
  if (name == "none") return ToneMapper::None;
  return std::nullopt;
}

std::shared_ptr<const PrefilteredEnvironment> studio_prefiltered(float sun_threshold) {
  static std::mutex mutex;
  static std::map<float, std::shared_ptr<const PrefilteredEnvironment>> by_threshold;
  const std::lock_guard<std::mutex> lock(mutex);
  auto& studio = by_threshold[sun_threshold];
  if (!studio) {
    // 512 wide is sharp enough for soft panels and halves the prefiltering of 1024.
    auto env = std::make_shared<PrefilteredEnvironment>(
        prefilter_environment(studio_environment(512), {.width = 512, .levels = 6, .sun_threshold = sun_threshold}));
    env->name = "studio";
    studio = std::move(env);
  }
  return studio;
}

Result<ResolvedLighting> resolve_lighting(const LightingArguments& arguments, const Background& background,
                                          const std::string& path_file_environment) {
  ResolvedLighting r;
  const auto mapper = parse_tone_map(arguments.tone_map);
  if (!mapper) return fail("", "--tone-map", "expected neutral, aces, agx or none, got " + quoted(arguments.tone_map));
  r.tone_mapper = *mapper;
  const std::string spec = arguments.environment            ? *arguments.environment
                           : !path_file_environment.empty() ? path_file_environment
                                                            : std::string("studio");
  auto env = load_environment(spec, arguments.sun_threshold);
  if (!env) return fail(env.error());
  r.environment = std::move(*env);
  r.options.rotation_deg = arguments.rotation_deg;
  r.options.intensity = arguments.intensity;
  // The default shows the environment that lights the scene, out of focus, so the first render looks
  // like a studio photograph instead of a model on flat grey; without an environment, grey.
  r.options.background = !background.automatic ? background.environment
                         : r.environment       ? EnvironmentBackground::Blurred
                                               : EnvironmentBackground::Color;
  if (!r.environment && background.environment != EnvironmentBackground::Color)
    return fail("", "--background", "environment and blurred need an environment (--environment is none)");
  return r;
}

std::string path_file_environment(const LoadedInputs& inputs) {
  const std::string& given = inputs.path.spec().environment;
  if (given.empty() || given == "studio" || given == "none") return given;
  const std::filesystem::path file(given);
  if (file.is_absolute()) return given;
  return (std::filesystem::path(inputs.path_name).parent_path() / file).string();
}

std::string describe_sun(const EnvironmentSun& sun) {
  const glm::vec3 d = sun.direction;
  char line[200];
  std::snprintf(line, sizeof line,
                "sun above the threshold (%d texels) lights as a shadowed directional light: azimuth %.1f, "
                "elevation %.1f degrees, irradiance (%.4g, %.4g, %.4g), radius %.2f degrees",
                sun.texels, glm::degrees(std::atan2(d.z, d.x)), glm::degrees(std::asin(std::clamp(d.y, -1.0f, 1.0f))),
                sun.irradiance.x, sun.irradiance.y, sun.irradiance.z, glm::degrees(sun.angular_radius));
  return line;
}

void apply_lighting(const ResolvedLighting& lighting, RendererOptions& options) {
  options.environment = lighting.environment;
  options.environment_options = lighting.options;
  options.tone_mapper = lighting.tone_mapper;
}

}  // namespace flythrough
