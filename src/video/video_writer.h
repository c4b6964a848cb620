// VideoWriter: a video file made on a thread of its own while the caller renders the next frames.
// The caller submits frames in order into a bounded queue (submit blocks while it is full, so a
// slow encoder holds at most queue_capacity frames in memory); the encoder thread converts and
// encodes them (video_encoder.h) into a temporary file beside the output (atomic_file.h's
// StreamingFile), and finish() renames it to the final name once the trailer is written. A writer
// destroyed without finish(), or a failed one, removes the temporary: the final name only ever holds
// a complete, playable file. A file of zero frames is not playable, so finish() then writes none.
//
//   auto writer = VideoWriter::create("out/clip.mp4", settings);
//   for (...) if (Status s = (*writer)->submit(render(k)); !s) break;   // an encoder failure
//   Result<std::int64_t> frames = (*writer)->finish();                  // frames in the file
#pragma once

#include "base/error.h"
#include "image/atomic_file.h"
#include "image/image.h"
#include "video/video_encoder.h"

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

namespace flythrough {

class VideoWriter {
 public:
  // Creates the temporary file and opens the encoder (errors: the file cannot be created, the
  // encoder refuses the settings). Frames then go through the queue.
  [[nodiscard]] static Result<std::unique_ptr<VideoWriter>> create(const std::string& path,
                                                                   const VideoSettings& settings,
                                                                   int queue_capacity = 4);
  ~VideoWriter();  // stops the thread and removes the temporary unless finish() committed it
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  // Queues the next frame, blocking while the queue is full; fails at once after an encoder failure.
  [[nodiscard]] Status submit(Image&& frame);
  // Encodes what is queued, finishes the file and renames it to the final name: the frames in it.
  // With no frame submitted, nothing is written and the result is 0. Call once.
  [[nodiscard]] Result<std::int64_t> finish();
  // Stops encoding and removes the temporary: nothing is written under the final name.
  void abandon();

  const std::string& path() const { return file_.path(); }
  double encoder_seconds() const;  // time the encoder thread spent converting and encoding

 private:
  VideoWriter(StreamingFile file, std::unique_ptr<VideoEncoder> encoder, int queue_capacity);
  void run();
  void stop_thread();

  StreamingFile file_;
  std::unique_ptr<VideoEncoder> encoder_;
  const int queue_capacity_;
  mutable std::mutex mutex_;
  std::condition_variable has_frame_, has_space_;
  std::deque<Image> queue_;
  bool closing_ = false;
  std::optional<Error> failure_;  // the encoder's first error
  double encoder_seconds_ = 0;
  std::thread thread_;
};

}  // namespace flythrough
