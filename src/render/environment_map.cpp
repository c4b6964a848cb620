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
  const float theta = uv.y * kPi;                 // from +Y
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
  for (int y = 0; y < h; ++y) {
    const int y0 = std::min(2 * y, image.height - 1), y1 = std::min(2 * y + 1, image.height - 1);
    for (int x = 0; x < w; ++x) {
      const int x0 = std::min(2 * x, image.width - 1), x1 = std::min(2 * x + 1, image.width - 1);
      set_texel(out, x, y,
                0.25f * (texel(image, x0, y0) + texel(image, x1, y0) + texel(image, x0, y1) + texel(image, x1, y1)));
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

std::array<float, 9> sh_basis(glm::vec3 d) {
  return {0.282095f,
          0.488603f * d.y,
          0.488603f * d.z,
          0.488603f * d.x,
          1.092548f * d.x * d.y,
          1.092548f * d.y * d.z,
          0.315392f * (3.0f * d.z * d.z - 1.0f),
          1.092548f * d.x * d.z,
          0.546274f * (d.x * d.x - d.y * d.y)};
}

ShIrradiance irradiance_sh(const HdrImage& image) {
  std::array<glm::dvec3, 9> sum{};
  const double d_phi = 2.0 * std::numbers::pi / image.width, d_theta = std::numbers::pi / image.height;
  for (int y = 0; y < image.height; ++y) {
    const double theta = (y + 0.5) * d_theta;
    const double solid_angle = d_phi * d_theta * std::sin(theta);
    for (int x = 0; x < image.width; ++x) {
      const glm::vec2 uv((float(x) + 0.5f) / float(image.width), (float(y) + 0.5f) / float(image.height));
      const std::array<float, 9> basis = sh_basis(equirect_direction(uv));
      const glm::dvec3 radiance = glm::dvec3(texel(image, x, y)) * solid_angle;
      for (int i = 0; i < 9; ++i) sum[i] += radiance * double(basis[i]);
    }
  }
  // The clamped cosine's convolution: band l scales by pi, 2pi/3, pi/4.
  constexpr double kBand[9] = {std::numbers::pi,       2 * std::numbers::pi / 3, 2 * std::numbers::pi / 3,
                               2 * std::numbers::pi / 3, std::numbers::pi / 4,     std::numbers::pi / 4,
                               std::numbers::pi / 4,   std::numbers::pi / 4,     std::numbers::pi / 4};
  ShIrradiance sh;
  for (int i = 0; i < 9; ++i) sh.coefficients[i] = glm::vec3(sum[i] * kBand[i]);
  return sh;
}

glm::vec3 evaluate_irradiance(const ShIrradiance& sh, glm::vec3 normal) {
  const std::array<float, 9> basis = sh_basis(normal);
  glm::vec3 e(0.0f);
  for (int i = 0; i < 9; ++i) e += sh.coefficients[i] * basis[i];
  return glm::max(e, glm::vec3(0.0f));
}

}  // namespace flythrough
