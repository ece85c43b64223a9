// glad first: it stands in for GL/gl.h, which osmesa.h would include.
#include <glad/gl.h>

#include <GL/osmesa.h>

#include <vector>

#include "common/error.h"
#include "render/driver_heap.h"
#include "render/gl_context.h"

namespace isoemp {
namespace {

class OsMesaContext : public GlContext {
 public:
  OsMesaContext(int width, int height)
      : width_(width), height_(height), buffer_(static_cast<size_t>(width) * height * 4) {
    const int attributes[] = {OSMESA_FORMAT,
                              OSMESA_RGBA,
                              OSMESA_DEPTH_BITS,
                              24,
                              OSMESA_STENCIL_BITS,
                              0,
                              OSMESA_PROFILE,
                              OSMESA_CORE_PROFILE,
                              OSMESA_CONTEXT_MAJOR_VERSION,
                              3,
                              OSMESA_CONTEXT_MINOR_VERSION,
                              3,
                              0};
    keep_freed_heap_for_gl();
    context_ = OSMesaCreateContextAttribs(attributes, nullptr);
    if (!context_) throw Error("OSMesa: cannot create an OpenGL 3.3 core context");
    make_current();
    if (!gladLoadGL(reinterpret_cast<GLADloadfunc>(OSMesaGetProcAddress))) {
      throw Error("OSMesa: cannot load OpenGL functions");
    }
  }
  ~OsMesaContext() override { OSMesaDestroyContext(context_); }

  void make_current() override {
    if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, width_, height_)) {
      throw Error("OSMesa: cannot make the context current");
    }
    OSMesaPixelStore(OSMESA_Y_UP, 1);
  }
  int width() const override { return width_; }
  int height() const override { return height_; }
  void present() override { glFinish(); }

 private:
  int width_, height_;
  std::vector<unsigned char> buffer_;
  OSMesaContext context_ = nullptr;
};

}  // namespace

std::unique_ptr<GlContext> make_offscreen_context(int width, int height) {
  if (width <= 0 || height <= 0 || width > 16384 || height > 16384) {
    throw Error("image size " + std::to_string(width) + "x" + std::to_string(height) +
                ": expected 1 to 16384 pixels each way");
  }
  return std::make_unique<OsMesaContext>(width, height);
}

std::string GlContext::description() const {
  const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  return std::string(renderer ? renderer : "?") + ", OpenGL " + (version ? version : "?");
}

}  // namespace isoemp
