#include "headless_platform.h"

#include <utility>

#include <imgui.h>

namespace isoemp::editor {

HeadlessPlatform::HeadlessPlatform(int width, int height)
    : context_(make_offscreen_context(width, height)) {
  // The keys as the GLFW backend maps them (GLFW's key codes; letters are their capitals), so
  // that scripted keys mean the same in a window and here. ImGui keeps the clipboard itself.
  ImGuiIO& io = ImGui::GetIO();
  const std::pair<ImGuiKey_, int> keys[] = {{ImGuiKey_Tab, kKeyTab},
                                            {ImGuiKey_LeftArrow, kKeyLeft},
                                            {ImGuiKey_RightArrow, kKeyRight},
                                            {ImGuiKey_UpArrow, kKeyUp},
                                            {ImGuiKey_DownArrow, kKeyDown},
                                            {ImGuiKey_PageUp, 266},
                                            {ImGuiKey_PageDown, 267},
                                            {ImGuiKey_Home, kKeyHome},
                                            {ImGuiKey_End, kKeyEnd},
                                            {ImGuiKey_Insert, 260},
                                            {ImGuiKey_Delete, kKeyDelete},
                                            {ImGuiKey_Backspace, kKeyBackspace},
                                            {ImGuiKey_Space, ' '},
                                            {ImGuiKey_Enter, kKeyEnter},
                                            {ImGuiKey_Escape, kKeyEscape},
                                            {ImGuiKey_KeyPadEnter, 335},
                                            {ImGuiKey_A, 'A'},
                                            {ImGuiKey_C, 'C'},
                                            {ImGuiKey_V, 'V'},
                                            {ImGuiKey_X, 'X'},
                                            {ImGuiKey_Y, 'Y'},
                                            {ImGuiKey_Z, 'Z'}};
  for (const auto& [key, code] : keys) io.KeyMap[key] = code;
}

void HeadlessPlatform::begin_frame() {
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize =
      ImVec2(static_cast<float>(context_->width()), static_cast<float>(context_->height()));
  io.DisplayFramebufferScale = ImVec2(1, 1);
  io.DeltaTime = 1.0f / 60.0f;
}

}  // namespace isoemp::editor
