#pragma once

#include <string>

#include "demonstration/capture_info.h"
#include "demonstration/capture_track.h"
#include "demonstration/demonstration.h"
#include "demonstration/demonstration_options.h"

namespace isoemp {

// The format to read `path` as: `format` when given (csv, trc, c3d, bvh), else guessed from
// the extension. Throws Error naming `where` when neither says.
std::string demonstration_format(const std::string& path, const std::string& format,
                                 const std::string& where);

// What the file offers (rate, units, frames, markers or joints), for `isoemp import --list`.
CaptureInfo inspect_capture(const std::string& path, const DemonstrationOptions& options = {});

// The chosen point of the file, as it stands in the file.
CaptureTrack read_capture_track(const std::string& path, const DemonstrationOptions& options);

// Reads with the right reader and prepares (prepare_demonstration): what a scene loads.
Demonstration load_demonstration(const std::string& path, const DemonstrationOptions& options);

}  // namespace isoemp
