#include "viewer/playback.h"

#include "motion/camera_path.h"

#include <algorithm>
#include <cmath>

namespace flythrough {

namespace {

// Times within this many frames of a grid time count as on it: k / fps rounds, so k / fps * fps
// may come back a few ulps off k.
constexpr double kOnFrameFrames = 1e-9;

}  // namespace

Playback::Playback(const PlaybackTimeline& timeline) : timeline_(timeline) {}

int Playback::frame_count() const {
  return flythrough::frame_count(timeline_.duration, timeline_.fps, timeline_.closed);
}

int Playback::frame() const {
  const int k = static_cast<int>(std::floor(t_ * timeline_.fps + kOnFrameFrames));
  return std::clamp(k, 0, frame_count() - 1);
}

bool Playback::on_frame() const {
  const double k = std::round(t_ * timeline_.fps);
  return std::abs(t_ * timeline_.fps - k) <= kOnFrameFrames * std::max(1.0, k);
}

void Playback::set_timeline(const PlaybackTimeline& timeline) {
  timeline_ = timeline;
  t_ = std::clamp(t_, 0.0, timeline_.duration);
}

void Playback::advance(double wall_seconds) {
  if (!playing_ || !(wall_seconds > 0)) return;
  t_ += wall_seconds * speed();
  if (t_ < timeline_.duration) return;
  if (loop_) {
    t_ = std::fmod(t_, timeline_.duration);
  } else {
    t_ = timeline_.duration;
    playing_ = false;
  }
}

void Playback::set_playing(bool playing) { playing_ = playing; }

void Playback::toggle_playing() {
  if (!playing_ && !loop_ && t_ >= timeline_.duration) t_ = 0;
  playing_ = !playing_;
}

void Playback::faster() { speed_index_ = std::min<int>(speed_index_ + 1, int(kPlaybackSpeeds.size()) - 1); }

void Playback::slower() { speed_index_ = std::max(speed_index_ - 1, 0); }

void Playback::step_frames(int frames) {
  playing_ = false;
  int k = frame();
  if (frames < 0 && !on_frame()) ++frames;  // frame() is already the one before t
  go_to_frame(k + frames);
}

void Playback::go_to_frame(int frame) {
  const int k = std::clamp(frame, 0, frame_count() - 1);
  t_ = k / timeline_.fps;  // the expression render uses, so the time is bit-identical
}

void Playback::set_time(double t) { t_ = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, timeline_.duration); }

void Playback::scrub(double seconds) { set_time(t_ + seconds); }

}  // namespace flythrough
