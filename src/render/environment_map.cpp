#include "render/environment_map.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace flythrough {

namespace {

constexpr float kPi = std::numbers::pi_v<float>;

glm::vec3 texel(const HdrImage& image, int x, int y) {
  const float* p = &image.rgb[(std::size_t(y) * std::size_t(image.width) + std::size_t(x)) * 3];
  return {p[0], p[1], p[2]};
}

void set_texel(HdrImage& image, int x, int y, glm::vec3 c) {
  float* p = &image.rgb[(std::size_t(y) * std::size_t(image.width) + std::size_t(x)) * 3];
  p[0] = c.x;
  p[1] = c.y;
  p[2] = c.z;
}

HdrImage blank(int width, int height) {
  return HdrImage{width, height, std::vector<float>(std::size_t(width) * std::size_t(height) * 3, 0.0f)};
}

}  // namespace

glm::vec2 equirect_uv(glm::vec3 d) {
  const float u = 0.5f + std::atan2(d.z, d.x) / (2.0f * kPi);
  const float v = std::acos(std::clamp(d.y, -1.0f, 1.0f)) / kPi;
  return {u, v};
}

glm::vec3 equirect_direction(glm::vec2 uv) {
  const float phi = (uv.x - 0.5f) * 2.0f * kPi;  // atan2(z, x)
  const float theta = uv.y * kPi;                // from +Y
  const float s = std::sin(theta);
  return {s * std::cos(phi), std::cos(theta), s * std::sin(phi)};
}

glm::vec3 sample_equirect(const HdrImage& image, glm::vec2 uv) {
  const float fx = uv.x * float(image.width) - 0.5f;
  const float fy = std::clamp(uv.y * float(image.height) - 0.5f, 0.0f, float(image.height - 1));
  const float x0f = std::floor(fx), y0f = std::floor(fy);
  const float tx = fx - x0f, ty = fy - y0f;
  const int w = image.width;
  const int x0 = ((int(x0f) % w) + w) % w, x1 = (x0 + 1) % w;
  const int y0 = int(y0f), y1 = std::min(y0 + 1, image.height - 1);
  const glm::vec3 top = texel(image, x0, y0) * (1.0f - tx) + texel(image, x1, y0) * tx;
  const glm::vec3 bottom = texel(image, x0, y1) * (1.0f - tx) + texel(image, x1, y1) * tx;
  return top * (1.0f - ty) + bottom * ty;
}

HdrImage downsample_equirect(const HdrImage& image) {
  const int w = std::max(1, image.width / 2), h = std::max(1, image.height / 2);
  HdrImage out = blank(w, h);
  const auto row_weight = [&](int row) {  // a row's solid angle is proportional to sin(theta)
    return float(std::sin(std::numbers::pi * (row + 0.5) / image.height));
  };
  for (int y = 0; y < h; ++y) {
    const int y0 = std::min(2 * y, image.height - 1), y1 = std::min(2 * y + 1, image.height - 1);
    // Rows weighted by solid angle, so what lies near a pole keeps its flux: an equal-weight box
    // doubled the irradiance of a zenith sun in 2 halvings (Prefilter.DownsamplingKeepsTheFluxNearAPole).
    const float w0 = row_weight(y0), w1 = y1 == y0 ? 0.0f : row_weight(y1);
    const float scale = 0.5f / (w0 + w1);
    for (int x = 0; x < w; ++x) {
      const int x0 = std::min(2 * x, image.width - 1), x1 = std::min(2 * x + 1, image.width - 1);
      set_texel(out, x, y,
                scale * (w0 * (texel(image, x0, y0) + texel(image, x1, y0)) +
                         w1 * (texel(image, x0, y1) + texel(image, x1, y1))));
    }
  }
  return out;
}

HdrImage resample_equirect(const HdrImage& image, int width) {
  const int height = std::max(1, width / 2);
  if (image.width == width && image.height == height) return image;
  if (image.width >= 2 * width && image.height >= 2 * height) {
    return resample_equirect(downsample_equirect(image), width);
  }
  HdrImage out = blank(width, height);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const glm::vec2 uv((float(x) + 0.5f) / float(width), (float(y) + 0.5f) / float(height));
      set_texel(out, x, y, sample_equirect(image, uv));
    }
  }
  return out;
}

HdrImage irradiance_map(const HdrImage& source, int width) {
  // Each source texel once: its direction and radiance times its exact solid angle (the band's
  // dphi (cos theta0 - cos theta1), so a constant radiance sums to 4pi L).
  struct Flux {
    glm::vec3 direction;
    glm::dvec3 flux;
  };
  std::vector<Flux> texels;
  texels.reserve(std::size_t(source.width) * std::size_t(source.height));
  const double d_phi = 2.0 * std::numbers::pi / source.width;
  for (int y = 0; y < source.height; ++y) {
    const double theta0 = std::numbers::pi * y / source.height, theta1 = std::numbers::pi * (y + 1) / source.height;
    const double solid_angle = d_phi * (std::cos(theta0) - std::cos(theta1));
    for (int x = 0; x < source.width; ++x) {
      const glm::vec3 radiance = texel(source, x, y);
      if (radiance == glm::vec3(0.0f)) continue;
      const glm::vec2 uv((float(x) + 0.5f) / float(source.width), (float(y) + 0.5f) / float(source.height));
      texels.push_back({equirect_direction(uv), glm::dvec3(radiance) * solid_angle});
    }
  }
  HdrImage out = blank(width, width / 2 + 1);
  for (int y = 0; y < out.height; ++y) {
    const float v = float(y) / float(std::max(1, out.height - 1));  // from pole to pole
    for (int x = 0; x < out.width; ++x) {
      const glm::vec3 n = equirect_direction({(float(x) + 0.5f) / float(out.width), v});
      glm::dvec3 sum(0.0);
      for (const Flux& t : texels) {
        const float c = glm::dot(n, t.direction);
        if (c > 0.0f) sum += t.flux * double(c);
      }
      set_texel(out, x, y, glm::vec3(sum));
    }
  }
  return out;
}

glm::vec3 evaluate_irradiance(const HdrImage& map, glm::vec3 normal) {
  const glm::vec2 uv = equirect_uv(normal);
  return sample_equirect(map, {uv.x, (uv.y * float(map.height - 1) + 0.5f) / float(map.height)});
}

}  // namespace flythrough
