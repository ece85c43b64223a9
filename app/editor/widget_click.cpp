#include "widget_click.h"

#include <cfloat>
#include <cstdio>

#include <imgui.h>

#include "click_targets.h"
#include "common/error.h"

namespace isoemp::editor {
namespace {

// Frames a press is held: ImGui 1.86 reads the button's state once per frame, so a press and a
// release within one frame would be lost.
constexpr int kHoldFrames = 3;
// Frames a popup may take to appear: opened in one frame, sized while hidden in the next.
constexpr int kAppearFrames = 3;

std::string shown_labels() {
  std::string out;
  std::vector<std::string> seen;
  for (const ClickTarget& t : last_click_targets()) {
    if (!t.visible || !t.enabled) continue;
    bool again = false;
    for (const std::string& s : seen) again = again || s == t.label;
    if (again) continue;
    seen.push_back(t.label);
    out += (out.empty() ? "" : ", ") + t.label;
  }
  return out.empty() ? "nothing" : out;
}

void mouse(const InputFrame& frame, ImVec2 at, bool down) {
  frame([&] {
    ImGuiIO& io = ImGui::GetIO();
    io.MousePos = at;
    io.MouseDown[0] = down;
  });
}

std::string where(ImVec2 at) {
  char text[48];
  std::snprintf(text, sizeof text, "(%.0f, %.0f)", at.x, at.y);
  return text;
}

}  // namespace

void click_widget(const std::string& label, const InputFrame& frame) {
  const auto shown = [&] {
    const ClickTarget* t = find_click_target(label);
    return t && t->visible ? t : nullptr;
  };
  for (int i = 0; i < kAppearFrames && !shown(); ++i) frame(nullptr);
  // A menu item: its menus first, each opened by a click on its header ("File/", then
  // "File/Open recent/"), unless it is open already.
  for (size_t slash = label.find('/');
       !shown() && slash != std::string::npos && slash + 1 < label.size();
       slash = label.find('/', slash + 1)) {
    const std::string menu = label.substr(0, slash + 1);
    const ClickTarget* header = find_click_target(menu);
    if (!header) break;
    if (!header->pressed) click_widget(menu, frame);
    for (int i = 0; i < kAppearFrames && !shown(); ++i) frame(nullptr);
  }
  const ClickTarget* t = find_click_target(label);
  if (!t)
    throw Error("no button or menu item '" + label + "' on screen (shown: " + shown_labels() + ")");
  if (!t->enabled) throw Error("'" + label + "' is disabled");
  if (!t->visible) {
    scroll_to_click_target(label);
    for (int i = 0; i < kAppearFrames && !shown(); ++i) frame(nullptr);
    t = shown();
    if (!t) throw Error("'" + label + "' is out of sight and does not scroll into it");
  }
  const ImVec2 at((t->min.x + t->max.x) * 0.5f, (t->min.y + t->max.y) * 0.5f);
  mouse(frame, at, false);  // ImGui hovers it in this frame
  t = find_click_target(label);
  if (!t) throw Error("'" + label + "' went away when the mouse came to " + where(at));
  if (!t->hovered && !t->pressed)
    throw Error("'" + label + "' at " + where(at) +
                " does not take the mouse: another window covers it");
  bool pressed = false;
  for (int i = 0; i <= kHoldFrames; ++i) {
    mouse(frame, at, i < kHoldFrames);
    t = find_click_target(label);
    pressed = pressed || (t && t->pressed);
  }
  mouse(frame, ImVec2(-FLT_MAX, -FLT_MAX), false);  // the mouse leaves: no tooltip stays
  if (!pressed) throw Error("ImGui did not take the press on '" + label + "' at " + where(at));
}

}  // namespace isoemp::editor
