// Tone mapping and sRGB encoding: how the renderer turns linear HDR radiance into display values.
// shaders/tone_map.glsl runs these formulas on the GPU; the C++ versions here are the reference the
// tests compare rendered pixels against (and a way to predict a pixel without GL).
//
//   glm::vec3 display = flythrough::tone_map_to_srgb(flythrough::ToneMapper::PbrNeutral, {1, 0, 0}, 1.0f);
//   // display.x == srgb_encode(0.88), the neutral curve's roll-off of a saturated 1.0
#pragma once

#include <glm/vec3.hpp>

namespace flythrough {

enum class ToneMapper {
  PbrNeutral,  // Khronos PBR Neutral: identity below 0.76, hue-preserving roll-off to 1 above it
  Aces,        // ACES filmic fit (Stephen Hill's RRT+ODT fit in ACEScg, input scaled by 1 / 0.6)
  None,        // clamp to [0, 1]
  Agx,         // AgX (Blender's default view transform), three.js's polynomial fit
};

// Khronos PBR Neutral tone mapper (KhronosGroup/ToneMapping, "PBR Neutral" specification):
// colors whose max channel is below 0.76 (after a small toe offset of the min channel) pass
// unchanged, brighter ones are compressed toward 1 and desaturated by 0.15.
glm::vec3 tone_map_pbr_neutral(glm::vec3 linear);
// ACES fitted: M_out * rrt_odt(M_in * (linear / 0.6)), clamped to [0, 1].
glm::vec3 tone_map_aces(glm::vec3 linear);
// AgX: linear sRGB to Rec.2020, inset matrix, log2 encoding of [-12.47, 4.03] EV, the default-
// contrast sigmoid (a 6th-order polynomial), outset matrix, 2.2 power, back to linear sRGB, clamped.
glm::vec3 tone_map_agx(glm::vec3 linear);
// The chosen curve; None clamps. Input and output are linear.
glm::vec3 tone_map(ToneMapper mapper, glm::vec3 linear);

// sRGB transfer function (IEC 61966-2-1) for one channel in [0, 1].
float srgb_encode(float linear);
float srgb_decode(float encoded);

// What the renderer writes for a linear color: tone_map(mapper, linear * exposure), sRGB-encoded.
glm::vec3 tone_map_to_srgb(ToneMapper mapper, glm::vec3 linear, float exposure);

}  // namespace flythrough
