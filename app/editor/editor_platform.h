#pragma once

#include <string>
#include <vector>

#include "render/gl_context.h"

namespace isoemp::editor {

// Where the editor runs: a GLFW window with its input, or an OSMesa buffer with none
// (screenshots, benchmarks). The editor and the renderer never know which.
class EditorPlatform {
 public:
  virtual ~EditorPlatform() = default;
  virtual GlContext& context() = 0;
  // Polls events and starts ImGui's platform frame (display size, time, input).
  virtual void begin_frame() = 0;
  virtual bool close_requested() = 0;
  virtual void cancel_close() = 0;
  virtual std::vector<std::string> take_dropped_files() = 0;
  virtual void set_title(const std::string& title) = 0;
};

}  // namespace isoemp::editor
