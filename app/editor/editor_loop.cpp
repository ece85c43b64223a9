#include "editor_loop.h"

#include <glad/gl.h>

#include <algorithm>
#include <chrono>
#include <thread>

#include <imgui.h>
#include <imgui_impl_opengl3.h>

#include "common/error.h"
#include "glfw_platform.h"
#include "headless_platform.h"
#include "render/png_image.h"
#include "render/renderer.h"

namespace isoemp::editor {
namespace {

using Clock = std::chrono::steady_clock;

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

// One frame of the whole editor; returns its wall time [s] (GL finished for headless).
void frame(EditorPlatform& platform, EditorApp& app, Renderer& renderer, double dt) {
  platform.begin_frame();
  if (platform.close_requested()) {
    app.request_quit();
    platform.cancel_close();
  }
  const auto dropped = platform.take_dropped_files();
  if (!dropped.empty()) app.drop_files(dropped);
  ImGui_ImplOpenGL3_NewFrame();
  ImGui::NewFrame();
  app.build_ui(dt);
  ImGui::Render();
  GlContext& gl = platform.context();
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(0, 0, gl.width(), gl.height());
  glClearColor(0.16f, 0.17f, 0.19f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  app.draw_view(renderer, gl.width(), gl.height());
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

std::unique_ptr<EditorPlatform> make_platform(bool headless, int width, int height) {
  if (headless) return std::make_unique<HeadlessPlatform>(width, height);
  return std::make_unique<GlfwPlatform>(width, height);
}

bool shows_updates(EditorApp& app, int updates) {
  if (!app.caught_up()) return false;
  const auto view = app.session().view();
  const Snapshot* latest = view->latest();
  return !view->error.empty() ||
         (latest && !view->running && (latest->update >= updates || view->done));
}

}  // namespace

void run_editor(const EditorLaunch& launch) {
  ImGuiContextScope imgui;
  auto platform = make_platform(launch.headless, launch.width, launch.height);
  ImGuiGlBackendScope backend;
  Renderer renderer;
  EditorApp app(launch.options, UserFiles());
  const bool script = !launch.png.empty();
  enum class Stage { kLoading, kSearching, kSettling } stage = Stage::kLoading;
  int settle = 0;
  auto last = Clock::now();
  while (!app.quit()) {
    const auto now = Clock::now();
    const double dt =
        launch.headless ? 1.0 / 60.0 : std::chrono::duration<double>(now - last).count();
    last = now;
    frame(*platform, app, renderer, std::max(dt, 1e-4));
    if (script) {
      if (stage == Stage::kLoading && (app.caught_up() || !app.document().has_scene())) {
        if (launch.updates > 0) app.session().step(launch.updates);
        stage = Stage::kSearching;
      }
      if (launch.headless) app.session().wait_idle();  // nothing to watch: no need to spin
      if (stage == Stage::kSearching &&
          (shows_updates(app, launch.updates) || !app.document().has_scene())) {
        stage = Stage::kSettling;
        settle = 3;  // ImGui sizes auto-sized windows over two frames
      } else if (stage == Stage::kSettling && --settle == 0) {
        GlContext& gl = platform->context();
        write_png(launch.png, read_framebuffer(0, 0, gl.width(), gl.height()));
        return;
      }
    }
    platform->context().present();
    platform->set_title(app.title());
  }
}

EditorBenchResult bench_editor(const std::string& scene, int width, int height, int frames,
                               int threads) {
  ImGuiContextScope imgui;
  HeadlessPlatform platform(width, height);
  ImGuiGlBackendScope backend;
  Renderer renderer;
  EditorOptions options;
  options.scene = scene;
  options.threads = threads;
  options.interactive = false;
  EditorApp app(options, UserFiles());
  app.playback() = {true, 0.0, 1.0, false};  // the robot plays, as in a session
  // Long enough that the search runs through every measured frame.
  Scene long_search = app.document().scene();
  long_search.optimizer.updates = 1000000;
  app.document().edit(long_search, "bench");

  EditorBenchResult result;
  result.renderer = platform.context().description();
  result.frames = frames;
  const auto measure = [&](double& median, double& p90) {
    std::vector<double> ms;
    for (int i = 0; i < frames; ++i) {
      const auto start = Clock::now();
      frame(platform, app, renderer, 1.0 / 60.0);
      platform.context().present();  // glFinish: the frame is drawn
      ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - start).count());
    }
    std::sort(ms.begin(), ms.end());
    median = ms[ms.size() / 2];
    p90 = ms[std::min(ms.size() - 1, ms.size() * 9 / 10)];
  };
  for (int i = 0; i < 3 && !app.caught_up(); ++i) {
    frame(platform, app, renderer, 1.0 / 60.0);
    app.session().wait_idle();
  }
  measure(result.idle_median_ms, result.idle_p90_ms);
  app.session().run();
  const int before = app.session().view()->latest() ? app.session().view()->latest()->update : 0;
  const auto start = Clock::now();
  measure(result.searching_median_ms, result.searching_p90_ms);
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  const auto view = app.session().view();
  app.session().pause();
  result.updates_per_second = view->latest() ? (view->latest()->update - before) / seconds : 0.0;
  result.threads = options.threads > 0
                       ? options.threads
                       : std::max(1, static_cast<int>(std::thread::hardware_concurrency()) - 1);
  if (!view->error.empty()) throw Error(view->error);
  return result;
}

}  // namespace isoemp::editor
