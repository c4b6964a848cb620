#include "app/video_output.h"

#include "app/exit_codes.h"
#include "app/option_checks.h"
#include "app/signals.h"

#include "image/atomic_file.h"

#include <csignal>
#include <filesystem>
#include <iostream>

namespace flythrough {

namespace fs = std::filesystem;

void add_video_options(CLI::App* command, VideoArguments& a) {
  command
      ->add_option("--codec", a.codec,
                   "Video codec: h264 (default; vp9 for .webm), hevc, vp9, av1, prores, ffv1 (lossless RGB)")
      ->check(non_empty("leave --codec out for h264"));
  command
      ->add_option("--crf", a.crf,
                   "Video quality, lower is better: h264/hevc 0-51 (default 18), vp9/av1 0-63 (default 30)")
      ->check(integer_in(0, 63));
  command
      ->add_option("--preset", a.preset,
                   "x264/x265 speed preset for h264/hevc: ultrafast ... medium (default) ... veryslow")
      ->check(non_empty("leave --preset out for medium"));
}

std::string video_option_given(const VideoArguments& a) {
  if (!a.codec.empty()) return "--codec";
  if (a.crf) return "--crf";
  if (!a.preset.empty()) return "--preset";
  return "";
}

namespace {

Status check_quality_options(const VideoArguments& a, const VideoCodec& codec) {
  if (a.crf && !codec.has_crf)
    return fail("", "--crf", codec.name + " has no constant-quality factor; leave --crf out");
  if (a.crf && *a.crf > codec.max_crf)
    return fail(
        "", "--crf",
        "must be in 0.." + std::to_string(codec.max_crf) + " for " + codec.name + ", got " + std::to_string(*a.crf));
  if (!a.preset.empty() && !codec.has_preset)
    return fail("", "--preset", "applies to h264 and hevc (x264/x265 presets), not " + codec.name);
  if (a.preset.empty()) return {};
  for (const auto& name : video_presets())
    if (name == a.preset) return {};
  std::string names;
  for (const auto& name : video_presets()) names += (names.empty() ? "" : ", ") + name;
  return fail("", "--preset", "unknown preset " + quoted(a.preset) + "; presets: " + names);
}

}  // namespace

Result<VideoSettings> video_settings_for(const std::string& out, const VideoArguments& a, ImageSize size, double fps) {
  const auto container = video_container_for(out);
  if (!container) return fail(out, "-o", "not a video name: expected " + video_extensions_text());
  auto codec = find_video_codec(a.codec.empty() ? default_codec_for(*container) : a.codec);
  if (!codec) return fail(codec.error());
  // SVT-AV1 refuses frames under 64 pixels on a side; libaom-av1 takes any size.
  if (codec->encoder == "libsvtav1" && (size.width < 64 || size.height < 64) && libavcodec_has_encoder("libaom-av1"))
    codec->encoder = "libaom-av1";
  if (Status holds = check_container_holds(*container, *codec); !holds) return fail(holds.error());
  if (Status quality = check_quality_options(a, *codec); !quality) return fail(quality.error());
  if (codec->even_size && (size.width % 2 != 0 || size.height % 2 != 0))
    return fail("", "--size",
                codec->name + " in " + codec->pixel_format + " needs an even width and height, got " +
                    std::to_string(size.width) + "x" + std::to_string(size.height) + " (ffv1 takes any size)");
  VideoSettings settings;
  settings.codec = *codec;
  settings.container = *container;
  settings.crf = a.crf.value_or(codec->default_crf);
  settings.preset = a.preset.empty() ? "medium" : a.preset;
  settings.fps = fps;
  settings.width = size.width;
  settings.height = size.height;
  return settings;
}

Status prepare_video_output(const std::string& out, bool with_cameras) {
  const fs::path parent = fs::path(out).parent_path();
  std::error_code ec;
  if (!parent.empty()) fs::create_directories(parent, ec);
  if (!parent.empty() && (ec || !fs::is_directory(parent)))
    return fail(parent.string(), "output folder", "cannot create: " + (ec ? ec.message() : "not a directory"));
  if (Status ok = check_output_file(out); !ok) return ok;
  // OUT.cameras.json is written after the last frame: checked now, so it cannot fail the finished video.
  return with_cameras ? check_output_file(video_cameras_path(out)) : Status{};
}

std::string video_cameras_path(const std::string& out) {
  fs::path file(out);
  return (file.parent_path() / (file.stem().string() + ".cameras.json")).string();
}

std::string video_settings_text(const VideoSettings& s) {
  std::string text = s.codec.name + " (" + s.codec.encoder + ", " + s.codec.pixel_format +
                     (s.codec.full_range ? " full range" : " limited range");
  if (s.codec.has_crf) text += ", crf " + std::to_string(s.crf);
  if (s.codec.has_preset) text += ", " + s.preset;
  return text + ")";
}

namespace {

int interrupted_code(int signal, std::int64_t frames, const std::string& out) {
  std::cerr << "flythrough: " << (signal == SIGINT ? "interrupted" : "terminated") << "; ";
  if (frames == 0) std::cerr << "no frame was encoded, so no video was written\n";
  else
    std::cerr << "the " << frames << " frames encoded so far are finished into " << one_line(out)
              << " (a playable, shorter video)\n";
  return signal == SIGINT ? kExitInterrupted : kExitTerminated;
}

}  // namespace

int finish_video(VideoWriter& writer, const VideoEnd& end, std::int64_t* frames_out) {
  // A failed loop or reader: the frames so far are not what was asked for, so no file is kept.
  if (!end.outcome) {
    std::cerr << "flythrough: " << end.outcome.error().message() << "\n";
    writer.abandon();
    return end.bad_input ? kExitBadInput : kExitRuntime;
  }
  auto frames = writer.finish();
  if (!frames) {
    std::cerr << "flythrough: " << frames.error().message() << "\n";
    return kExitRuntime;
  }
  if (frames_out != nullptr) *frames_out = *frames;
  if (*frames > 0 && end.cameras) {
    const std::string cameras = video_cameras_path(end.out), text = end.cameras(*frames);
    Status written = text.empty() ? Status{} : write_file_atomically(cameras, text);
    if (!written) {
      std::cerr << "flythrough: " << written.error().message() << "\n";
      return kExitRuntime;
    }
  }
  const int signal = received_signal().load();
  if (signal == SIGINT || signal == SIGTERM) return interrupted_code(signal, *frames, end.out);
  return kExitOk;
}

}  // namespace flythrough
