#include "editor_host.h"

#include <imgui.h>
#include <imgui_impl_opengl3.h>

#include "glfw_platform.h"
#include "headless_platform.h"
#include "render/renderer.h"

namespace isoemp::editor {
namespace {

// ImGui's context, for longer than the platform that feeds it.
class ImGuiContextScope {
 public:
  ImGuiContextScope() {
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;  // the layout is fixed; nothing to remember
    ImGui::StyleColorsDark();
    ImGuiStyle& style = ImGui::GetStyle();
    style.WindowRounding = 0.0f;
    style.FrameRounding = 3.0f;
    style.Colors[ImGuiCol_WindowBg].w = 0.94f;
  }
  ~ImGuiContextScope() { ImGui::DestroyContext(); }
};

// ImGui's OpenGL backend, for shorter than the GL context it draws with.
class ImGuiGlBackendScope {
 public:
  ImGuiGlBackendScope() { ImGui_ImplOpenGL3_Init("#version 330 core"); }
  ~ImGuiGlBackendScope() { ImGui_ImplOpenGL3_Shutdown(); }
};

std::unique_ptr<EditorPlatform> make_platform(bool headless, int width, int height) {
  if (headless) return std::make_unique<HeadlessPlatform>(width, height);
  return std::make_unique<GlfwPlatform>(width, height);
}

}  // namespace

// Members in the order they are made; destroyed in reverse.
struct EditorHost::Impl {
  Impl(const EditorOptions& options, bool headless, int width, int height)
      : platform(make_platform(headless, width, height)), app(options, UserFiles()) {}
  ImGuiContextScope imgui;
  std::unique_ptr<EditorPlatform> platform;
  ImGuiGlBackendScope backend;
  Renderer renderer;
  EditorApp app;
};

EditorHost::EditorHost(const EditorOptions& options, bool headless, int width, int height)
    : impl_(std::make_unique<Impl>(options, headless, width, height)) {}

EditorHost::~EditorHost() = default;

EditorApp& EditorHost::app() { return impl_->app; }
EditorPlatform& EditorHost::platform() { return *impl_->platform; }

void EditorHost::frame(double dt, const std::function<void()>& input) {
  EditorPlatform& platform = *impl_->platform;
  EditorApp& app = impl_->app;
  platform.begin_frame();
  if (platform.close_requested()) {
    app.request_quit();
    platform.cancel_close();
  }
  const auto dropped = platform.take_dropped_files();
  if (!dropped.empty()) app.drop_files(dropped);
  if (input) input();
  ImGui_ImplOpenGL3_NewFrame();
  ImGui::NewFrame();
  app.build_ui(dt);
  ImGui::Render();
  GlContext& gl = platform.context();
  begin_window_frame(gl.width(), gl.height(), Eigen::Vector3f(0.16f, 0.17f, 0.19f));
  app.draw_view(impl_->renderer, gl.width(), gl.height());
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

void EditorHost::present() { impl_->platform->context().present(); }

Image EditorHost::screenshot() {
  GlContext& gl = impl_->platform->context();
  return read_window(gl.width(), gl.height());
}

}  // namespace isoemp::editor
