#pragma once

#include <string>
#include <vector>

#include "demonstration/capture_info.h"
#include "demonstration/capture_track.h"

namespace isoemp {

// C3D motion capture (c3d.org): the 512-byte header, the parameter section and the 3D point
// data (analog words interleaved are skipped), integer (scaled by POINT:SCALE > 0) or float
// (POINT:SCALE < 0). Processor types 84 (Intel), 85 (DEC: little-endian words, VAX floats)
// and 86 (SGI/MIPS: big-endian). The variants vendors write are read by the rules in
// README "Demonstrations from motion capture": the frame count from the header, POINT:FRAMES
// (int or float), POINT:LONG_FRAMES or TRIAL:ACTUAL_START_FIELD/ACTUAL_END_FIELD, the data
// start from the header or POINT:DATA_START, labels from POINT:LABELS, LABELS2.., blank and
// repeated labels renamed. A negative residual, or a zero point with a zero residual, marks
// an invalid sample. Every size is checked against the file: a truncated or corrupted file
// throws Error "FILE: byte N: ..." naming what disagreed, except point data that ends early
// (counts claiming more frames than the file holds, or a file cut inside a frame): its whole
// frames are read, as ezc3d does, with a warning; no whole frame at all is an error.
CaptureInfo read_c3d_info(const std::string& path);

// The track of one marker, or the mean of several (valid where all of them are); `markers`
// as select_markers takes them (labels or patterns).
CaptureTrack read_c3d_track(const std::string& path, const std::vector<std::string>& markers);

}  // namespace isoemp
