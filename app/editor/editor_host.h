#pragma once

#include <functional>
#include <memory>

#include "editor_app.h"
#include "editor_platform.h"
#include "render/png_image.h"

namespace isoemp::editor {

// Everything one editor window needs, in the order it must be made and unmade: ImGui's
// context, the platform (window or OSMesa buffer), ImGui's GL backend, the renderer and the
// app. The loop, the benchmark and tests that drive the editor frame by frame share it.
class EditorHost {
 public:
  EditorHost(const EditorOptions& options, bool headless, int width, int height);
  ~EditorHost();

  EditorApp& app();
  EditorPlatform& platform();
  // One frame of the whole editor. `input` runs after the platform's events and before the
  // panels: tests move the mouse and press keys there.
  void frame(double dt, const std::function<void()>& input = nullptr);
  // Shows the frame (a window) or finishes it (OSMesa).
  void present();
  // The whole window as it was drawn by the last frame.
  Image screenshot();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace isoemp::editor
