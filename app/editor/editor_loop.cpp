#include "editor_loop.h"

#include <algorithm>
#include <chrono>
#include <thread>

#include "common/error.h"
#include "editor_host.h"
#include "editor_script.h"
#include "render/png_image.h"
#include "scene/problem_builder.h"

namespace isoemp::editor {
namespace {

using Clock = std::chrono::steady_clock;

bool shows_updates(EditorApp& app, int updates) {
  if (!app.caught_up()) return false;
  const auto view = app.session().view();
  const Snapshot* latest = view->latest();
  return !view->error.empty() ||
         (latest && !view->running && (latest->update >= updates || view->done));
}

}  // namespace

void run_editor(const EditorLaunch& launch) {
  EditorHost host(launch.options, launch.headless, launch.width, launch.height);
  EditorApp& app = host.app();
  if (!launch.script.empty()) {
    run_editor_script(host, launch.script, launch.headless);
    return;
  }
  const bool script = !launch.png.empty();
  enum class Stage { kLoading, kSearching, kSettling } stage = Stage::kLoading;
  int settle = 0;
  auto last = Clock::now();
  while (!app.quit()) {
    const auto now = Clock::now();
    const double dt =
        launch.headless ? 1.0 / 60.0 : std::chrono::duration<double>(now - last).count();
    last = now;
    host.frame(std::max(dt, 1e-4));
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
        write_png(launch.png, host.screenshot());
        return;
      }
    }
    host.present();
    host.platform().set_title(app.title());
  }
}

EditorBenchResult bench_editor(const std::string& scene, int width, int height, int frames,
                               int threads) {
  EditorOptions options;
  options.scene = scene;
  options.threads = threads;
  options.interactive = false;
  EditorHost host(options, true, width, height);
  EditorApp& app = host.app();
  app.playback() = Playback{};  // the robot plays from the start, as in a session
  const auto catch_up = [&] {
    for (int i = 0; i < 3 && !app.caught_up(); ++i) {
      host.frame(1.0 / 60.0);
      app.session().wait_idle();
    }
  };
  // Long enough that the search runs through every measured frame: as many updates as the
  // history's memory limit allows for this scene's T.
  catch_up();
  const auto first = app.session().view()->latest();
  const long long T = first ? std::max<long long>(first->q.rows(), 1) : 1000;
  Scene long_search = app.document().scene();
  long_search.optimizer.updates =
      static_cast<int>(std::clamp<long long>(kMaxUpdatesTimesSamples / T - 1, 1, 1000000));
  app.document().edit(long_search, "bench");

  EditorBenchResult result;
  result.renderer = host.platform().context().description();
  result.frames = frames;
  const auto measure = [&](double& median, double& p90) {
    std::vector<double> ms;
    for (int i = 0; i < frames; ++i) {
      const auto start = Clock::now();
      host.frame(1.0 / 60.0);
      host.present();  // glFinish: the frame is drawn
      ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - start).count());
    }
    std::sort(ms.begin(), ms.end());
    median = ms[ms.size() / 2];
    p90 = ms[std::min(ms.size() - 1, ms.size() * 9 / 10)];
  };
  catch_up();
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
