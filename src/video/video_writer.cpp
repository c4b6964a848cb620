#include "video/video_writer.h"

#include <chrono>

namespace flythrough {

Result<std::unique_ptr<VideoWriter>> VideoWriter::create(const std::string& path, const VideoSettings& settings,
                                                         int queue_capacity) {
  auto file = StreamingFile::create(path);
  if (!file) return fail(file.error());
  auto encoder = VideoEncoder::open(file->fd(), file->temporary(), settings);
  // The encoder's messages name the temporary; the user knows the final name.
  if (!encoder) return fail(path, encoder.error().where, encoder.error().what);
  return std::unique_ptr<VideoWriter>(new VideoWriter(std::move(*file), std::move(*encoder), queue_capacity));
}

VideoWriter::VideoWriter(StreamingFile file, std::unique_ptr<VideoEncoder> encoder, int queue_capacity)
    : file_(std::move(file)), encoder_(std::move(encoder)), queue_capacity_(queue_capacity < 1 ? 1 : queue_capacity) {
  thread_ = std::thread([this] { run(); });
}

VideoWriter::~VideoWriter() { stop_thread(); }  // file_ then removes the temporary if not committed

void VideoWriter::stop_thread() {
  {
    std::lock_guard lock(mutex_);
    closing_ = true;
  }
  has_frame_.notify_all();
  has_space_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void VideoWriter::run() {
  for (;;) {
    Image frame;
    {
      std::unique_lock lock(mutex_);
      has_frame_.wait(lock, [&] { return closing_ || !queue_.empty(); });
      if (queue_.empty()) return;  // closing, and everything queued is encoded
      frame = std::move(queue_.front());
      queue_.pop_front();
    }
    has_space_.notify_one();
    const auto t0 = std::chrono::steady_clock::now();
    const Status added = encoder_->add(frame);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::lock_guard lock(mutex_);
    encoder_seconds_ += seconds;
    if (!added) {
      failure_ = Error{file_.path(), added.error().where, added.error().what};
      queue_.clear();
      has_space_.notify_all();
      return;
    }
  }
}

Status VideoWriter::submit(Image&& frame) {
  std::unique_lock lock(mutex_);
  has_space_.wait(lock, [&] { return failure_.has_value() || closing_ || int(queue_.size()) < queue_capacity_; });
  if (failure_.has_value()) return tl::unexpected(*failure_);
  if (closing_) return fail(file_.path(), "video", "a frame after the end");
  queue_.push_back(std::move(frame));
  has_frame_.notify_one();
  return {};
}

Result<std::int64_t> VideoWriter::finish() {
  stop_thread();
  {
    std::lock_guard lock(mutex_);
    if (failure_.has_value()) {
      file_.discard();
      return tl::unexpected(*failure_);
    }
  }
  const std::int64_t frames = encoder_->frames();
  if (frames == 0) {
    file_.discard();
    return frames;
  }
  if (Status done = encoder_->finish(); !done) {
    file_.discard();
    return fail(file_.path(), done.error().where, done.error().what);
  }
  if (Status committed = file_.commit(); !committed) return fail(committed.error());
  return frames;
}

void VideoWriter::abandon() {
  {
    std::lock_guard lock(mutex_);
    queue_.clear();  // queued frames are not worth encoding for a file that is removed
  }
  stop_thread();
  file_.discard();
}

double VideoWriter::encoder_seconds() const {
  std::lock_guard lock(mutex_);
  return encoder_seconds_;
}

}  // namespace flythrough
