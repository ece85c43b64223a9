#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "render/gl_context.h"

namespace isoemp {

// A GLFW window with an OpenGL 3.3 core context (the editor's). Needs a display; throws
// Error with GLFW's reason when there is none.
class GlfwWindowContext : public GlContext {
 public:
  GlfwWindowContext(const std::string& title, int width, int height);
  ~GlfwWindowContext() override;

  void make_current() override;
  int width() const override;
  int height() const override;
  void present() override;

  bool should_close() const;
  void request_close();
  void cancel_close();  // the user declined (e.g. unsaved changes)
  void poll_events();
  void set_title(const std::string& title);
  // Files dropped onto the window since the last call.
  std::vector<std::string> take_dropped_files();
  // The GLFWwindow*, for platform code (ImGui's GLFW backend) that needs it.
  void* native_handle() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace isoemp
