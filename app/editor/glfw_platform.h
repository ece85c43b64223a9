#pragma once

#include <memory>

#include "editor_platform.h"
#include "render/glfw_window_context.h"

namespace isoemp::editor {

// A GLFW window with ImGui's GLFW backend (Debian's libimgui) for input.
class GlfwPlatform : public EditorPlatform {
 public:
  GlfwPlatform(int width, int height);  // needs an ImGui context; throws Error without a display
  ~GlfwPlatform() override;

  GlContext& context() override { return window_; }
  void begin_frame() override;
  bool close_requested() override { return window_.should_close(); }
  void cancel_close() override { window_.cancel_close(); }
  std::vector<std::string> take_dropped_files() override { return window_.take_dropped_files(); }
  void set_title(const std::string& title) override;

 private:
  GlfwWindowContext window_;
  std::string title_;
};

}  // namespace isoemp::editor
