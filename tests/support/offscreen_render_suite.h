#pragma once

#include <gtest/gtest.h>

#include "render/gl_context.h"
#include "render/renderer.h"

namespace isoemp::test {

// A test suite that draws W x H images with one OSMesa context and renderer, made before its
// first test and freed after its last.
template <int W, int H>
class OffscreenRenderSuite : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    context_ = make_offscreen_context(W, H).release();
    renderer_ = new Renderer;
  }
  static void TearDownTestSuite() {
    delete renderer_;
    delete context_;
    renderer_ = nullptr;
    context_ = nullptr;
  }
  static Image render(const RenderFrame& frame, const OrbitCamera& camera) {
    return renderer_->render_image(frame, camera, W, H);
  }
  inline static GlContext* context_ = nullptr;
  inline static Renderer* renderer_ = nullptr;
};

}  // namespace isoemp::test
