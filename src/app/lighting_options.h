// The lighting options `render` and `view` share: --environment FILE.hdr|FILE.exr|studio|none,
// --environment-rotation DEG, --environment-intensity X, --environment-sun-threshold X and
// --tone-map neutral|aces|agx|none, checked
// and resolved into what RendererOptions takes. The environment is read and prefiltered here, once
// per process (the built-in studio is made once and shared), before any GL work: a bad file is
// exit 2 like every other input.
//
//   LightingArguments lighting;                  // filled by add_lighting_options(sub, lighting)
//   auto resolved = resolve_lighting(lighting, arguments->background, path_file_environment);
//   if (!resolved) { std::cerr << "flythrough: " << resolved.error().message() << "\n"; return kExitBadInput; }
//   apply_lighting(*resolved, renderer_options);
#pragma once

#include "app/render_inputs.h"
#include "base/error.h"
#include "render/environment_map.h"
#include "render/scene_renderer.h"
#include "render/tone_map.h"

#include <CLI/CLI.hpp>

#include <memory>
#include <optional>
#include <string>

namespace flythrough {

struct LightingArguments {
  std::optional<std::string> environment;      // --environment; unset: the path file's, else studio
  float rotation_deg = 0.0f;                   // --environment-rotation
  float intensity = 1.0f;                      // --environment-intensity
  float sun_threshold = kDefaultSunThreshold;  // --environment-sun-threshold; 0 keeps the sun in the map
  std::string tone_map = "neutral";            // --tone-map
};

void add_lighting_options(CLI::App* sub, LightingArguments& arguments);

std::optional<ToneMapper> parse_tone_map(const std::string& name);

struct ResolvedLighting {
  std::shared_ptr<const PrefilteredEnvironment> environment;  // null: --environment none
  EnvironmentOptions options;
  ToneMapper tone_mapper = ToneMapper::PbrNeutral;
};

// `path_file_environment`: the path file's "environment", already resolved against the path file's
// folder (empty: none given). Fails on an unknown tone mapper, an unreadable or malformed image, an
// image that is not 2:1, or --background environment|blurred with --environment none.
Result<ResolvedLighting> resolve_lighting(const LightingArguments& arguments, const Background& background,
                                          const std::string& path_file_environment);

// The path file's "environment" of `inputs` with a file name resolved against the path file's
// folder ("studio" and "none" as they are); empty when it has none.
std::string path_file_environment(const LoadedInputs& inputs);

// One line for the log: where the environment's extracted sun is (azimuth from +X toward +Z,
// elevation), how bright (irradiance E per channel) and how large.
std::string describe_sun(const EnvironmentSun& sun);

void apply_lighting(const ResolvedLighting& lighting, RendererOptions& options);

// The built-in studio, prefiltered on first use and shared by every later call with the same
// sun threshold (its panels stay under the default one, so by default it has no sun).
std::shared_ptr<const PrefilteredEnvironment> studio_prefiltered(float sun_threshold = kDefaultSunThreshold);

}  // namespace flythrough
