#pragma once

#include <string>
#include <vector>

#include "demonstration/capture_info.h"
#include "demonstration/capture_track.h"

namespace isoemp {

// OpenSim/Motion Analysis TRC marker text: the PathFileType line, a line of header keys
// (DataRate, NumFrames, NumMarkers, Units, ...) and their values, the marker names
// (Frame#, Time, then one name per X/Y/Z triple), the X1 Y1 Z1 line, then one row per
// frame. Tab separated (blank separated accepted when a line has no tab). Empty or NaN
// cells mark a lost marker. Throws Error "FILE:LINE: ...".
CaptureInfo read_trc_info(const std::string& path);

// The track of one marker, or the mean of several (valid where all of them are).
CaptureTrack read_trc_track(const std::string& path, const std::vector<std::string>& markers);

}  // namespace isoemp
