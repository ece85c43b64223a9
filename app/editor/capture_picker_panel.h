#pragma once

namespace isoemp::editor {

class CapturePicker;

// The picker's window over the 3D view: a filter field, the markers (label, valid %,
// description; tick several for their mean) or the joints as a tree, and Use / Cancel.
// Returns true when the user pressed Use; `open` turns false on Use or Cancel.
bool draw_capture_picker(CapturePicker& picker, bool& open, float x, float y);

}  // namespace isoemp::editor
