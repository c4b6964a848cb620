#include "app/frame_loop.h"

#include "app/frame_spec.h"

#include "render/frame_view.h"
#include "render/render_target.h"
#include "render/scene_renderer.h"

#include <chrono>
#include <deque>

namespace flythrough {

Result<FrameSet> select_frames(const std::string& spec, int frame_count) {
  if (spec.empty()) return FrameSet::grid(frame_count);
  auto parsed = parse_frame_spec(spec, frame_count);
  if (!parsed) return fail("", "--frames", parsed.error().what);
  return parsed;
}

std::vector<int> drop_frames(const FrameSet& frames, const std::function<bool(int)>& skip) {
  std::vector<int> kept;
  for (int k : frames)
    if (!skip(k)) kept.push_back(k);
  return kept;
}

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The loop's state between frames: the frames whose readback is pending, oldest first.
class Loop {
 public:
  Loop(RenderTarget& target, FrameSink& sink) : target_(target), sink_(sink), rgba_(target.frame_bytes()) {}

  // Reads back the oldest pending frame and hands it to the sink.
  Status hand_over_oldest() {
    const auto t0 = std::chrono::steady_clock::now();
    if (!target_.finish_readback(rgba_))
      return fail("", "", "reading back frame " + std::to_string(in_flight_.front()) + " failed");
    times.readback_seconds += seconds_since(t0);
    const int frame = in_flight_.front();
    in_flight_.pop_front();
    return sink_.take(FramePixels{frame, target_.width(), target_.height(), rgba_});
  }

  // Queues the readback of the frame just drawn, first making room for it.
  Status queue(int frame) {
    if (target_.pending_readbacks() == target_.readback_slots())
      if (Status done = hand_over_oldest(); !done) return done;
    const auto t0 = std::chrono::steady_clock::now();
    const bool queued = target_.start_readback();
    times.readback_seconds += seconds_since(t0);
    if (!queued) return fail("", "", "cannot queue the readback of frame " + std::to_string(frame));
    in_flight_.push_back(frame);
    return {};
  }

  Status finish() {
    while (!in_flight_.empty())
      if (Status done = hand_over_oldest(); !done) return done;
    return {};
  }

  FrameLoopTimes times;

 private:
  RenderTarget& target_;
  FrameSink& sink_;
  std::vector<std::uint8_t> rgba_;
  std::deque<int> in_flight_;
};

}  // namespace

Result<FrameLoopTimes> run_frame_loop(SceneRenderer& renderer, RenderTarget& target, const FrameLoopJob& job,
                                      FrameSink& sink) {
  Loop loop(target, sink);
  const bool animated = job.scene != nullptr && job.animation != nullptr && !job.animation->empty();
  ScenePose pose;
  for (int frame : job.frames) {
    if (job.stop != nullptr && job.stop->load() != 0) break;
    const auto t0 = std::chrono::steady_clock::now();
    const double t = frame / job.fps;  // camera and scene share the frame's time
    if (animated) {
      evaluate_pose(*job.scene, *job.animation, t, pose);
      renderer.set_pose(pose);
    }
    const ViewCamera camera = frame_view(job.path.at(t));
    if (job.color)
      if (Status drawn = renderer.draw(target, camera); !drawn) return fail(drawn.error());
    if (job.passes)
      if (Status drawn = job.passes(frame, camera); !drawn) return fail(drawn.error());
    loop.times.draw_seconds += seconds_since(t0);
    if (job.color)
      if (Status queued = loop.queue(frame); !queued) return fail(queued.error());
  }
  // Frames already drawn are finished even when stopped: only complete frames are left.
  if (Status finished = loop.finish(); !finished) return fail(finished.error());
  return loop.times;
}

}  // namespace flythrough
