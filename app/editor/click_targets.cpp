#include "click_targets.h"

#include <imgui_internal.h>

namespace isoemp::editor {
namespace {

// One ImGui context (one editor window) at a time: plain statics suffice.
std::vector<ClickTarget> recording, last;
std::string scroll_request;

void note(const ImGuiWindow* window, const ImGuiLastItemData& item, bool hovered, bool pressed,
          const std::string& label, const std::string& shown) {
  ImRect rect = item.Rect;
  rect.ClipWithFull(window->DrawList->_ClipRectStack.empty()
                        ? window->ClipRect
                        : ImRect(window->DrawList->_ClipRectStack.back()));
  ClickTarget t;
  t.label = label;
  t.shown = shown;
  t.min = rect.Min;
  t.max = rect.Max;
  t.enabled = !(item.InFlags & ImGuiItemFlags_Disabled);
  t.visible = !window->Hidden && !window->RootWindow->Hidden && rect.GetWidth() >= 1.0f &&
              rect.GetHeight() >= 1.0f;
  t.hovered = hovered;
  t.pressed = pressed;
  t.window = window->RootWindow;
  recording.push_back(std::move(t));
}

}  // namespace

bool clickable(bool pressed, const std::string& label, const std::string& shown) {
  ImGuiContext& g = *GImGui;
  note(g.CurrentWindow, g.LastItemData, ImGui::IsItemHovered(), pressed || ImGui::IsItemActivated(),
       label, shown);
  if (!scroll_request.empty() && (scroll_request == label || scroll_request == shown)) {
    ImGui::SetScrollHereY(0.5f);
    scroll_request.clear();
  }
  return pressed;
}

namespace {

// A widget that opens a popup (a menu, a combo), noted as `path`.
bool clickable_opener(bool open, const std::string& path) {
  if (!open) {
    clickable(false, path);
  } else {
    // Inside the popup now: its header is the item the popup was begun after, in the window
    // below it.
    const ImGuiContext& g = *GImGui;
    note(g.CurrentWindowStack[g.CurrentWindowStack.Size - 2].Window,
         g.CurrentWindowStack.back().ParentLastItemDataBackup, false, true, path, "");
  }
  return open;
}

}  // namespace

bool clickable_menu(const char* label, const std::string& path) {
  return clickable_opener(ImGui::BeginMenu(label), path);
}

bool clickable_combo(const char* label, const char* preview, const std::string& path) {
  return clickable_opener(ImGui::BeginCombo(label, preview), path);
}

void begin_click_frame() { recording.clear(); }

void end_click_frame() { last.swap(recording); }

const std::vector<ClickTarget>& last_click_targets() { return last; }

const ClickTarget* find_click_target(const std::string& label) {
  const ClickTarget* best = nullptr;
  int best_depth = -1;
  const ImGuiContext& g = *GImGui;
  for (const ClickTarget& t : last) {
    if (t.label != label && t.shown != label) continue;
    int depth = 0;  // ImGui's windows are in display order, back to front
    for (int i = 0; i < g.Windows.Size; ++i) {
      if (g.Windows[i] == t.window) depth = i;
    }
    if (t.visible) depth += g.Windows.Size;  // a widget in sight before one scrolled away
    if (depth > best_depth) {
      best = &t;
      best_depth = depth;
    }
  }
  return best;
}

void scroll_to_click_target(const std::string& label) { scroll_request = label; }

}  // namespace isoemp::editor
