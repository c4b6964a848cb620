// FrameWriter: encodes and writes PNG frames (or any other file, through submit_task) on background threads while
// the renderer draws the
// next ones. The queue is bounded, so a 10,000-frame render holds at most
// queue_capacity + threads images (plus the one the caller is filling) however slow the disk is:
// submit() blocks while the queue is full. Every file is written atomically (atomic_file.h). The
// first failure stops the writer: queued frames are dropped, later submits fail at once with that
// error, and finish() returns it.
//
//   flythrough::FrameWriter writer({.threads = 2});
//   for (int i = 0; i < frames; ++i) {
//     flythrough::Status s = writer.submit(frame_path(i), render(i));
//     if (!s) break;  // a frame failed earlier (disk full, ...): stop rendering
//   }
//   flythrough::Status done = writer.finish();  // waits for the last frames
#pragma once

#include "image/atomic_file.h"
#include "image/image.h"
#include "image/png_io.h"

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace flythrough {

struct FrameWriterOptions {
  int threads = 0;         // encoder threads; <= 0: std::thread::hardware_concurrency(), at least 1
  int queue_capacity = 0;  // frames waiting for a thread; <= 0: 2 * threads, enough to keep all busy
  PngOptions png{};
  FileWriteOptions file{};
};

struct FrameWriterCounts {
  uint64_t submitted = 0;  // accepted by submit()
  uint64_t written = 0;    // complete files on disk
  uint64_t failed = 0;     // attempted and failed (the first of them is finish()'s error)
  uint64_t dropped = 0;    // accepted but never attempted because an earlier frame failed
};

class FrameWriter {
 public:
  explicit FrameWriter(const FrameWriterOptions& options = {});
  // Finishes if finish() was not called; call finish() yourself to see the error.
  ~FrameWriter();
  FrameWriter(const FrameWriter&) = delete;
  FrameWriter& operator=(const FrameWriter&) = delete;

  // Queues `image` to be written as a PNG at `path`, blocking while the queue is full. Fails at
  // once, without taking the image, if the image or the PNG options are malformed (the writer goes
  // on), finish() was called, or an earlier frame failed (the error then quotes that failure).
  // Safe to call from several threads.
  [[nodiscard]] Status submit(std::string path, Image&& image);
  // Queues `write`, which encodes and writes the file at `path` (a JPEG, an EXR, a pass image) and
  // owns its pixels, under the same rules: bounded queue, first failure stops the writer.
  [[nodiscard]] Status submit_task(std::string path, std::function<Status()> write);

  // Waits until every queued frame is written or dropped and stops the threads. Returns the first
  // failure in submission order among the frames attempted, or ok. Calling it again returns the
  // same status. Call it from one thread (the owner), not concurrently with itself.
  [[nodiscard]] Status finish();

  FrameWriterCounts counts() const;
  int threads() const { return thread_count_; }
  int queue_capacity() const { return queue_capacity_; }

 private:
  struct Job {
    uint64_t sequence = 0;
    std::string path;
    Image image;
    std::function<Status()> write;  // set: submit_task's job, else a PNG of `image`
  };
  [[nodiscard]] Status queue_job(Job& job);  // submit's wait and push; `job` is moved from only when queued

  void run_encoder();
  void record_failure(uint64_t sequence, std::string error);  // needs mutex_ held
  Status finish_status() const;                               // first_failure_ as a Status; needs mutex_ held

  const FrameWriterOptions options_;
  const int thread_count_;
  const int queue_capacity_;

  mutable std::mutex mutex_;
  std::condition_variable has_job_;    // a job was queued, or the writer is closing
  std::condition_variable has_space_;  // a job left the queue, or a frame failed
  std::deque<Job> queue_;
  bool closing_ = false;
  bool finished_ = false;
  bool failed_ = false;
  uint64_t first_failure_sequence_ = 0;
  std::string first_failure_;  // the failed frame's one-line message; "" while none failed
  FrameWriterCounts counts_;
  std::vector<std::thread> workers_;
};

}  // namespace flythrough
