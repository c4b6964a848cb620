// ffprobe and ffmpeg for the video tests: what a player would read of a file (codec, frames counted
// by decoding, frame rate, duration, color tags) and its frames decoded to RGB, plus PSNR.
#pragma once

#include "app/run_command.h"
#include "image/image.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>

namespace flythrough::test {

// stdout of a shell command (stderr discarded), or nullopt when it exits non-zero.
inline std::optional<std::string> capture(const std::string& command) {
  FILE* pipe = ::popen((command + " 2>/dev/null").c_str(), "r");
  if (pipe == nullptr) return std::nullopt;
  std::string out;
  char buffer[65536];
  for (size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) out.append(buffer, n);
  const int status = ::pclose(pipe);
  if (status != 0) return std::nullopt;
  return out;
}

inline bool have_ffmpeg() { return capture("ffprobe -version").has_value() && capture("ffmpeg -version").has_value(); }

// The tests' renders: 64x36 at 5 fps (the default path is then 151 frames), 2x MSAA, quiet.
inline const std::string kTiny = " --size 64x36 --fps 5 --samples 2 --quiet";

// Tests that read files back with ffprobe / ffmpeg, which scripts/install-deps.sh installs.
class NeedsFfmpeg : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!have_ffmpeg()) GTEST_FAIL() << "ffprobe / ffmpeg not found: scripts/install-deps.sh installs Debian's ffmpeg";
  }
};

// `frames` (a --frames spec) of the default path rendered at kTiny as PNGs into `dir`.
inline bool render_pngs(const std::filesystem::path& dir, const std::string& frames) {
  return run_flythrough("render -o " + dir.string() + kTiny + " --frames " + frames).exit_code == 0;
}

// The first video stream as ffprobe sees it, frames counted by decoding (nb_read_frames), plus the
// container's duration as "format_duration".
inline nlohmann::json probe(const std::filesystem::path& file) {
  const auto out = capture(
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=codec_name,pix_fmt,nb_read_frames,r_frame_rate,avg_frame_rate,color_range,"
      "color_space,color_primaries,color_transfer:format=duration -of json '" +
      file.string() + "'");
  if (!out) return nlohmann::json();
  const auto json = nlohmann::json::parse(*out);
  nlohmann::json stream = json["streams"][0];
  stream["format_duration"] = std::stod(json["format"]["duration"].get<std::string>());
  return stream;
}

// Frame `index` (0-based, in display order) decoded to RGB24. YUV is converted with the BT.709
// matrix from limited range, as the file is tagged, so the test does not depend on ffmpeg's defaults.
inline std::optional<Image> decode_frame(const std::filesystem::path& file, int index, int width, int height,
                                         bool yuv) {
  const std::string convert = yuv ? "scale=in_color_matrix=bt709:in_range=tv:out_range=pc:"
                                    "flags=bicubic+accurate_rnd+full_chroma_int,"
                                  : "";
  const auto out = capture("ffmpeg -v error -i '" + file.string() + "' -vf \"select=eq(n\\," + std::to_string(index) +
                           ")," + convert + "format=rgb24\" -vsync 0 -frames:v 1 -f rawvideo -");
  if (!out || out->size() != size_t(width) * size_t(height) * 3) return std::nullopt;
  Image image = make_image(width, height, 3);
  image.pixels.assign(out->begin(), out->end());
  return image;
}

// The Y plane of frame `index` as stored (limited range), one byte a pixel: what video PSNR is
// usually quoted on, since 4:2:0 halves the chroma resolution whatever the quality setting.
inline std::optional<Image> decode_luma(const std::filesystem::path& file, int index, int width, int height) {
  const auto out = capture("ffmpeg -v error -i '" + file.string() + "' -vf \"select=eq(n\\," + std::to_string(index) +
                           "),extractplanes=y\" -vsync 0 -frames:v 1 -f rawvideo -pix_fmt gray -");
  if (!out || out->size() != size_t(width) * size_t(height)) return std::nullopt;
  Image image{width, height, 1, {}};
  image.pixels.assign(out->begin(), out->end());
  return image;
}

// BT.709 luma of an RGB image in limited range (16-235), rounded: what the encoder's Y plane holds.
inline Image luma_of(const Image& rgb) {
  Image y{rgb.width, rgb.height, 1, std::vector<uint8_t>(size_t(rgb.width) * size_t(rgb.height))};
  for (size_t i = 0; i < y.pixels.size(); ++i) {
    const uint8_t* p = &rgb.pixels[i * 3];
    const double full = 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
    y.pixels[i] = uint8_t(std::lround(16 + full * 219.0 / 255.0));
  }
  return y;
}

// The mean signed difference a - b of one channel of RGB images: a wrong matrix or range shows here.
inline double channel_bias(const Image& a, const Image& b, int channel) {
  double sum = 0;
  for (size_t i = size_t(channel); i < a.pixels.size() && i < b.pixels.size(); i += 3)
    sum += double(a.pixels[i]) - double(b.pixels[i]);
  return sum / double(a.pixels.size() / 3);
}

// PSNR in dB over all bytes (infinity when identical).
inline double psnr(const Image& a, const Image& b) {
  double sum = 0;
  for (size_t i = 0; i < a.pixels.size() && i < b.pixels.size(); ++i) {
    const double d = double(a.pixels[i]) - double(b.pixels[i]);
    sum += d * d;
  }
  const double mse = sum / double(a.pixels.size());
  return mse == 0 ? INFINITY : 10 * std::log10(255.0 * 255.0 / mse);
}

}  // namespace flythrough::test
