// PNG encoding cost per 1280x720 frame: the CPU renderer's frame rate depends on it. Two kinds of
// content, since a flat colour would flatter every setting: a render-like frame (smooth sky
// gradient, a checkerboard ground in perspective with +-4 texture noise, smoothly shaded spheres)
// and a smooth gradient with +-6 noise on every sample (about the worst a rendered frame gets).
// Reports CPU ms per frame, file size and compression ratio.
//
//   bench_image                                  # synthetic frames
//   bench_image --frame=out/frame_00100.png      # also a real render, stretched to 1280x720
//   bench_image --benchmark_filter=Writer        # FrameWriter frames per second, 1 and 2 threads
#include "image/frame_writer.h"
#include "image/png_io.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <string>

namespace {

using flythrough::Image;
using flythrough::PngFilter;
using flythrough::PngOptions;
using flythrough::PngStrategy;

constexpr int kWidth = 1280, kHeight = 720;

uint8_t to_byte(double v) { return static_cast<uint8_t>(std::clamp(std::lround(v), 0L, 255L)); }

Image render_like_frame(int channels) {
  Image image = flythrough::make_image(kWidth, kHeight, channels);
  std::mt19937 random(42);
  std::uniform_real_distribution<double> texture_noise(-4, 4);
  const int horizon = kHeight * 2 / 5;
  const struct {
    double x, y, r;
    double rgb[3];
  } spheres[] = {{300, 420, 120, {200, 60, 50}}, {760, 470, 90, {60, 170, 80}}, {1050, 380, 60, {70, 90, 210}}};
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      double rgb[3];
      if (y < horizon) {  // sky: smooth, no texture
        const double t = double(y) / horizon, s = double(x) / kWidth;
        rgb[0] = 90 + 80 * t + 10 * s;
        rgb[1] = 140 + 60 * t;
        rgb[2] = 230 - 20 * t;
      } else {  // ground: checkerboard in perspective, darker far away, texture noise
        const double depth = 200.0 / (y - horizon + 1);
        const double u = (x - kWidth / 2.0) * depth / 100.0, v = depth * 10;
        const bool dark = (static_cast<long>(std::floor(u)) + static_cast<long>(std::floor(v))) & 1;
        const double shade = 0.55 + 0.45 * std::min(1.0, 1.0 / (depth + 0.3));
        const double base = dark ? 90 : 170;
        rgb[0] = base * shade + texture_noise(random);
        rgb[1] = (base - 20) * shade + texture_noise(random);
        rgb[2] = (base - 50) * shade + texture_noise(random);
      }
      for (const auto& s : spheres) {  // Lambert-shaded spheres lit from the upper left
        const double dx = (x - s.x) / s.r, dy = (y - s.y) / s.r, d2 = dx * dx + dy * dy;
        if (d2 >= 1) continue;
        const double nz = std::sqrt(1 - d2);
        const double light = std::max(0.0, -0.5 * dx - 0.5 * dy + 0.7 * nz);
        for (int c = 0; c < 3; ++c) rgb[c] = s.rgb[c] * (0.15 + 0.85 * light);
      }
      uint8_t* p = &image.pixels[(static_cast<size_t>(y) * kWidth + x) * channels];
      for (int c = 0; c < 3; ++c) p[c] = to_byte(rgb[c]);
      if (channels == 4) p[3] = y < horizon ? 0 : 255;  // transparent background where the sky is
    }
  return image;
}

Image noisy_gradient_frame(int channels) {
  Image image = flythrough::make_image(kWidth, kHeight, channels);
  std::mt19937 random(7);
  std::uniform_int_distribution<int> noise(-6, 6);
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      uint8_t* p = &image.pixels[(static_cast<size_t>(y) * kWidth + x) * channels];
      p[0] = to_byte(255.0 * x / kWidth + noise(random));
      p[1] = to_byte(255.0 * y / kHeight + noise(random));
      p[2] = to_byte(128 + 100 * std::sin(x * 0.01 + y * 0.02) + noise(random));
      if (channels == 4) p[3] = 255;
    }
  return image;
}

// A real frame given with --frame=<png>, stretched bilinearly to 1280x720 (kept as RGB or RGBA).
// Stretching, not tiling: tiles would repeat exactly within zlib's window and flatter LZ77.
Image fit_to_720p(const Image& source) {
  Image image = flythrough::make_image(kWidth, kHeight, source.channels);
  const auto at = [&](int x, int y, int c) {
    return double(source.pixels[(static_cast<size_t>(y) * source.width + x) * source.channels + c]);
  };
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      const double sx = std::max(0.0, (x + 0.5) * source.width / kWidth - 0.5);
      const double sy = std::max(0.0, (y + 0.5) * source.height / kHeight - 0.5);
      const int x0 = std::min(static_cast<int>(sx), source.width - 1), x1 = std::min(x0 + 1, source.width - 1);
      const int y0 = std::min(static_cast<int>(sy), source.height - 1), y1 = std::min(y0 + 1, source.height - 1);
      const double fx = sx - x0, fy = sy - y0;
      for (int c = 0; c < source.channels; ++c)
        image.pixels[(static_cast<size_t>(y) * kWidth + x) * source.channels + c] =
            to_byte((1 - fy) * ((1 - fx) * at(x0, y0, c) + fx * at(x1, y0, c)) +
                    fy * ((1 - fx) * at(x0, y1, c) + fx * at(x1, y1, c)));
    }
  return image;
}

Image given_frame;  // set once in main() before any benchmark runs

const Image& content(int kind, int channels) {
  static const Image frames[2][2] = {{render_like_frame(3), render_like_frame(4)},
                                     {noisy_gradient_frame(3), noisy_gradient_frame(4)}};
  if (kind == 2) return given_frame;
  return frames[kind][channels == 4 ? 1 : 0];
}

// args: content (0 render-like, 1 noisy gradient, 2 --frame), channels, zlib level, filter
// (PngFilter index), strategy (PngStrategy index).
void BM_EncodePng(benchmark::State& state) {
  const Image& image = content(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  const PngOptions options{static_cast<int>(state.range(2)), static_cast<PngFilter>(state.range(3)),
                           static_cast<PngStrategy>(state.range(4))};
  size_t bytes = 0;
  for (auto _ : state) {
    const flythrough::Result<std::vector<uint8_t>> encoded = flythrough::encode_png(image, options);
    if (!encoded.has_value()) {
      state.SkipWithError(encoded.error().message().c_str());
      return;
    }
    bytes = encoded->size();
    benchmark::DoNotOptimize(encoded->data());
  }
  state.counters["file_KiB"] = static_cast<double>(bytes) / 1024.0;
  state.counters["ratio"] = static_cast<double>(image.pixels.size()) / static_cast<double>(bytes);
}

void register_encode_benchmarks(const std::vector<int>& kinds) {
  const int sub = static_cast<int>(PngFilter::Sub), none = static_cast<int>(PngFilter::None),
            up = static_cast<int>(PngFilter::Up), paeth = static_cast<int>(PngFilter::Paeth),
            adaptive = static_cast<int>(PngFilter::Adaptive);
  const int lz = static_cast<int>(PngStrategy::Default), rle = static_cast<int>(PngStrategy::Rle),
            huffman = static_cast<int>(PngStrategy::HuffmanOnly);
  auto* b = benchmark::RegisterBenchmark("BM_EncodePng", BM_EncodePng);
  b->ArgNames({"content", "ch", "level", "filter", "strategy"})->Unit(benchmark::kMillisecond);
  // With --benchmark_repetitions, the fastest run: the least disturbed by other work on the machine.
  b->ComputeStatistics("min", [](const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); });
  for (int kind : kinds) {
    const int ch = kind == 2 ? given_frame.channels : 3;
    b->Args({kind, ch, 1, sub, lz});  // the setting
    b->Args({kind, ch, 1, sub, rle});
    b->Args({kind, ch, 1, sub, huffman});
    b->Args({kind, ch, 1, none, lz});
    b->Args({kind, ch, 1, up, lz});
    b->Args({kind, ch, 1, up, rle});
    b->Args({kind, ch, 1, paeth, lz});
    b->Args({kind, ch, 1, adaptive, lz});
    b->Args({kind, ch, 3, sub, lz});
    b->Args({kind, ch, 6, sub, lz});       // level 6 with the SUB filter
    b->Args({kind, ch, 6, adaptive, lz});  // libpng's defaults
    b->Args({kind, ch, 9, adaptive, lz});
    if (kind != 2) {
      b->Args({kind, 4, 1, sub, lz});  // RGBA (transparent background)
      b->Args({kind, 4, 1, sub, rle});
      b->Args({kind, 4, 6, adaptive, lz});
    }
  }
}

// Frames per second through FrameWriter (encode + atomic write into the temp folder) at the
// default options, for 1 and 2 encoder threads. args: threads.
void BM_FrameWriter(benchmark::State& state) {
  const Image& image = content(0, 3);
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "flythrough-bench-image";
  std::filesystem::create_directories(dir);
  const int frames_per_iteration = 16;
  for (auto _ : state) {
    flythrough::FrameWriter writer({.threads = static_cast<int>(state.range(0))});
    for (int i = 0; i < frames_per_iteration; ++i) {
      Image copy = image;  // the renderer hands over a new frame each time
      char name[32];
      std::snprintf(name, sizeof name, "frame_%05d.png", i);
      if (!writer.submit((dir / name).string(), std::move(copy))) break;
    }
    const flythrough::Status done = writer.finish();
    if (!done) {
      state.SkipWithError(done.error().message().c_str());
      break;
    }
  }
  std::filesystem::remove_all(dir);
  state.counters["frames_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations() * frames_per_iteration), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_FrameWriter)->ArgName("threads")->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// The cost of FileWriteOptions::sync for a 720p-sized file (~900 KiB). args: sync.
void BM_WriteFileAtomically(benchmark::State& state) {
  const std::vector<uint8_t> bytes(900 * 1024, 0x5a);
  const std::string path = (std::filesystem::temp_directory_path() / "flythrough-bench-sync.bin").string();
  for (auto _ : state) {
    const flythrough::Status s = flythrough::write_file_atomically(path, bytes, {.sync = state.range(0) != 0});
    if (!s) {
      state.SkipWithError(s.error().message().c_str());
      break;
    }
  }
  std::filesystem::remove(path);
}
BENCHMARK(BM_WriteFileAtomically)->ArgName("sync")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  std::vector<int> kinds = {0, 1};
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg.rfind("--frame=", 0) == 0) {
      const flythrough::Result<flythrough::Image> read = flythrough::read_png(arg.substr(8));
      if (!read.has_value()) {
        std::fprintf(stderr, "bench_image: %s\n", read.error().message().c_str());
        return 2;
      }
      given_frame = fit_to_720p(*read);
      kinds.push_back(2);
    } else {
      std::fprintf(stderr, "bench_image: unknown argument %s (expected --frame=<png> or --benchmark_*)\n", arg.c_str());
      return 2;
    }
  }
  register_encode_benchmarks(kinds);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
