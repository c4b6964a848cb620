// Prints how long reading back a 1280x720 RGBA8 frame takes on an offscreen backend, through a PBO
// (RenderTarget::read_rgba8: resolve + glReadPixels into a pixel-pack buffer + map + row flip), and
// how long a frame takes when drawing overlaps the previous readback (two PBO slots). A measurement,
// not a test: the numbers depend on the machine.
//
//   render_readback_timing [backend] [frames]     # defaults: osmesa 60
#include "render/gl_context.h"
#include "render/render_target.h"
#include "triangle_scene.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

}  // namespace

int main(int argc, char** argv) {
  using namespace flythrough;
  OffscreenContextOptions options;
  options.backend = argc > 1 ? argv[1] : "osmesa";
  const int frames = argc > 2 ? std::atoi(argv[2]) : 60;
  if (frames < 1) {
    std::fprintf(stderr, "render_readback_timing: frames must be >= 1\n");
    return 2;
  }
  auto context = create_offscreen_context(options);
  if (!context) {
    std::fprintf(stderr, "render_readback_timing: %s\n", context.error().message().c_str());
    return 1;
  }
  GlContext& ctx = **context;
  std::printf("%s: %s\n", ctx.description().c_str(), ctx.renderer_string().c_str());
  test::TriangleScene scene = test::TriangleScene::create(ctx);
  if (!scene.ok()) {
    std::fprintf(stderr, "render_readback_timing: %s\n", scene.error.c_str());
    return 1;
  }
  const GladGLContext& gl = ctx.gl();

  for (int samples : {1, 4}) {
    auto target = RenderTarget::create(ctx, {.width = 1280, .height = 720, .samples = samples});
    if (!target) {
      std::fprintf(stderr, "render_readback_timing: %s\n", target.error().message().c_str());
      return 1;
    }
    std::vector<std::uint8_t> rgba(target->frame_bytes());
    auto draw = [&](int i) {
      target->bind();
      scene.draw({static_cast<float>(i % 2), 0.5f, 0.25f, 1.0f});
    };
    // Warm-up: the first draw compiles shaders, the first readback allocates.
    draw(0);
    if (!target->read_rgba8()) return 1;

    // Draw only (finished with glFinish), so the readback share can be told apart.
    auto start = Clock::now();
    for (int i = 0; i < frames; ++i) {
      draw(i);
      gl.Finish();
    }
    const double draw_ms = ms_since(start) / frames;

    // Readback alone: the frame is already drawn and finished, so this is resolve + copy + map.
    double start_total = 0, finish_total = 0;
    for (int i = 0; i < frames; ++i) {
      draw(i);
      gl.Finish();
      const auto t0 = Clock::now();
      if (!target->start_readback()) return 1;
      start_total += ms_since(t0);
      const auto t1 = Clock::now();
      if (!target->finish_readback(rgba)) return 1;
      finish_total += ms_since(t1);
    }
    const double start_ms = start_total / frames, finish_ms = finish_total / frames;

    // Synchronous frames: draw, then read back and wait.
    start = Clock::now();
    for (int i = 0; i < frames; ++i) {
      draw(i);
      if (!target->start_readback() || !target->finish_readback(rgba)) return 1;
    }
    const double sync_ms = ms_since(start) / frames;

    // Overlapped frames: finish frame N-1 after drawing and queueing frame N.
    start = Clock::now();
    for (int i = 0; i < frames; ++i) {
      draw(i);
      if (!target->start_readback()) return 1;
      if (target->pending_readbacks() == target->readback_slots() && !target->finish_readback(rgba)) return 1;
    }
    while (target->pending_readbacks() > 0) {
      if (!target->finish_readback(rgba)) return 1;
    }
    const double overlap_ms = ms_since(start) / frames;

    std::printf(
        "1280x720 samples %d (%d frames): draw %.2f ms | PBO readback %.2f ms = start (resolve + "
        "glReadPixels into PBO) %.2f + finish (map + row flip) %.2f | frame draw+readback: sync %.2f ms, "
        "overlapped %.2f ms\n",
        target->samples(), frames, draw_ms, start_ms + finish_ms, start_ms, finish_ms, sync_ms, overlap_ms);
  }
  return 0;
}
