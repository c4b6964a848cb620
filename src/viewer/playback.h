// Playback: the viewer's clock over a camera path. Time t runs in path seconds at `speed` times wall
// time while playing; stepping moves along the render frame grid t_k = k / fps (camera_path.h
// frame_times), so a paused viewer at frame k shows exactly the time `render --frames k` draws.
//
//   Playback playback({.duration = path.duration(), .fps = path.fps(), .closed = path.closed()});
//   playback.advance(wall_seconds_since_last_frame);
//   playback.step_frames(+1);               // pauses, then the next frame of the grid
//   CameraSample camera = path.at(playback.time());
#pragma once

#include "motion/path_spec.h"

#include <array>

namespace flythrough {

struct PlaybackTimeline {
  double duration = 1;       // seconds, > 0
  double fps = kDefaultFps;  // frame grid rate, > 0
  bool closed = false;       // a closed path's grid leaves out t = duration (it equals frame 0)
};

// Playback speed factors that + and - step through.
inline constexpr std::array<double, 9> kPlaybackSpeeds{0.125, 0.25, 0.5, 1, 2, 4, 8, 16, 32};

class Playback {
 public:
  explicit Playback(const PlaybackTimeline& timeline);

  double time() const { return t_; }
  bool playing() const { return playing_; }
  bool looping() const { return loop_; }
  double speed() const { return kPlaybackSpeeds[speed_index_]; }
  const PlaybackTimeline& timeline() const { return timeline_; }

  // The frame of the grid at or before t (within 1e-9 of a frame time counts as on it).
  int frame() const;
  int frame_count() const;
  // True when t is a grid time (k / fps), as after go_to_frame or a step.
  bool on_frame() const;

  // A new path (reloaded or edited): keeps t, clamped into the new duration.
  void set_timeline(const PlaybackTimeline& timeline);

  // Advances t by wall_seconds * speed while playing. At the end: wraps when looping, else stops
  // there and pauses.
  void advance(double wall_seconds);
  void set_playing(bool playing);
  // Play from the start when paused at the end of a path that does not loop.
  void toggle_playing();
  void set_looping(bool loop) { loop_ = loop; }
  void toggle_looping() { loop_ = !loop_; }
  void faster();
  void slower();

  // Pauses and moves `frames` grid frames (from an off-grid t, -1 lands on the frame before t).
  void step_frames(int frames);
  void go_to_frame(int frame);  // clamped into the grid; does not change playing
  void set_time(double t);      // clamped into [0, duration]
  void scrub(double seconds);   // t + seconds, clamped
  void home() { set_time(0); }
  void end() { set_time(timeline_.duration); }

 private:
  PlaybackTimeline timeline_;
  double t_ = 0;
  bool playing_ = false;
  bool loop_ = true;
  int speed_index_ = 3;  // 1x
};

}  // namespace flythrough
