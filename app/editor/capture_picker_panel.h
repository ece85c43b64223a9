#pragma once

namespace isoemp::editor {

class CapturePicker;

// The picker's window over the 3D view: a filter field, the markers (label, valid %,
// description; tick several for their mean) or the joints as a tree, and Use / Cancel.
// Returns true when the user pressed Use, leaving `open` to the caller, which closes the picker
// once it has applied the choice; `open` turns false on Cancel or the window's close button.
bool draw_capture_picker(CapturePicker& picker, bool& open, float x, float y);

}  // namespace isoemp::editor
