#pragma once

#include <string>

namespace isoemp::editor {

class EditorHost;

// `isoemp edit SCENE --script FILE`: a plain-text script of user actions, one a line,
// addressing things by what the user sees (labels, JSON paths of the scene), never by pixels:
//   open PATH | drop PATH... | set JSONPATH VALUE | pick JSONPATH VALUE | click LABEL |
//   key CHORD | type TEXT | run N | wait SECONDS | screenshot PATH | export results DIR |
//   expect JSONPATH VALUE | expect-status TEXT
// `click LABEL` presses the widget drawn with that label with the mouse, through ImGui's input,
// as a person does (a menu item as "Edit/Undo", a menu as "Edit/", a tab, a picker's marker);
// `pick` ticks the labels in the capture picker and presses its Use the same way.
// `expect-status` first waits (up to 10 s) for the search to have read the last edit.
// '#' starts a comment (to the line's end); arguments with spaces go in double quotes. Returns at
// the end; a bad line, an unknown label or a failed expect throws ScriptFailure "FILE:LINE: ...".
struct ScriptFailure {
  std::string message;
};
void run_editor_script(EditorHost& host, const std::string& file, bool headless);

}  // namespace isoemp::editor
