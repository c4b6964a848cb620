#include "image/frame_writer.h"

#include <exception>
#include <utility>

namespace flythrough {
namespace {

int resolve_threads(int requested) {
  if (requested > 0) return requested;
  const unsigned hardware = std::thread::hardware_concurrency();  // 0 when unknown
  return hardware > 0 ? static_cast<int>(hardware) : 1;
}

}  // namespace

FrameWriter::FrameWriter(const FrameWriterOptions& options)
    : options_(options),
      thread_count_(resolve_threads(options.threads)),
      queue_capacity_(options.queue_capacity > 0 ? options.queue_capacity : 2 * thread_count_) {
  workers_.reserve(static_cast<size_t>(thread_count_));
  for (int i = 0; i < thread_count_; ++i) workers_.emplace_back([this] { run_encoder(); });
}

FrameWriter::~FrameWriter() { (void)finish(); }

Status FrameWriter::submit(std::string path, Image&& image) {
  if (std::string problem = image_problem(image); !problem.empty()) return cannot_write(path, problem);
  if (std::string problem = png_options_problem(options_.png); !problem.empty()) return cannot_write(path, problem);
  Job job{0, std::move(path), std::move(image), {}};
  const Status queued = queue_job(job);
  if (!queued) image = std::move(job.image);  // a refused frame stays with the caller
  return queued;
}

Status FrameWriter::submit_task(std::string path, std::function<Status()> write) {
  Job job{0, std::move(path), Image{}, std::move(write)};
  return queue_job(job);
}

Status FrameWriter::queue_job(Job& job) {
  std::unique_lock lock(mutex_);
  has_space_.wait(lock, [&] { return failed_ || closing_ || queue_.size() < static_cast<size_t>(queue_capacity_); });
  if (failed_) return fail("", "", "frame " + job.path + " not written: an earlier frame failed: " + first_failure_);
  if (closing_) return fail("", "", "frame " + job.path + " not written: the frame writer was already finished");
  job.sequence = counts_.submitted++;
  queue_.push_back(std::move(job));
  lock.unlock();
  has_job_.notify_one();
  return {};
}

Status FrameWriter::finish() {
  {
    std::lock_guard lock(mutex_);
    if (finished_) return finish_status();
    closing_ = true;
  }
  has_job_.notify_all();
  has_space_.notify_all();  // a submit() blocked on another thread gives up
  for (std::thread& worker : workers_) worker.join();
  std::lock_guard lock(mutex_);
  finished_ = true;
  return finish_status();
}

Status FrameWriter::finish_status() const {
  if (first_failure_.empty()) return {};
  return fail("", "", first_failure_);
}

FrameWriterCounts FrameWriter::counts() const {
  std::lock_guard lock(mutex_);
  return counts_;
}

void FrameWriter::record_failure(uint64_t sequence, std::string error) {
  ++counts_.failed;
  if (!failed_ || sequence < first_failure_sequence_) {
    first_failure_sequence_ = sequence;
    first_failure_ = std::move(error);
  }
  failed_ = true;
  counts_.dropped += queue_.size();
  queue_.clear();  // frees the queued images at once
}

void FrameWriter::run_encoder() {
  for (;;) {
    Job job;  // one per iteration: its image is freed before this thread takes the next
    {
      std::unique_lock lock(mutex_);
      has_job_.wait(lock, [&] { return !queue_.empty() || closing_; });
      if (queue_.empty()) return;  // closing and drained
      job = std::move(queue_.front());
      queue_.pop_front();
    }
    has_space_.notify_one();

    Status status;
    try {
      status = job.write ? job.write() : write_png(job.path, job.image, options_.png, options_.file);
    } catch (const std::exception& e) {  // an escaped exception would terminate the program
      status = cannot_write(job.path, e.what());
    }
    job.image = Image{};
    job.write = nullptr;  // frees the task's pixels before the next job

    bool stopped = false;
    {
      std::lock_guard lock(mutex_);
      if (status) {
        ++counts_.written;
      } else {
        record_failure(job.sequence, status.error().message());
        stopped = true;
      }
    }
    if (stopped) has_space_.notify_all();  // blocked submits fail fast
  }
}

}  // namespace flythrough
