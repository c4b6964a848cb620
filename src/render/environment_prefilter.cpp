// The split-sum pieces of environment_map.h that integrate the GGX lobe: the BRDF table and the
// prefiltered specular chain.
#include "render/environment_map.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <numbers>
#include <thread>

namespace flythrough {

namespace {

constexpr float kPi = std::numbers::pi_v<float>;

// The i-th of n Hammersley points in [0, 1)^2.
glm::vec2 hammersley(std::uint32_t i, std::uint32_t n) {
  std::uint32_t bits = i;
  bits = (bits << 16u) | (bits >> 16u);
  bits = ((bits & 0x55555555u) << 1u) | ((bits & 0xAAAAAAAAu) >> 1u);
  bits = ((bits & 0x33333333u) << 2u) | ((bits & 0xCCCCCCCCu) >> 2u);
  bits = ((bits & 0x0F0F0F0Fu) << 4u) | ((bits & 0xF0F0F0F0u) >> 4u);
  bits = ((bits & 0x00FF00FFu) << 8u) | ((bits & 0xFF00FF00u) >> 8u);
  return {float(i) / float(n), float(bits) * 2.3283064365386963e-10f};
}

// A GGX half vector about +Z, distributed as D(h) (n.h).
glm::vec3 ggx_half_vector(glm::vec2 xi, float a2) {
  const float phi = 2.0f * kPi * xi.x;
  const float cos_theta = std::sqrt((1.0f - xi.y) / (1.0f + (a2 - 1.0f) * xi.y));
  const float sin_theta = std::sqrt(std::max(0.0f, 1.0f - cos_theta * cos_theta));
  return {sin_theta * std::cos(phi), sin_theta * std::sin(phi), cos_theta};
}

float ggx_distribution(float n_dot_h, float a2) {
  const float d = n_dot_h * n_dot_h * (a2 - 1.0f) + 1.0f;
  return a2 / (kPi * d * d);
}

// Height-correlated Smith V = G / (4 n.l n.v), as shaders/pbr.frag.
float smith_visibility(float n_dot_l, float n_dot_v, float a2) {
  const float gv = n_dot_l * std::sqrt(n_dot_v * n_dot_v * (1.0f - a2) + a2);
  const float gl = n_dot_v * std::sqrt(n_dot_l * n_dot_l * (1.0f - a2) + a2);
  const float s = gv + gl;
  return s > 0.0f ? 0.5f / s : 0.0f;
}

// A box-filtered pyramid of the level-0 image, read trilinearly by level of detail.
struct Pyramid {
  std::vector<HdrImage> levels;
  glm::vec3 sample(glm::vec2 uv, float lod) const {
    lod = std::clamp(lod, 0.0f, float(levels.size() - 1));
    const int l0 = int(lod);
    const int l1 = std::min(l0 + 1, int(levels.size()) - 1);
    const float t = lod - float(l0);
    const glm::vec3 a = sample_equirect(levels[l0], uv);
    return t > 0.0f ? a + (sample_equirect(levels[l1], uv) - a) * t : a;
  }
};

// One importance sample in the lobe's frame (N = V = +Z): direction, weight n.l, pyramid level.
struct LobeSample {
  glm::vec3 l;
  float weight;
  float lod;
};

std::vector<LobeSample> lobe_samples(float roughness, int count, int base_width) {
  const float a2 = std::max(roughness * roughness * roughness * roughness, 1e-8f);
  const float texel_solid_angle = 4.0f * kPi / (float(base_width) * float(base_width / 2));
  std::vector<LobeSample> samples;
  for (int i = 0; i < count; ++i) {
    const glm::vec3 h = ggx_half_vector(hammersley(std::uint32_t(i), std::uint32_t(count)), a2);
    const glm::vec3 l = 2.0f * h.z * h - glm::vec3(0, 0, 1);
    if (l.z <= 0.0f) continue;
    const float pdf = ggx_distribution(h.z, a2) / 4.0f;  // of l, with v.h = n.h when V = N
    const float sample_solid_angle = 1.0f / (float(count) * pdf + 1e-6f);
    // +1: a level coarser than the solid angles' ratio hides the sample pattern (Colbert & Krivanek).
    const float lod = 0.5f * std::log2(sample_solid_angle / texel_solid_angle) + 1.0f;
    samples.push_back({l, l.z, lod});
  }
  return samples;
}

void filter_rows(const Pyramid& pyramid, const std::vector<LobeSample>& samples, HdrImage& out, int row_begin,
                 int row_end) {
  for (int y = row_begin; y < row_end; ++y) {
    for (int x = 0; x < out.width; ++x) {
      const glm::vec3 n =
          equirect_direction({(float(x) + 0.5f) / float(out.width), (float(y) + 0.5f) / float(out.height)});
      // A tangent frame about n (any: the lobe is isotropic).
      const glm::vec3 helper = std::abs(n.y) < 0.999f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
      const glm::vec3 t = glm::normalize(glm::cross(helper, n));
      const glm::vec3 b = glm::cross(n, t);
      glm::vec3 sum(0.0f);
      float weight = 0.0f;
      for (const LobeSample& s : samples) {
        const glm::vec3 l = t * s.l.x + b * s.l.y + n * s.l.z;
        sum += pyramid.sample(equirect_uv(l), s.lod) * s.weight;
        weight += s.weight;
      }
      float* p = &out.rgb[(std::size_t(y) * std::size_t(out.width) + std::size_t(x)) * 3];
      const glm::vec3 c = weight > 0.0f ? sum / weight : glm::vec3(0.0f);
      p[0] = c.x;
      p[1] = c.y;
      p[2] = c.z;
    }
  }
}

}  // namespace

glm::vec2 integrate_specular_brdf(float n_dot_v, float roughness, int samples) {
  n_dot_v = std::clamp(n_dot_v, 1e-4f, 1.0f);
  const float a2 = std::max(roughness * roughness * roughness * roughness, 1e-8f);
  const glm::vec3 v(std::sqrt(1.0f - n_dot_v * n_dot_v), 0.0f, n_dot_v);
  double scale = 0.0, bias = 0.0;
  for (int i = 0; i < samples; ++i) {
    const glm::vec3 h = ggx_half_vector(hammersley(std::uint32_t(i), std::uint32_t(samples)), a2);
    const float v_dot_h = glm::dot(v, h);
    const glm::vec3 l = 2.0f * v_dot_h * h - v;
    if (l.z <= 0.0f || v_dot_h <= 0.0f) continue;
    // D V F n.l / pdf(l), pdf(l) = D n.h / (4 v.h).
    const float g = smith_visibility(l.z, n_dot_v, a2) * 4.0f * v_dot_h * l.z / h.z;
    const float m = 1.0f - v_dot_h;
    const float fc = m * m * m * m * m;
    scale += (1.0f - fc) * g;
    bias += fc * g;
  }
  return {float(scale / samples), float(bias / samples)};
}

std::vector<glm::vec2> specular_brdf_table(int size, int samples) {
  std::vector<glm::vec2> table(std::size_t(size) * std::size_t(size));
  for (int j = 0; j < size; ++j) {
    for (int i = 0; i < size; ++i) {
      table[std::size_t(j) * std::size_t(size) + std::size_t(i)] =
          integrate_specular_brdf((float(i) + 0.5f) / float(size), (float(j) + 0.5f) / float(size), samples);
    }
  }
  return table;
}

PrefilteredEnvironment prefilter_environment(const HdrImage& source, const PrefilterSettings& settings) {
  const auto start = std::chrono::steady_clock::now();
  const std::clock_t cpu_start = std::clock();
  const int levels = std::max(1, settings.levels);
  const int width = std::max(settings.width, 2 << levels);
  Pyramid pyramid;
  std::optional<EnvironmentSun> sun;
  HdrImage clamped;  // the sun leaves the maps before any filtering spreads it
  if (settings.sun_threshold > 0.0f) {
    clamped = source;
    sun = extract_sun(clamped, settings.sun_threshold);
  }
  pyramid.levels.push_back(resample_equirect(sun ? clamped : source, width));
  while (pyramid.levels.back().width > 4) pyramid.levels.push_back(downsample_equirect(pyramid.levels.back()));

  PrefilteredEnvironment env;
  env.sun = sun;
  env.levels.push_back(pyramid.levels[0]);
  const unsigned hardware = std::max(1u, std::thread::hardware_concurrency());
  const int threads = settings.threads > 0 ? settings.threads : int(hardware);
  for (int k = 1; k < levels; ++k) {
    const float roughness = float(k) / float(levels - 1);
    // Sharp lobes read fine pyramid levels over few texels: fewer samples suffice.
    const int count = std::min(settings.samples, 8 << k);
    const std::vector<LobeSample> samples = lobe_samples(roughness, count, width);
    HdrImage out{width >> k, std::max(1, (width >> k) / 2), {}};
    out.rgb.assign(std::size_t(out.width) * std::size_t(out.height) * 3, 0.0f);
    std::vector<std::thread> workers;
    const int n = std::min(threads, out.height);
    for (int t = 0; t < n; ++t) {
      workers.emplace_back(filter_rows, std::cref(pyramid), std::cref(samples), std::ref(out), out.height * t / n,
                           out.height * (t + 1) / n);
    }
    for (std::thread& w : workers) w.join();
    env.levels.push_back(std::move(out));
  }
  const auto small =
      std::find_if(pyramid.levels.begin(), pyramid.levels.end(), [](const HdrImage& l) { return l.width <= 128; });
  env.irradiance = irradiance_map(small == pyramid.levels.end() ? pyramid.levels.back() : *small, kIrradianceMapWidth);
  env.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  env.cpu_seconds = double(std::clock() - cpu_start) / CLOCKS_PER_SEC;
  return env;
}

}  // namespace flythrough
