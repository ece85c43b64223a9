#pragma once

#include <memory>

#include "editor_platform.h"

namespace isoemp::editor {

// Key codes of ImGui's KeysDown, as GLFW numbers them (GLFW_KEY_*): letters and digits are
// their ASCII capitals.
constexpr int kKeyEscape = 256, kKeyEnter = 257, kKeyTab = 258, kKeyBackspace = 259,
              kKeyDelete = 261, kKeyRight = 262, kKeyLeft = 263, kKeyDown = 264, kKeyUp = 265,
              kKeyHome = 268, kKeyEnd = 269;

// An OSMesa buffer of a fixed size: no display, no input, a steady 60 Hz clock so that
// screenshots do not depend on how fast the machine is.
class HeadlessPlatform : public EditorPlatform {
 public:
  HeadlessPlatform(int width, int height);

  GlContext& context() override { return *context_; }
  void begin_frame() override;
  bool close_requested() override { return false; }
  void cancel_close() override {}
  std::vector<std::string> take_dropped_files() override { return {}; }
  void set_title(const std::string&) override {}

 private:
  std::unique_ptr<GlContext> context_;
};

}  // namespace isoemp::editor
