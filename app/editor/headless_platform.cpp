#include "headless_platform.h"

#include <imgui.h>

namespace isoemp::editor {

HeadlessPlatform::HeadlessPlatform(int width, int height)
    : context_(make_offscreen_context(width, height)) {}

void HeadlessPlatform::begin_frame() {
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize =
      ImVec2(static_cast<float>(context_->width()), static_cast<float>(context_->height()));
  io.DisplayFramebufferScale = ImVec2(1, 1);
  io.DeltaTime = 1.0f / 60.0f;
}

}  // namespace isoemp::editor
