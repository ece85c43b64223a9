#include "glfw_platform.h"

#include <imgui.h>
#include <imgui_impl_glfw.h>

namespace isoemp::editor {

GlfwPlatform::GlfwPlatform(int width, int height) : window_("isoemp editor", width, height) {
  // Chains to the window's own callbacks (file drops stay with GlfwWindowContext).
  ImGui_ImplGlfw_InitForOpenGL(static_cast<GLFWwindow*>(window_.native_handle()), true);
}

GlfwPlatform::~GlfwPlatform() { ImGui_ImplGlfw_Shutdown(); }

void GlfwPlatform::begin_frame() {
  window_.poll_events();
  ImGui_ImplGlfw_NewFrame();
}

void GlfwPlatform::set_title(const std::string& title) {
  if (title == title_) return;
  title_ = title;
  window_.set_title(title);
}

}  // namespace isoemp::editor
