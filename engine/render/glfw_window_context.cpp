#include <glad/gl.h>
// GLFW after glad: glad provides the GL declarations.
#include <GLFW/glfw3.h>

#include "common/error.h"
#include "render/driver_heap.h"
#include "render/glfw_window_context.h"

namespace isoemp {
namespace {

std::string last_glfw_error() {
  const char* text = nullptr;
  glfwGetError(&text);
  return text ? text : "unknown reason";
}

}  // namespace

struct GlfwWindowContext::Impl {
  GLFWwindow* window = nullptr;
  std::vector<std::string> dropped;
};

GlfwWindowContext::GlfwWindowContext(const std::string& title, int width, int height)
    : impl_(std::make_unique<Impl>()) {
  keep_freed_heap_for_gl();
  if (!glfwInit()) throw Error("cannot open a window: " + last_glfw_error());
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  impl_->window = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (!impl_->window) {
    const std::string why = last_glfw_error();
    glfwTerminate();
    throw Error("cannot open a window: " + why);
  }
  glfwSetWindowUserPointer(impl_->window, impl_.get());
  glfwSetDropCallback(impl_->window, [](GLFWwindow* w, int count, const char** paths) {
    auto* impl = static_cast<Impl*>(glfwGetWindowUserPointer(w));
    for (int i = 0; i < count; ++i) impl->dropped.emplace_back(paths[i]);
  });
  make_current();
  glfwSwapInterval(1);
  if (!gladLoadGL(reinterpret_cast<GLADloadfunc>(glfwGetProcAddress))) {
    throw Error("cannot load OpenGL functions for the window");
  }
}

GlfwWindowContext::~GlfwWindowContext() {
  if (impl_->window) glfwDestroyWindow(impl_->window);
  glfwTerminate();
}

void GlfwWindowContext::make_current() { glfwMakeContextCurrent(impl_->window); }
int GlfwWindowContext::width() const {
  int w = 0, h = 0;
  glfwGetFramebufferSize(impl_->window, &w, &h);
  return w;
}
int GlfwWindowContext::height() const {
  int w = 0, h = 0;
  glfwGetFramebufferSize(impl_->window, &w, &h);
  return h;
}
void GlfwWindowContext::present() { glfwSwapBuffers(impl_->window); }
bool GlfwWindowContext::should_close() const { return glfwWindowShouldClose(impl_->window); }
void GlfwWindowContext::request_close() { glfwSetWindowShouldClose(impl_->window, GLFW_TRUE); }
void GlfwWindowContext::cancel_close() { glfwSetWindowShouldClose(impl_->window, GLFW_FALSE); }
void GlfwWindowContext::poll_events() { glfwPollEvents(); }
void GlfwWindowContext::set_title(const std::string& title) {
  glfwSetWindowTitle(impl_->window, title.c_str());
}
std::vector<std::string> GlfwWindowContext::take_dropped_files() {
  std::vector<std::string> out;
  out.swap(impl_->dropped);
  return out;
}
void* GlfwWindowContext::native_handle() const { return impl_->window; }

}  // namespace isoemp
