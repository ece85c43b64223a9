#pragma once

#include <functional>
#include <string>

namespace isoemp::editor {

// One frame of the editor with `input` run before ImGui reads it (EditorHost::frame's), as the
// caller paces frames (a script in a window, a test on OSMesa).
using InputFrame = std::function<void(const std::function<void()>& input)>;

// A script's `click LABEL`, as a person does it: the mouse moves to the widget's rectangle as
// the last frame drew it (click_targets.h), presses there for a few frames and lets go, through
// ImGui's input; a menu item opens its menus first ("Edit/Undo": Edit, then Undo). Throws Error
// saying why it could not be pressed: not drawn (listing what is), disabled, out of sight,
// covered by another window, or ImGui did not take the press.
void click_widget(const std::string& label, const InputFrame& frame);

}  // namespace isoemp::editor
