#pragma once

#include <string>
#include <vector>

#include <imgui.h>

namespace isoemp::editor {

// What a script's `click LABEL` can press, as the last frame drew it. Debian's ImGui 1.86 is
// built without the test engine's hooks, so each labelled button, menu item, menu, tab and
// checkbox notes its rectangle right after ImGui submits it; the click then goes through
// ImGui's mouse input at that rectangle, as a person's does (widget_click.h).
struct ClickTarget {
  std::string label;  // as scripts name it: "Run", "Edit/Undo", "File/" (the menu), "Use"
  std::string shown;  // the text drawn when it says more ("Use (mean of 2)"), else empty
  ImVec2 min, max;    // the part of the widget not clipped away, window pixels
  bool enabled = true;
  bool visible = true;           // not clipped away, in a window that is shown
  bool hovered = false;          // ImGui took the mouse to be over it
  bool pressed = false;          // the widget returned true or became active this frame
  const void* window = nullptr;  // ImGui's root window, for which is in front
};

// Call right after the widget with what it returned; returns it unchanged.
bool clickable(bool pressed, const std::string& label, const std::string& shown = "");
// ImGui::BeginMenu, noted as "LABEL/" (or "PARENT/LABEL/" inside an open menu "PARENT/").
bool clickable_menu(const char* label, const std::string& path);
// ImGui::BeginCombo, noted as `path` ("LABEL/"); its items are then "LABEL/ITEM".
bool clickable_combo(const char* label, const char* preview, const std::string& path);

// The frames' records: build_ui starts a frame's with begin_click_frame() and ends them with
// end_click_frame(); that frame's list is then the one scripts read, until the next ends.
void begin_click_frame();
void end_click_frame();
const std::vector<ClickTarget>& last_click_targets();
// The target named `label` (or showing it) in the last frame, the front-most when several
// are; nullptr when none was drawn.
const ClickTarget* find_click_target(const std::string& label);
// The next frame scrolls its window so that `label` is in sight.
void scroll_to_click_target(const std::string& label);

}  // namespace isoemp::editor
