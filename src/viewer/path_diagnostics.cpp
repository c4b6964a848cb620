#include "viewer/path_diagnostics.h"

#include <algorithm>

namespace flythrough {

namespace {

// Every finding frame once, increasing.
std::vector<int> all_finding_frames(const PathDiagnostics& diagnostics) {
  std::vector<int> frames;
  for (const FindingFrames& finding : diagnostics.findings)
    frames.insert(frames.end(), finding.frames.begin(), finding.frames.end());
  std::sort(frames.begin(), frames.end());
  frames.erase(std::unique(frames.begin(), frames.end()), frames.end());
  return frames;
}

}  // namespace

std::optional<int> next_finding_frame(const PathDiagnostics& diagnostics, int frame, bool forward) {
  const std::vector<int> frames = all_finding_frames(diagnostics);
  std::vector<int> starts;  // the first frame of each run of consecutive frames
  for (std::size_t i = 0; i < frames.size(); ++i)
    if (i == 0 || frames[i] != frames[i - 1] + 1) starts.push_back(frames[i]);
  if (starts.empty()) return std::nullopt;
  if (forward) {
    const auto after = std::upper_bound(starts.begin(), starts.end(), frame);
    return after == starts.end() ? starts.front() : *after;
  }
  // Backward from inside a run goes to that run's start first, as a media player's "previous".
  const auto before = std::lower_bound(starts.begin(), starts.end(), frame);
  return before == starts.begin() ? starts.back() : *(before - 1);
}

std::vector<const FindingFrames*> findings_at(const PathDiagnostics& diagnostics, int frame) {
  std::vector<const FindingFrames*> found;
  for (const FindingFrames& finding : diagnostics.findings)
    if (std::binary_search(finding.frames.begin(), finding.frames.end(), frame)) found.push_back(&finding);
  return found;
}

void DiagnosticsWorker::update(const CameraPath& path, const Scene& scene, int revision, Clock::time_point now) {
  if (revision == started_revision_ || running_.valid()) return;
  if (last_start_ && std::chrono::duration<double>(now - *last_start_).count() < min_interval_s_) return;
  started_revision_ = running_revision_ = revision;
  last_start_ = now;
  // The path by value: the editor rebuilds its own while the check runs. The scene by reference (see above).
  running_ = std::async(std::launch::async, [checker = checker_, path, &scene]() -> Result<PathDiagnostics> {
    return checker(path, scene);
  });
}

bool DiagnosticsWorker::poll() {
  if (!running_.valid() || running_.wait_for(std::chrono::seconds(0)) != std::future_status::ready) return false;
  Result<PathDiagnostics> result = running_.get();
  if (result) {
    latest_ = std::move(*result);
    latest_revision_ = running_revision_;
    error_.reset();
  } else {
    error_ = result.error();
  }
  return true;
}

void DiagnosticsWorker::wait() {
  if (running_.valid()) running_.wait();
}

}  // namespace flythrough
