// Prints the time to draw one frame (SceneRenderer::draw + glFinish, no readback) of the default
// scene at 1280x720, for camera poses along its course, and of a synthetic scene of many small
// draws (how much a draw call costs). A measurement, not a test: the numbers depend on the machine.
//
//   scene_render_timing [backend] [frames] [samples] [width] [height]   # defaults: osmesa 30 0 1280 720
#include "render/gl_context.h"
#include "render/render_target.h"
#include "render/scene_renderer.h"
#include "scene/load_scene.h"
#include "scene_builders.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;

// CPU time of the whole process (llvmpipe's threads included): less disturbed than wall time on a
// machine busy with other work.
double process_cpu_ms() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

struct Timing {
  double mean_ms = 0, min_ms = 0, max_ms = 0;
  double cpu_ms = 0;  // mean process CPU time per frame
  flythrough::SceneRenderer::Stats stats;
};

// Draws `frames` frames, the camera moving along poses(i), and times each (draw + glFinish).
template <class PoseFn>
flythrough::Status time_frames(flythrough::GlContext& context, flythrough::SceneRenderer& renderer,
                               flythrough::RenderTarget& target, int frames, PoseFn pose, Timing& out) {
  const GladGLContext& gl = context.gl();
  // Warm-up over the whole path: llvmpipe compiles a shader variant for each new state on first use.
  for (int i = 0; i < frames; ++i) {
    if (flythrough::Status drawn = renderer.draw(target, pose(i)); !drawn) return drawn;
  }
  gl.Finish();
  std::vector<double> ms;
  const double cpu_start = process_cpu_ms();
  for (int i = 0; i < frames; ++i) {
    const Clock::time_point start = Clock::now();
    if (flythrough::Status drawn = renderer.draw(target, pose(i)); !drawn) return drawn;
    gl.Finish();
    ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - start).count());
  }
  out.cpu_ms = (process_cpu_ms() - cpu_start) / frames;
  out.min_ms = *std::min_element(ms.begin(), ms.end());
  out.mean_ms = 0;
  out.max_ms = *std::max_element(ms.begin(), ms.end());
  for (double m : ms) out.mean_ms += m / ms.size();
  out.stats = renderer.last_stats();
  return {};
}

}  // namespace

int main(int argc, char** argv) {
  using namespace flythrough;
  OffscreenContextOptions options;
  options.backend = argc > 1 ? argv[1] : "osmesa";
  const int frames = argc > 2 ? std::atoi(argv[2]) : 30;
  const int samples = argc > 3 ? std::atoi(argv[3]) : 0;
  const int width = argc > 4 ? std::atoi(argv[4]) : 1280;
  const int height = argc > 5 ? std::atoi(argv[5]) : 720;
  if (frames < 1 || width < 1 || height < 1) {
    std::fprintf(stderr, "scene_render_timing: frames, width and height must be >= 1\n");
    return 2;
  }
  auto context = create_offscreen_context(options);
  if (!context) {
    std::fprintf(stderr, "scene_render_timing: %s\n", context.error().message().c_str());
    return 1;
  }
  GlContext& ctx = **context;
  std::printf("%s, %s\n", ctx.description().c_str(), ctx.renderer_string().c_str());
  auto target = RenderTarget::create(ctx, {.width = width, .height = height, .samples = samples});
  if (!target) {
    std::fprintf(stderr, "scene_render_timing: %s\n", target.error().message().c_str());
    return 1;
  }

  Result<Scene> loaded = load_scene(FLYTHROUGH_DEFAULT_SCENE);
  if (!loaded) {
    std::fprintf(stderr, "scene_render_timing: %s\n", loaded.error().message().c_str());
    return 1;
  }
  auto renderer = SceneRenderer::create(ctx, *loaded, {});
  if (!renderer) {
    std::fprintf(stderr, "scene_render_timing: %s\n", renderer.error().message().c_str());
    return 1;
  }
  // Eye height along the course, from the start (z = 27) north to z = -27, looking ahead.
  auto course = [&](int i) {
    const double z = 27.0 - 54.0 * i / std::max(1, frames - 1);
    return ViewCamera{{0.0, 1.7, z}, {0.0, -0.05, -1.0}, {0.0, 1.0, 0.0}, 60.0};
  };
  Timing t;
  if (flythrough::Status timed = time_frames(ctx, *renderer, *target, frames, course, t); !timed) {
    std::fprintf(stderr, "scene_render_timing: %s\n", timed.error().message().c_str());
    return 1;
  }
  std::printf(
      "default scene %dx%d, %d samples: %.1f ms mean (min %.1f, max %.1f), %.1f ms CPU; last frame %zu draws, "
      "%zu triangles\n",
      width, height, target->samples(), t.mean_ms, t.min_ms, t.max_ms, t.cpu_ms, t.stats.draw_calls, t.stats.triangles);

  // Many draws: a 40 x 50 grid of small cubes in 8 materials, all in view.
  Scene grid;
  const int cube = test::add_primitive(grid, test::make_cube(0.2f), 0);
  for (int m = 0; m < 8; ++m) test::add_material(grid, test::matte_material({0.2f + 0.1f * m, 0.5f, 0.8f - 0.1f * m}));
  grid.primitives[cube].material = 0;
  for (int i = 0; i < 40; ++i) {
    for (int j = 0; j < 50; ++j) {
      const int p = test::add_primitive(grid, grid.primitives[cube], (i + j) % 8);
      test::add_draw(grid, p, glm::translate(glm::mat4(1.0f), glm::vec3(i - 19.5f, j * 0.6f - 15.0f, -30.0f)));
    }
  }
  auto grid_renderer = SceneRenderer::create(ctx, grid, {});
  if (!grid_renderer) {
    std::fprintf(stderr, "scene_render_timing: %s\n", grid_renderer.error().message().c_str());
    return 1;
  }
  auto still = [](int) { return ViewCamera{{0, 0, 0}, {0, 0, -1}, {0, 1, 0}, 60}; };
  if (flythrough::Status timed = time_frames(ctx, *grid_renderer, *target, frames, still, t); !timed) {
    std::fprintf(stderr, "scene_render_timing: %s\n", timed.error().message().c_str());
    return 1;
  }
  std::printf("2000-draw grid %dx%d: %.1f ms mean (min %.1f), %.1f ms CPU, %zu draws, %zu triangles\n", width, height,
              t.mean_ms, t.min_ms, t.cpu_ms, t.stats.draw_calls, t.stats.triangles);
  return 0;
}
