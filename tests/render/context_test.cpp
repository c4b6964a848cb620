// Offscreen contexts: every backend in one process, drawing the same triangle into a RenderTarget;
// creation, switching, destruction and re-creation; and the errors for unknown or missing backends.
#include "render/gl_context.h"
#include "render/render_target.h"
#include "triangle_scene.h"

#include <gtest/gtest.h>

#include <iostream>
#include <memory>
#include <string>
#include <vector>

namespace flythrough {
namespace {

using test::Rgba8;
using test::TriangleScene;

constexpr int kWidth = 64;  // not square, so a width/height swap shows
constexpr int kHeight = 48;
constexpr std::array<float, 4> kTriangleColor{1.0f, 0.25f, 0.0f, 1.0f};
// GL may convert a float color to either unorm8 neighbor of f * 255 (GL 4.5 section 2.3.5.2), so
// flat colors are compared within 1 per channel; 0 and 1 are exact but share the same rule here.
constexpr int kUnorm8Tolerance = 1;

std::unique_ptr<GlContext> make_context(const std::string& backend, EglPlatform platform = EglPlatform::Auto) {
  OffscreenContextOptions options;
  options.backend = backend;
  options.egl_platform = platform;
  Result<std::unique_ptr<GlContext>> r = create_offscreen_context(options);
  EXPECT_TRUE(r) << backend << ": " << r.error().message();
  return r ? std::move(*r) : nullptr;
}

// Draws the triangle on `context` into a new target with `samples` and reads it back.
std::vector<std::uint8_t> draw_triangle(GlContext& context, int samples,
                                        const std::array<float, 4>& color = kTriangleColor) {
  auto target = RenderTarget::create(context, {.width = kWidth, .height = kHeight, .samples = samples});
  EXPECT_TRUE(target) << target.error().message();
  if (!target) return {};
  TriangleScene scene = TriangleScene::create(context);
  EXPECT_TRUE(scene.ok()) << scene.error;
  target->bind();
  scene.draw(color);
  auto image = target->read_rgba8();
  EXPECT_TRUE(image) << image.error().message();
  return image ? std::move(*image) : std::vector<std::uint8_t>{};
}

// The triangle is the lower-left half of the target (x + y < 0 in clip space). The points are far
// (>= 8 pixels) from every edge, so coverage there is all or nothing whatever the sample pattern.
void expect_triangle_image(const std::vector<std::uint8_t>& image, const std::string& label,
                           const std::array<float, 4>& color = kTriangleColor) {
  ASSERT_EQ(image.size(), std::size_t{kWidth} * kHeight * 4) << label;
  struct Probe {
    double x, y;
    bool inside;
  };
  const Probe probes[] = {
      {0.3, -0.6, true},   // lower right of the inside; its row-flipped twin (0.3, 0.6) is outside
      {-0.6, -0.6, true},  // near the right angle
      {-0.6, 0.3, true},   // upper left of the inside; its column-mirrored twin is outside
      {0.3, 0.6, false},   // above the hypotenuse
      {0.6, -0.3, false},   {-0.95, -0.95, false},  // left of and below the corner
      {-0.95, 0.95, false},                         // the first pixel of the first row (top left)
  };
  const Rgba8 inside = test::to_rgba8(color);
  const Rgba8 outside = test::to_rgba8(test::kClearColor);
  for (const Probe& p : probes) {
    const Rgba8 got = test::pixel_at_ndc(image, kWidth, kHeight, p.x, p.y);
    const Rgba8 want = p.inside ? inside : outside;
    EXPECT_LE(test::max_channel_difference(got, want), kUnorm8Tolerance)
        << label << " at clip (" << p.x << ", " << p.y << "): got " << test::to_string(got) << ", want "
        << test::to_string(want) << (p.inside ? " (triangle)" : " (clear color)");
  }
}

TEST(OffscreenContext, UnknownBackendIsAClearError) {
  OffscreenContextOptions options;
  options.backend = "vulkan";
  Result<std::unique_ptr<GlContext>> r = create_offscreen_context(options);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().message(), "unknown GL backend \"vulkan\" (expected one of: osmesa, egl)");
}

TEST(OffscreenContext, BackendNamesAreTheAcceptedOnes) {
  std::vector<std::string> names;
  for (std::string_view n : offscreen_backend_names()) names.emplace_back(n);
  EXPECT_EQ(names, (std::vector<std::string>{"osmesa", "egl"}));
}

TEST(OffscreenContext, MissingLibraryIsAClearError) {
  OffscreenContextOptions options;
  options.osmesa_library = "libflythrough-no-such-library.so";
  Result<std::unique_ptr<GlContext>> r = create_offscreen_context(options);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().message().rfind("osmesa: cannot load libflythrough-no-such-library.so: ", 0), 0u)
      << r.error().message();
  EXPECT_NE(r.error().message().find("(Debian package libosmesa6)"), std::string::npos) << r.error().message();

  options.backend = "egl";
  options.egl_library = "libflythrough-no-such-library.so";
  r = create_offscreen_context(options);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().message().rfind("egl: cannot load libflythrough-no-such-library.so: ", 0), 0u)
      << r.error().message();
  EXPECT_NE(r.error().message().find("(Debian package libegl1)"), std::string::npos) << r.error().message();
}

TEST(OffscreenContext, LibraryWithoutTheApiIsAClearError) {
  OffscreenContextOptions options;
  options.osmesa_library = "libm.so.6";  // loads fine, exports no OSMesa functions
  Result<std::unique_ptr<GlContext>> r = create_offscreen_context(options);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().message().rfind("osmesa: libm.so.6 lacks OSMesaCreateContextAttribs", 0), 0u)
      << r.error().message();

  options.backend = "egl";
  options.egl_library = "libm.so.6";
  r = create_offscreen_context(options);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().message(), "egl: libm.so.6 lacks core EGL 1.4 functions");
}

TEST(OffscreenContext, DefaultBackendIsOsMesa) {
  Result<std::unique_ptr<GlContext>> r = create_offscreen_context({});
  ASSERT_TRUE(r) << r.error().message();
  EXPECT_EQ((*r)->backend(), "osmesa");
}

class EveryBackend : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryBackend, IsCoreProfile33OrNewerAndCurrent) {
  auto context = make_context(GetParam());
  ASSERT_NE(context, nullptr);
  EXPECT_TRUE(context->is_current());
  EXPECT_EQ(context->backend(), GetParam());
  EXPECT_GE(context->version(), kMinGlVersion);
  EXPECT_TRUE(context->gl().VERSION_3_3);
  GLint profile = 0;
  context->gl().GetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
  EXPECT_TRUE(profile & GL_CONTEXT_CORE_PROFILE_BIT) << "profile mask " << profile;
  const std::string renderer = context->renderer_string();
  EXPECT_FALSE(renderer.empty());
  // Printed for the log: on Mesa without a GPU this is llvmpipe for every backend.
  std::cout << "[ renderer ] " << context->description() << ": " << renderer << " | " << context->version_string()
            << "\n";
  RecordProperty("renderer", renderer);
}

TEST_P(EveryBackend, DrawsTheTriangleWithAndWithoutMsaa) {
  auto context = make_context(GetParam());
  ASSERT_NE(context, nullptr);
  for (int samples : {1, 4}) {
    expect_triangle_image(draw_triangle(*context, samples), GetParam() + " samples " + std::to_string(samples));
  }
}

INSTANTIATE_TEST_SUITE_P(Backends, EveryBackend, ::testing::Values("osmesa", "egl"),
                         [](const auto& info) { return info.param; });

TEST(OffscreenContext, EglSurfacelessAndDeviceBothDraw) {
  for (EglPlatform platform : {EglPlatform::Surfaceless, EglPlatform::Device}) {
    const char* name = platform == EglPlatform::Surfaceless ? "surfaceless" : "device";
    auto context = make_context("egl", platform);
    ASSERT_NE(context, nullptr) << name;
    const std::string want =
        platform == EglPlatform::Surfaceless ? "EGL_MESA_platform_surfaceless" : "EGL_EXT_platform_device";
    EXPECT_NE(context->description().find(want), std::string::npos) << context->description();
    expect_triangle_image(draw_triangle(*context, 4), std::string("egl ") + name);
  }
}

TEST(OffscreenContext, BackendsGiveIdenticalImages) {
  auto osmesa = make_context("osmesa");
  auto egl = make_context("egl");
  ASSERT_NE(osmesa, nullptr);
  ASSERT_NE(egl, nullptr);
  // Byte-identical only from the same rasterizer (on Mesa without a GPU both are llvmpipe from one
  // Mesa build: same sample positions, same arithmetic). A GPU behind EGL legitimately differs at
  // the triangle's edges, which the per-backend tests cover.
  if (osmesa->renderer_string() != egl->renderer_string()) {
    GTEST_SKIP() << "different renderers: " << osmesa->renderer_string() << " vs " << egl->renderer_string();
  }
  for (int samples : {1, 4}) {
    const std::vector<std::uint8_t> a = draw_triangle(*osmesa, samples);
    const std::vector<std::uint8_t> b = draw_triangle(*egl, samples);
    expect_triangle_image(a, "osmesa samples " + std::to_string(samples));
    ASSERT_EQ(a.size(), b.size());
    std::size_t differing = 0;
    for (std::size_t i = 0; i < a.size(); ++i) differing += a[i] != b[i];
    EXPECT_EQ(differing, 0u) << "samples " << samples << ": " << differing << " of " << a.size()
                             << " bytes differ between osmesa and egl";
  }
}

TEST(OffscreenContext, MakeCurrentSwitchesBetweenLibraries) {
  auto osmesa = make_context("osmesa");
  ASSERT_NE(osmesa, nullptr);
  EXPECT_TRUE(osmesa->is_current());
  auto egl = make_context("egl");
  ASSERT_NE(egl, nullptr);
  EXPECT_TRUE(egl->is_current()) << "a new context is current";
  EXPECT_FALSE(osmesa->is_current());

  // Objects on both contexts, used alternately: each call must reach its own context.
  auto target_a = RenderTarget::create(*osmesa, {.width = kWidth, .height = kHeight, .samples = 4});
  auto target_b = RenderTarget::create(*egl, {.width = kWidth, .height = kHeight, .samples = 4});
  ASSERT_TRUE(target_a) << target_a.error().message();
  ASSERT_TRUE(target_b) << target_b.error().message();
  TriangleScene scene_a = TriangleScene::create(*osmesa);
  TriangleScene scene_b = TriangleScene::create(*egl);
  ASSERT_TRUE(scene_a.ok() && scene_b.ok()) << scene_a.error << scene_b.error;
  const std::array<float, 4> green{0.0f, 1.0f, 0.0f, 1.0f};
  for (int round = 0; round < 2; ++round) {
    ASSERT_TRUE(osmesa->make_current());
    target_a->bind();
    scene_a.draw(kTriangleColor);
    ASSERT_TRUE(egl->make_current());
    EXPECT_FALSE(osmesa->is_current());
    target_b->bind();
    scene_b.draw(green);
    auto a = target_a->read_rgba8();  // makes osmesa current again
    EXPECT_TRUE(osmesa->is_current());
    auto b = target_b->read_rgba8();
    ASSERT_TRUE(a && b) << a.error().message() << b.error().message();
    expect_triangle_image(*a, "osmesa round " + std::to_string(round));
    expect_triangle_image(*b, "egl round " + std::to_string(round), green);
  }
  ASSERT_TRUE(egl->is_current()) << "the last read was on egl";
  osmesa->release_current();  // not current: no-op
  EXPECT_TRUE(egl->is_current());
  egl->release_current();
  EXPECT_FALSE(osmesa->is_current());
  EXPECT_FALSE(egl->is_current());
  EXPECT_TRUE(osmesa->make_current()) << "and back from no context at all";
}

TEST(OffscreenContext, FailedCreationAndDestructionKeepTheCurrentContext) {
  auto osmesa = make_context("osmesa");
  ASSERT_NE(osmesa, nullptr);
  OffscreenContextOptions missing;
  missing.backend = "egl";
  missing.egl_library = "libflythrough-no-such-library.so";
  ASSERT_FALSE(create_offscreen_context(missing));
  EXPECT_TRUE(osmesa->is_current()) << "a failed creation leaves the previous context current";

  auto egl = make_context("egl");
  ASSERT_NE(egl, nullptr);
  ASSERT_TRUE(osmesa->make_current());
  egl.reset();  // destroyed while osmesa is current
  EXPECT_TRUE(osmesa->is_current()) << "destroying another context keeps this one current";
  expect_triangle_image(draw_triangle(*osmesa, 4), "osmesa after destroying egl");
}

TEST(OffscreenContext, CreateDestroyAndRecreateInOneProcess) {
  for (int round = 0; round < 3; ++round) {
    const std::string label = "round " + std::to_string(round);
    auto osmesa = make_context("osmesa");
    auto egl = make_context("egl");
    ASSERT_NE(osmesa, nullptr) << label;
    ASSERT_NE(egl, nullptr) << label;
    expect_triangle_image(draw_triangle(*osmesa, 4), "osmesa " + label);
    expect_triangle_image(draw_triangle(*egl, 1), "egl " + label);
    // Destroy in both orders, with the other one current or the one being destroyed current.
    if (round % 2 == 0) {
      osmesa.reset();
      expect_triangle_image(draw_triangle(*egl, 4), "egl after osmesa is gone " + label);
      egl.reset();
    } else {
      egl.reset();
      expect_triangle_image(draw_triangle(*osmesa, 1), "osmesa after egl is gone " + label);
      osmesa.reset();
    }
  }
  // Two of the same backend at once, too.
  auto first = make_context("egl");
  auto second = make_context("egl");
  ASSERT_NE(first, nullptr);
  ASSERT_NE(second, nullptr);
  expect_triangle_image(draw_triangle(*first, 4), "first egl");
  expect_triangle_image(draw_triangle(*second, 4), "second egl");
  first.reset();
  expect_triangle_image(draw_triangle(*second, 1), "second egl after the first is gone");
}

}  // namespace
}  // namespace flythrough
