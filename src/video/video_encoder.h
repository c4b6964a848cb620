// VideoEncoder: RGB frames into one video stream in one container file, through libavcodec /
// libavformat, on the caller's thread (video_writer.h runs it on a thread of its own). Frame n is
// shown at n / fps for 1 / fps (constant frame rate: the time base is 1 / fps as a rational, so
// 29.97 is 30000/1001), and the stream says BT.709 primaries, transfer and matrix and its range
// (limited for the YUV codecs, full for RGB ffv1). The bytes go to a file descriptor the caller
// opened (a temporary; video_writer.h renames it), which must be seekable: .mp4 and .mov move the
// index to the front when finished (+faststart) and read the file back through `reread_path` to do so.
//
//   VideoSettings settings{.codec = *find_video_codec("h264"), .container = "mp4", .crf = 18,
//                          .fps = 30, .width = 1280, .height = 720};
//   auto encoder = VideoEncoder::open(fd, temp_path, settings);
//   for (const Image& frame : frames) if (Status s = (*encoder)->add(frame); !s) return s;
//   Status done = (*encoder)->finish();   // flushes the encoder, writes the trailer
#pragma once

#include "base/error.h"
#include "image/image.h"
#include "video/video_codecs.h"

#include <cstdint>
#include <memory>
#include <string>

namespace flythrough {

struct VideoSettings {
  VideoCodec codec;
  std::string container = "mp4";  // a libavformat muxer: video_container_for()
  int crf = 18;                   // used when codec.has_crf
  std::string preset = "medium";  // used when codec.has_preset
  double fps = 30;
  int width = 0, height = 0;
};

class VideoEncoder {
 public:
  // `reread_path` is the file `fd` writes, for muxers that read it back (mp4/mov faststart).
  // Errors name `reread_path`: the encoder or muxer that refused, and libav's reason.
  [[nodiscard]] static Result<std::unique_ptr<VideoEncoder>> open(int fd, const std::string& reread_path,
                                                                  const VideoSettings& settings);
  ~VideoEncoder();
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  // Encodes the next frame: RGB8 or RGBA8 (alpha ignored) of the settings' size.
  [[nodiscard]] Status add(const Image& frame);
  // Drains the encoder and writes the container's trailer; afterwards the file is playable.
  [[nodiscard]] Status finish();
  std::int64_t frames() const;

 private:
  struct State;
  explicit VideoEncoder(std::unique_ptr<State> state);
  std::unique_ptr<State> state_;
};

// The message of a libav error code ("Invalid argument"), for errors.
std::string libav_error_text(int code);

}  // namespace flythrough
