// KHR_lights_punctual's numbers made safe to shade in float (internal to src/scene): values outside
// the documented ranges are clamped into them, with one warning per property naming the light, the
// way material factors are (docs/robustness.md, "Light parameters").
//
//   Light out;
//   light_parameters(model.lights[0], "extensions.KHR_lights_punctual.lights[0]", ctx, true, out);
#pragma once

#include "scene/detail/load_context.h"
#include "scene/detail/tinygltf_config.h"
#include "scene/scene.h"

#include <string>

namespace flythrough::detail {

// The brightest light we draw: 1e6 candela (point, spot) or lux (directional), ten times direct
// sunlight (about 1.2e5 lux), so every real scene fits, while intensity * color * exposure / d^2
// and a sum over 255 lights keep 30 orders of magnitude below float's 3.4e38 (1e300 overflowed to
// inf, and inf * 0 drew NaN, shown black).
inline constexpr double kMaxLightIntensity = 1e6;
// A range past the largest coordinate a drawn vertex may have (+-1e18) lights everything it could:
// it is drawn as infinite (range 0), which also keeps (distance / range)^4 finite.
inline constexpr double kMaxLightRange = 1e18;

// Color in [0, 1] (the spec's range), intensity in [0, kMaxLightIntensity], range in (0,
// kMaxLightRange] (0: infinite), outerConeAngle in [0, pi/2] and innerConeAngle in [0, outer]. When
// `warn`, each property that had to change is a warning at `where` + "." + its name.
void light_parameters(const tinygltf::Light& l, const std::string& where, LoadContext& ctx, bool warn, Light& out);

}  // namespace flythrough::detail
