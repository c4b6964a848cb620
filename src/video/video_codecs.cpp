#include "video/video_codecs.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
}

#include <algorithm>
#include <array>
#include <cctype>
#include <filesystem>

namespace flythrough {

namespace {

struct CodecRow {
  VideoCodec codec;                   // encoder left empty: chosen from `encoders`
  std::vector<std::string> encoders;  // best first
};

const std::vector<CodecRow>& codec_table() {
  // CRF defaults: 18 for x264 (visually lossless for rendered frames) and x265; 30 for VP9 and
  // AV1, whose scales run to 63 (their encoders' documented middle-high quality).
  static const std::vector<CodecRow> table = {
      {{"h264", "", "yuv420p", false, false, true, 18, 51, true, true}, {"libx264"}},
      {{"hevc", "", "yuv420p", false, false, true, 18, 51, true, true}, {"libx265"}},
      {{"vp9", "", "yuv420p", false, false, true, 30, 63, false, true}, {"libvpx-vp9"}},
      {{"av1", "", "yuv420p", false, false, true, 30, 63, false, true}, {"libsvtav1", "libaom-av1", "librav1e"}},
      {{"prores", "", "yuv422p10le", false, false, false, 0, 0, false, true}, {"prores_ks"}},
      {{"ffv1", "", "bgr0", true, true, false, 0, 0, false, false}, {"ffv1"}},
  };
  return table;
}

struct ContainerRow {
  const char* extension;
  const char* muxer;
};
constexpr std::array<ContainerRow, 4> kContainers{
    {{"mp4", "mp4"}, {"mkv", "matroska"}, {"mov", "mov"}, {"webm", "webm"}}};

// "a, b or c"
std::string joined(const std::vector<std::string>& names, const char* last = " or ") {
  std::string text;
  for (size_t i = 0; i < names.size(); ++i) text += (i == 0 ? "" : i + 1 == names.size() ? last : ", ") + names[i];
  return text;
}

AVCodecID codec_id_of(const VideoCodec& codec) {
  const AVCodec* encoder = avcodec_find_encoder_by_name(codec.encoder.c_str());
  return encoder == nullptr ? AV_CODEC_ID_NONE : encoder->id;
}

}  // namespace

std::vector<std::string> video_codec_names() {
  std::vector<std::string> names;
  for (const auto& row : codec_table()) names.push_back(row.codec.name);
  return names;
}

bool libavcodec_has_encoder(const std::string& encoder) {
  return avcodec_find_encoder_by_name(encoder.c_str()) != nullptr;
}

std::vector<std::string> available_video_codecs(const EncoderLookup& has) {
  std::vector<std::string> names;
  for (const auto& row : codec_table())
    if (std::any_of(row.encoders.begin(), row.encoders.end(), has)) names.push_back(row.codec.name);
  return names;
}

Result<VideoCodec> find_video_codec(const std::string& name, const EncoderLookup& has) {
  const auto row =
      std::find_if(codec_table().begin(), codec_table().end(), [&](const CodecRow& r) { return r.codec.name == name; });
  const std::string available = joined(available_video_codecs(has));
  const std::string choices = available.empty() ? "this libavcodec has none of them"
                                                : "available: " + joined(available_video_codecs(has), ", ");
  if (row == codec_table().end())
    return fail("", "--codec",
                "unknown codec " + quoted(name) + " (codecs: " + joined(video_codec_names(), ", ") + "); " + choices);
  for (const auto& encoder : row->encoders) {
    if (!has(encoder)) continue;
    VideoCodec codec = row->codec;
    codec.encoder = encoder;
    return codec;
  }
  return fail("", "--codec",
              name + " is not available: this libavcodec has no " + joined(row->encoders) + " encoder; " + choices);
}

std::optional<std::string> video_container_for(const std::string& file) {
  std::string extension = std::filesystem::path(file).extension().string();
  if (extension.size() < 2) return std::nullopt;
  extension.erase(0, 1);
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  for (const auto& row : kContainers)
    if (extension == row.extension) return std::string(row.muxer);
  return std::nullopt;
}

bool is_video_file(const std::string& file) { return video_container_for(file).has_value(); }

std::string video_extensions_text() { return ".mp4, .mkv, .mov or .webm"; }

std::string default_codec_for(const std::string& container) { return container == "webm" ? "vp9" : "h264"; }

Status check_container_holds(const std::string& container, const VideoCodec& codec) {
  const AVCodecID id = codec_id_of(codec);
  const auto holds = [&](const char* muxer) {
    const AVOutputFormat* format = av_guess_format(muxer, nullptr, nullptr);
    return format != nullptr && id != AV_CODEC_ID_NONE && avformat_query_codec(format, id, FF_COMPLIANCE_NORMAL) == 1;
  };
  if (holds(container.c_str())) return {};
  std::vector<std::string> can;
  std::string extension = container;
  for (const auto& row : kContainers) {
    if (holds(row.muxer)) can.push_back(std::string(".") + row.extension);
    if (container == row.muxer) extension = row.extension;
  }
  return fail("", "--codec",
              "." + extension + " cannot hold " + codec.name + "; use " +
                  (can.empty() ? std::string("another codec") : joined(can)) + " for " + codec.name);
}

const std::vector<std::string>& video_presets() {
  static const std::vector<std::string> presets = {"ultrafast", "superfast", "veryfast", "faster",   "fast",
                                                   "medium",    "slow",      "slower",   "veryslow", "placebo"};
  return presets;
}

}  // namespace flythrough
