// The video codecs and containers `render -o OUT.mp4` and `encode` offer, as one table: each
// `--codec` name, the libavcodec encoder that makes it, its pixel format and range, and whether
// `--crf` and `--preset` apply; the container is chosen by the output's extension. Which codecs
// exist depends on how the installed libavcodec was built, so availability is asked at run time.
//
//   auto container = video_container_for("out/clip.webm");      // "webm"
//   auto codec = find_video_codec("av1");                        // or an error listing the ones there are
//   Status fits = check_container_holds(*container, *codec);    // ".mp4 cannot hold prores; ..."
#pragma once

#include "base/error.h"

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace flythrough {

struct VideoCodec {
  std::string name;          // the --codec value: "h264"
  std::string encoder;       // the libavcodec encoder that makes it: "libx264"
  std::string pixel_format;  // what is encoded: "yuv420p"
  bool full_range = false;   // levels 0-255 (true) or 16-235 / 16-240 (false, what players expect of YUV)
  bool rgb = false;          // coded as RGB (no YUV matrix): lossless ffv1
  bool has_crf = false;      // --crf applies (a constant-quality factor)
  int default_crf = 0, max_crf = 0;
  bool has_preset = false;  // --preset applies (x264 / x265 speed presets)
  bool even_size = false;   // chroma subsampling needs an even width and height
};

// The --codec names in the order they are documented: h264 hevc vp9 av1 prores ffv1.
std::vector<std::string> video_codec_names();

// The encoder names tried for a codec, best first (av1: libsvtav1, libaom-av1, librav1e).
using EncoderLookup = std::function<bool(const std::string& encoder)>;
// true when the installed libavcodec has that encoder.
bool libavcodec_has_encoder(const std::string& encoder);

// The codec `name` names, with the first of its encoders `has` finds. Unknown or unavailable:
// an error (where "--codec") naming the codecs that are available.
Result<VideoCodec> find_video_codec(const std::string& name, const EncoderLookup& has = libavcodec_has_encoder);
std::vector<std::string> available_video_codecs(const EncoderLookup& has = libavcodec_has_encoder);

// The extensions that make an output a video, and the libavformat muxer each one selects:
// .mp4 mp4, .mkv matroska, .mov mov, .webm webm (case-insensitive). nullopt: not a video name.
std::optional<std::string> video_container_for(const std::string& file);
bool is_video_file(const std::string& file);
// "mp4", "mkv", "mov", "webm": the extensions, for messages.
std::string video_extensions_text();

// The codec a container gets without --codec: h264, except vp9 for .webm (which cannot hold h264).
std::string default_codec_for(const std::string& container);

// Whether `container` can hold `codec`: an error (where "--codec") naming the extensions that can.
Status check_container_holds(const std::string& container, const VideoCodec& codec);

// The x264 / x265 speed presets --preset accepts, fastest first; "medium" is their default.
const std::vector<std::string>& video_presets();

}  // namespace flythrough
