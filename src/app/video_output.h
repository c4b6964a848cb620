// What `render -o OUT.mp4` and `encode DIR -o OUT.mp4` share: the video options (--codec, --crf,
// --preset), their checks (all exit 2 before anything is drawn or read), and the end of a video job:
// the summary or the interruption message, OUT.cameras.json beside the video, and the exit code.
//
//   VideoArguments video;  add_video_options(sub, video);                    // at registration
//   auto settings = video_settings_for(out, video, {1280, 720}, 30);         // exit 2 on error
//   auto writer = VideoWriter::create(out, *settings);  ... submit frames ...
//   return finish_video(*writer, {out, frames_sent, cameras_text, quiet});   // 0, 1, 130 or 143
#pragma once

#include "app/render_inputs.h"

#include "video/video_writer.h"

#include <CLI/CLI.hpp>

#include <functional>
#include <optional>
#include <string>

namespace flythrough {

struct VideoArguments {
  std::string codec;       // --codec; "": h264 (vp9 for .webm)
  std::optional<int> crf;  // --crf; the codec's default when absent
  std::string preset;      // --preset; "": medium
};

void add_video_options(CLI::App* command, VideoArguments& arguments);

// The first video option given, as its flag ("--codec"), or "" when none is: they need a video output.
std::string video_option_given(const VideoArguments& arguments);

// The settings for a video at `out` (its extension picks the container), or the one-line reason
// why not: an unavailable codec (naming those available), a container that cannot hold it, --crf
// out of the codec's range or for a codec without one, an unknown --preset, an odd size for a
// chroma-subsampled codec.
Result<VideoSettings> video_settings_for(const std::string& out, const VideoArguments& arguments, ImageSize size,
                                         double fps);

// Creates OUT's folder when missing and applies the output rule (check_output_file: a folder, link,
// FIFO, device or socket at the name is refused) to OUT and, `with_cameras`, to OUT.cameras.json:
// exit 2 checks, made before the first frame.
Status prepare_video_output(const std::string& out, bool with_cameras);

// OUT.cameras.json for OUT.mp4: "out/clip.mp4" -> "out/clip.cameras.json".
std::string video_cameras_path(const std::string& out);

struct VideoEnd {
  std::string out;
  Status outcome;          // the loop's or reader's failure, if any (exit 1 unless bad_input)
  bool bad_input = false;  // the failure was a bad frame file (exit 2)
  // cameras.json text for the first N frames encoded; no function, or "": none is written.
  std::function<std::string(std::int64_t frames)> cameras;
  bool quiet = false;
};

// Finishes the writer (its file appears under OUT only if complete), writes OUT.cameras.json, and
// says what happened: interrupted runs keep the frames encoded so far as a playable file and say so
// (130 / 143); a failure removes the file (1, or 2 for bad input). Returns the exit code, and the
// frames in the file through `frames` when it is not null.
int finish_video(VideoWriter& writer, const VideoEnd& end, std::int64_t* frames = nullptr);

// The settings in words for the summary line: "h264 (libx264, yuv420p limited range, crf 18, medium)".
std::string video_settings_text(const VideoSettings& settings);

}  // namespace flythrough
