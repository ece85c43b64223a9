#pragma once

#include <optional>
#include <string>

#include "editor_app.h"

namespace isoemp::editor {

struct EditorLaunch {
  EditorOptions options;
  int width = 1280, height = 800;
  bool headless = false;  // an OSMesa buffer instead of a window
  // Screenshot mode: run `updates` updates, save the whole editor (view and panels) as a PNG
  // once the view shows them, and return.
  std::string png;
  int updates = 0;
  // Script mode: run the editor script (editor_script.h) and return; ScriptFailure on a bad or
  // failed line.
  std::string script;
};

// Runs the editor until the user quits (or the screenshot is saved). Throws Error when no
// window or OpenGL 3.3 context can be had.
void run_editor(const EditorLaunch& launch);

// `isoemp bench edit`: frame times of the whole editor (panels, view, robot playing) on
// OSMesa while idle and while the search runs, and the updates per second reached.
struct EditorBenchResult {
  std::string renderer;
  int threads = 0;
  double idle_median_ms = 0, idle_p90_ms = 0;
  double searching_median_ms = 0, searching_p90_ms = 0;
  double updates_per_second = 0;
  int frames = 0;
};
EditorBenchResult bench_editor(const std::string& scene, int width, int height, int frames,
                               int threads);

}  // namespace isoemp::editor
