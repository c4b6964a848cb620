#include "render/tone_map.h"

#include <glm/common.hpp>
#include <glm/mat3x3.hpp>

#include <algorithm>
#include <cmath>

namespace flythrough {

glm::vec3 tone_map_pbr_neutral(glm::vec3 color) {
  const float start_compression = 0.8f - 0.04f;
  const float desaturation = 0.15f;
  const float x = std::min(color.x, std::min(color.y, color.z));
  const float offset = x < 0.08f ? x - 6.25f * x * x : 0.04f;
  color -= offset;
  const float peak = std::max(color.x, std::max(color.y, color.z));
  if (peak < start_compression) return color;
  const float d = 1.0f - start_compression;
  const float new_peak = 1.0f - d * d / (peak + d - start_compression);
  color *= new_peak / peak;
  const float g = 1.0f - 1.0f / (desaturation * (peak - new_peak) + 1.0f);
  return glm::mix(color, glm::vec3(new_peak), g);
}

glm::vec3 tone_map_aces(glm::vec3 linear) {
  // Column-major, as in GLSL: the first three numbers are the first column.
  const glm::mat3 aces_input(0.59719f, 0.07600f, 0.02840f, 0.35458f, 0.90834f, 0.13383f, 0.04823f, 0.01566f, 0.83777f);
  const glm::mat3 aces_output(1.60475f, -0.10208f, -0.00327f, -0.53108f, 1.10813f, -0.07276f, -0.07367f, -0.00605f,
                              1.07602f);
  glm::vec3 v = aces_input * (linear / 0.6f);
  const glm::vec3 a = v * (v + 0.0245786f) - 0.000090537f;
  const glm::vec3 b = v * (0.983729f * v + 0.4329510f) + 0.238081f;
  v = aces_output * (a / b);
  return glm::clamp(v, 0.0f, 1.0f);
}

glm::vec3 tone_map_agx(glm::vec3 color) {
  // Column-major, as in GLSL.
  const glm::mat3 srgb_to_rec2020(0.6274f, 0.0691f, 0.0164f, 0.3293f, 0.9195f, 0.0880f, 0.0433f, 0.0113f, 0.8956f);
  const glm::mat3 rec2020_to_srgb(1.6605f, -0.1246f, -0.0182f, -0.5876f, 1.1329f, -0.1006f, -0.0728f, -0.0083f,
                                  1.1187f);
  const glm::mat3 inset(0.856627153315983f, 0.137318972929847f, 0.11189821299995f, 0.0951212405381588f,
                        0.761241990602591f, 0.0767994186031903f, 0.0482516061458583f, 0.101439036467562f,
                        0.811302368396859f);
  const glm::mat3 outset(1.1271005818144368f, -0.1413297634984383f, -0.14132976349843826f, -0.11060664309660323f,
                         1.157823702216272f, -0.11060664309660294f, -0.016493938717834573f, -0.016493938717834257f,
                         1.2519364065950405f);
  const float min_ev = -12.47393f, max_ev = 4.026069f;
  color = inset * (srgb_to_rec2020 * color);
  for (int i = 0; i < 3; ++i) {
    const float x = std::clamp((std::log2(std::max(color[i], 1e-10f)) - min_ev) / (max_ev - min_ev), 0.0f, 1.0f);
    const float x2 = x * x, x4 = x2 * x2;
    color[i] =
        15.5f * x4 * x2 - 40.14f * x4 * x + 31.96f * x4 - 6.868f * x2 * x + 0.4298f * x2 + 0.1191f * x - 0.00232f;
  }
  color = outset * color;
  for (int i = 0; i < 3; ++i) color[i] = std::pow(std::max(color[i], 0.0f), 2.2f);
  return glm::clamp(rec2020_to_srgb * color, 0.0f, 1.0f);
}

glm::vec3 tone_map(ToneMapper mapper, glm::vec3 linear) {
  switch (mapper) {
    case ToneMapper::PbrNeutral: return glm::clamp(tone_map_pbr_neutral(linear), 0.0f, 1.0f);
    case ToneMapper::Aces: return tone_map_aces(linear);
    case ToneMapper::Agx: return tone_map_agx(linear);
    case ToneMapper::None: break;
  }
  return glm::clamp(linear, 0.0f, 1.0f);
}

float srgb_encode(float linear) {
  const float c = std::clamp(linear, 0.0f, 1.0f);
  return c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}

float srgb_decode(float encoded) {
  const float c = std::clamp(encoded, 0.0f, 1.0f);
  return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

glm::vec3 tone_map_to_srgb(ToneMapper mapper, glm::vec3 linear, float exposure) {
  const glm::vec3 t = tone_map(mapper, glm::max(linear, glm::vec3(0.0f)) * exposure);
  return {srgb_encode(t.x), srgb_encode(t.y), srgb_encode(t.z)};
}

}  // namespace flythrough
