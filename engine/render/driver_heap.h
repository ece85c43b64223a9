#pragma once

namespace isoemp {

// Lets the process keep the heap it frees between frames instead of returning it to the
// kernel. Mesa's llvmpipe frees and reallocates buffer storage on every frame whose vertices
// change (the editor's panels and plots stream theirs anew each frame); glibc gives a freed
// top of heap over 128 KB back to the kernel and then faults in zeroed pages for the next
// frame, which was half the editor's frame time at 1280 x 800. Called by every GL context;
// once per process. Costs at most 256 MB of freed heap kept resident.
void keep_freed_heap_for_gl();

}  // namespace isoemp
