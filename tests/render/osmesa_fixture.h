// A GoogleTest fixture with an OSMesa context made for each test, for the renderer's GL tests.
//
//   using MyRenderTest = flythrough::test::OsmesaContextTest;
//   TEST_F(MyRenderTest, Draws) { auto renderer = SceneRenderer::create(*context_, scene, {}); }
#pragma once

#include "render/gl_context.h"

#include <gtest/gtest.h>

#include <memory>

namespace flythrough::test {

class OsmesaContextTest : public ::testing::Test {
 protected:
  void SetUp() override {
    auto r = create_offscreen_context({});
    ASSERT_TRUE(r) << r.error().message();
    context_ = std::move(*r);
  }
  std::unique_ptr<GlContext> context_;
};

}  // namespace flythrough::test
