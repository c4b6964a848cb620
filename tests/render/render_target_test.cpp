// RenderTarget: validation against the context's limits, MSAA that really multisamples, depth
// attachments that depth-test, top-row-first readback, and the queued (double-buffered) readback.
#include "render/render_target.h"
#include "osmesa_fixture.h"
#include "triangle_scene.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <memory>
#include <set>
#include <string>
#include <vector>

namespace flythrough {
namespace {

using test::Rgba8;
using test::TriangleScene;

constexpr int kWidth = 64;
constexpr int kHeight = 48;
// GL may round a float color to either unorm8 neighbor of f * 255 (GL 4.5 section 2.3.5.2).
constexpr int kUnorm8Tolerance = 1;

using RenderTargetTest = test::OsmesaContextTest;

TEST_F(RenderTargetTest, RejectsSizesSamplesAndSlotsOutsideTheLimits) {
  GLint max_samples = 0;
  context_->gl().GetIntegerv(GL_MAX_SAMPLES, &max_samples);
  struct Case {
    RenderTargetDesc desc;
    std::string error_start;
  };
  const Case cases[] = {
      {{.width = 0, .height = 8}, "render target: width 0 is outside 1.."},
      {{.width = 8, .height = -3}, "render target: height -3 is outside 1.."},
      {{.width = 1 << 30, .height = 8}, "render target: width 1073741824 is outside 1.."},
      {{.width = 8, .height = 8, .samples = -1}, "render target: samples -1 is outside 0.."},
      {{.width = 8, .height = 8, .samples = max_samples + 1},
       "render target: samples " + std::to_string(max_samples + 1) + " is outside 0.." + std::to_string(max_samples) +
           " (this context's GL_MAX_SAMPLES)"},
      {{.width = 8, .height = 8, .readback_slots = 9}, "render target: readback_slots 9 is outside 1..8"},
      {{.width = 8, .height = 8, .readback_slots = -1}, "render target: readback_slots -1 is outside 1..8"},
  };
  for (const Case& c : cases) {
    auto r = RenderTarget::create(*context_, c.desc);
    ASSERT_FALSE(r) << c.error_start;
    EXPECT_EQ(r.error().message().rfind(c.error_start, 0), 0u) << r.error().message();
  }
}

TEST_F(RenderTargetTest, ReportsWhatItBuilt) {
  for (DepthFormat depth : {DepthFormat::Depth24, DepthFormat::Depth32F}) {
    auto r = RenderTarget::create(*context_, {.width = 33, .height = 17, .samples = 4, .depth = depth});
    ASSERT_TRUE(r) << r.error().message();
    EXPECT_EQ(r->width(), 33);
    EXPECT_EQ(r->height(), 17);
    EXPECT_GE(r->samples(), 4);
    EXPECT_EQ(r->depth(), depth);
    EXPECT_EQ(r->frame_bytes(), 33u * 17u * 4u);
    EXPECT_EQ(r->readback_slots(), 2);
    EXPECT_NE(r->framebuffer(), r->resolved_framebuffer());
    EXPECT_NE(r->color_texture(), 0u);
  }
  auto single = RenderTarget::create(*context_, {.width = 5, .height = 3, .samples = 1});
  ASSERT_TRUE(single) << single.error().message();
  EXPECT_EQ(single->samples(), 1);
  EXPECT_EQ(single->framebuffer(), single->resolved_framebuffer());
}

// A scissored clear of the top rows only: with rows returned top first, they come first.
TEST_F(RenderTargetTest, ReadbackIsTopRowFirst) {
  auto target = RenderTarget::create(*context_, {.width = kWidth, .height = kHeight});
  ASSERT_TRUE(target) << target.error().message();
  const GladGLContext& gl = context_->gl();
  target->bind();
  gl.ClearColor(1, 0, 0, 1);
  gl.Clear(GL_COLOR_BUFFER_BIT);
  gl.Enable(GL_SCISSOR_TEST);
  gl.Scissor(0, kHeight - 5, kWidth, 5);  // GL's y runs up: the 5 rows at the top
  gl.ClearColor(0, 1, 0, 1);
  gl.Clear(GL_COLOR_BUFFER_BIT);
  gl.Disable(GL_SCISSOR_TEST);
  auto image = target->read_rgba8();
  ASSERT_TRUE(image) << image.error().message();
  for (int y = 0; y < kHeight; ++y) {
    const Rgba8 want = y < 5 ? Rgba8{0, 255, 0, 255} : Rgba8{255, 0, 0, 255};
    for (int x : {0, kWidth / 2, kWidth - 1}) {
      ASSERT_EQ(test::pixel(*image, kWidth, x, y), want) << "x " << x << " y " << y;
    }
  }
}

// Without MSAA every pixel is either the triangle or the clear color; with 4 samples the pixels
// the hypotenuse crosses are blends of k/4 triangle, k = 1..3, which shows the samples are real.
TEST_F(RenderTargetTest, MsaaBlendsEdgePixelsInQuarters) {
  const std::array<float, 4> red{1.0f, 0.0f, 0.0f, 1.0f};
  TriangleScene scene = TriangleScene::create(*context_);
  ASSERT_TRUE(scene.ok()) << scene.error;
  for (int samples : {1, 4}) {
    auto target = RenderTarget::create(*context_, {.width = kWidth, .height = kHeight, .samples = samples});
    ASSERT_TRUE(target) << target.error().message();
    ASSERT_EQ(target->samples(), samples) << "llvmpipe gives exactly what is asked";
    target->bind();
    scene.draw(red);
    auto image = target->read_rgba8();
    ASSERT_TRUE(image) << image.error().message();
    std::set<int> partial;  // red values strictly between clear (0) and triangle (255)
    for (int y = 0; y < kHeight; ++y) {
      for (int x = 0; x < kWidth; ++x) {
        const Rgba8 p = test::pixel(*image, kWidth, x, y);
        // Each of r and b rounds on its own, so their sum is 255 within one rounding each way.
        EXPECT_LE(std::abs(p.r + p.b - 255), 1) << "red and blue trade off at (" << x << ", " << y << ")";
        if (p.r > kUnorm8Tolerance && p.r < 255 - kUnorm8Tolerance) partial.insert(p.r);
      }
    }
    if (samples == 1) {
      EXPECT_TRUE(partial.empty()) << "no MSAA, yet " << partial.size() << " blended values";
      continue;
    }
    EXPECT_FALSE(partial.empty()) << "4x MSAA, yet no blended edge pixel";
    for (int r : partial) {
      // 255 * k / 4 = 63.75, 127.5, 191.25, resolved to a neighboring byte.
      const bool quarter = std::abs(r - 63.75) <= 1 || std::abs(r - 127.5) <= 1 || std::abs(r - 191.25) <= 1;
      EXPECT_TRUE(quarter) << "red " << r << " is no k/4 blend";
    }
  }
}

// The nearer triangle wins wherever it is drawn in the sequence, for both depth formats.
TEST_F(RenderTargetTest, DepthAttachmentDepthTests) {
  TriangleScene scene = TriangleScene::create(*context_);
  ASSERT_TRUE(scene.ok()) << scene.error;
  const std::array<float, 4> near_color{0.0f, 1.0f, 0.0f, 1.0f};
  const std::array<float, 4> far_color{1.0f, 0.0f, 0.0f, 1.0f};
  for (DepthFormat depth : {DepthFormat::Depth24, DepthFormat::Depth32F}) {
    for (int samples : {1, 4}) {
      auto target =
          RenderTarget::create(*context_, {.width = kWidth, .height = kHeight, .samples = samples, .depth = depth});
      ASSERT_TRUE(target) << target.error().message();
      for (bool near_first : {true, false}) {
        target->bind();
        scene.clear();
        scene.draw_only(near_first ? near_color : far_color, near_first ? -0.5f : 0.5f);
        scene.draw_only(near_first ? far_color : near_color, near_first ? 0.5f : -0.5f);
        auto image = target->read_rgba8();
        ASSERT_TRUE(image) << image.error().message();
        const Rgba8 got = test::pixel_at_ndc(*image, kWidth, kHeight, -0.6, -0.6);
        EXPECT_EQ(got, (Rgba8{0, 255, 0, 255})) << "depth " << static_cast<int>(depth) << " samples " << samples
                                                << " near first " << near_first << ": got " << test::to_string(got);
      }
    }
  }
}

// Frames queue in order: two pending, a third refused until one is finished.
TEST_F(RenderTargetTest, QueuedReadbacksComeBackInOrder) {
  auto target = RenderTarget::create(*context_, {.width = kWidth, .height = kHeight, .samples = 4});
  ASSERT_TRUE(target) << target.error().message();
  const GladGLContext& gl = context_->gl();
  auto clear = [&](float r, float g, float b) {
    target->bind();
    gl.ClearColor(r, g, b, 1.0f);
    gl.Clear(GL_COLOR_BUFFER_BIT);
  };
  std::vector<std::uint8_t> rgba(target->frame_bytes());
  EXPECT_FALSE(target->finish_readback(rgba)) << "nothing pending";

  clear(1, 0, 0);
  ASSERT_TRUE(target->start_readback());
  clear(0, 1, 0);
  ASSERT_TRUE(target->start_readback());
  EXPECT_EQ(target->pending_readbacks(), 2);
  clear(0, 0, 1);
  EXPECT_FALSE(target->start_readback()) << "both slots are taken";
  EXPECT_FALSE(target->read_rgba8()) << "read_rgba8 refuses while readbacks are pending";

  std::vector<std::uint8_t> too_small(rgba.size() - 4);
  EXPECT_FALSE(target->finish_readback(too_small));
  EXPECT_EQ(target->pending_readbacks(), 2) << "a refused finish consumes nothing";

  ASSERT_TRUE(target->finish_readback(rgba));
  EXPECT_EQ(test::pixel(rgba, kWidth, 3, 3), (Rgba8{255, 0, 0, 255})) << "oldest first";
  ASSERT_TRUE(target->start_readback()) << "a slot is free again";  // the blue frame
  ASSERT_TRUE(target->finish_readback(rgba));
  EXPECT_EQ(test::pixel(rgba, kWidth, 3, 3), (Rgba8{0, 255, 0, 255}));
  ASSERT_TRUE(target->finish_readback(rgba));
  EXPECT_EQ(test::pixel(rgba, kWidth, 3, 3), (Rgba8{0, 0, 255, 255}));
  EXPECT_EQ(target->pending_readbacks(), 0);
}

TEST_F(RenderTargetTest, ReadbackReadyOnceTheCopyIsDone) {
  auto target = RenderTarget::create(*context_, {.width = kWidth, .height = kHeight});
  ASSERT_TRUE(target) << target.error().message();
  EXPECT_FALSE(target->readback_ready()) << "nothing pending";
  target->bind();
  ASSERT_TRUE(target->start_readback());
  context_->gl().Finish();  // everything submitted has completed, the copy included
  EXPECT_TRUE(target->readback_ready());
  std::vector<std::uint8_t> rgba(target->frame_bytes());
  EXPECT_TRUE(target->finish_readback(rgba));
}

TEST_F(RenderTargetTest, MovedTargetKeepsWorking) {
  auto r = RenderTarget::create(*context_, {.width = kWidth, .height = kHeight, .samples = 4});
  ASSERT_TRUE(r) << r.error().message();
  RenderTarget moved = std::move(*r);
  auto other = RenderTarget::create(*context_, {.width = 8, .height = 8});
  ASSERT_TRUE(other) << other.error().message();
  RenderTarget assigned = std::move(*other);
  assigned = std::move(moved);  // frees the 8x8 target's objects
  EXPECT_EQ(assigned.width(), kWidth);
  assigned.bind();
  context_->gl().ClearColor(0, 1, 0, 1);
  context_->gl().Clear(GL_COLOR_BUFFER_BIT);
  auto image = assigned.read_rgba8();
  ASSERT_TRUE(image) << image.error().message();
  EXPECT_EQ(test::pixel(*image, kWidth, kWidth - 1, kHeight - 1), (Rgba8{0, 255, 0, 255}));
}

}  // namespace
}  // namespace flythrough
