#pragma once

#include <string>
#include <vector>

#include "demonstration/capture_info.h"
#include "demonstration/capture_track.h"

namespace isoemp {

// C3D motion capture (c3d.org): the 512-byte header, the parameter section (POINT:LABELS,
// LABELS2.., RATE, UNITS, SCALE) and the 3D point data, integer (scaled by POINT:SCALE > 0)
// or float (POINT:SCALE < 0). Processor types 84 (Intel), 85 (DEC: little-endian words,
// VAX floats) and 86 (SGI/MIPS: big-endian). A negative residual word marks an invalid
// sample. Every size is checked against the file: a truncated or corrupted file throws
// Error "FILE: byte N: ...".
CaptureInfo read_c3d_info(const std::string& path);

// The track of one marker, or the mean of several (valid where all of them are).
CaptureTrack read_c3d_track(const std::string& path, const std::vector<std::string>& markers);

}  // namespace isoemp
