#pragma once

#include <memory>
#include <string>

#include "render/png_image.h"

namespace isoemp {

// Where OpenGL 3.3 core calls go: a window or an offscreen buffer. The renderer draws into
// whatever context is current and never knows which kind made it.
class GlContext {
 public:
  virtual ~GlContext() = default;
  virtual void make_current() = 0;
  // Size of the default framebuffer in pixels.
  virtual int width() const = 0;
  virtual int height() const = 0;
  // Shows the frame (a window) or finishes it (a buffer).
  virtual void present() = 0;
  // Human-readable GL_RENDERER / GL_VERSION, for logs.
  std::string description() const;
};

// An OSMesa buffer (llvmpipe): no display needed. Throws Error when OSMesa cannot give a
// 3.3 core context.
std::unique_ptr<GlContext> make_offscreen_context(int width, int height);

}  // namespace isoemp
