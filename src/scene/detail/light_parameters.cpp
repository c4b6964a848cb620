#include "scene/detail/light_parameters.h"

#include "scene/detail/converter.h"

#include <algorithm>
#include <cmath>

namespace flythrough::detail {
namespace {

// v clamped to [lo, hi]; `changed` is set when that moved it (a NaN goes to lo).
double clamped(double v, double lo, double hi, bool& changed) {
  const double c = std::isnan(v) ? lo : std::clamp(v, lo, hi);
  changed = changed || c != v;
  return c;
}

}  // namespace

void light_parameters(const tinygltf::Light& l, const std::string& where, LoadContext& ctx, bool warn, Light& out) {
  auto note = [&](bool changed, const char* property, const std::string& what) {
    if (changed && warn) ctx.warn(where + "." + property, what);
  };
  if (l.color.size() == 3) {
    bool changed = false;
    for (int c = 0; c < 3; ++c) out.color[c] = static_cast<float>(clamped(l.color[c], 0.0, 1.0, changed));
    note(changed, "color", "values outside [0, 1] clamped to that range");
  } else if (!l.color.empty() && warn) {
    ctx.warn(where, "color must have 3 values; using white");
  }
  bool changed = false;
  out.intensity = static_cast<float>(clamped(l.intensity, 0.0, kMaxLightIntensity, changed));
  note(changed, "intensity", "value " + short_number(l.intensity) + " outside [0, 1e6] clamped to that range");
  const bool too_far = !(l.range <= kMaxLightRange);
  out.range = l.range > 0 && !too_far ? static_cast<float>(l.range) : 0.0f;
  note(too_far, "range", "value " + short_number(l.range) + " is beyond 1e18; drawn as infinite");
  changed = false;
  const double outer = clamped(l.spot.outerConeAngle, 0.0, M_PI / 2, changed);
  note(changed && l.type == "spot", "spot.outerConeAngle",
       "value " + short_number(l.spot.outerConeAngle) + " outside [0, pi/2] clamped");
  changed = false;
  const double inner = clamped(l.spot.innerConeAngle, 0.0, outer, changed);
  note(changed && l.type == "spot", "spot.innerConeAngle",
       "value " + short_number(l.spot.innerConeAngle) + " outside [0, outerConeAngle] clamped");
  out.inner_cone_angle = static_cast<float>(inner);
  out.outer_cone_angle = static_cast<float>(outer);
}

}  // namespace flythrough::detail
