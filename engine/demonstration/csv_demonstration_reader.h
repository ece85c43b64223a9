#pragma once

#include <optional>
#include <string>

#include "demonstration/capture_info.h"
#include "demonstration/capture_track.h"
#include "demonstration/demonstration.h"

namespace isoemp {

// The project's demonstration CSV: a header row naming the columns, then one sample per row.
// Columns t, x, y, z (any order; other columns ignored), metres and seconds. Times must rise
// uniformly (within 1 % of the mean step) and are shifted to start at 0. Throws Error naming
// the file and line.
Demonstration read_csv_demonstration(const std::string& path);

// The general CSV track: columns x, y, z; optionally an orientation as a quaternion
// (qw, qx, qy, qz) or a rotation vector in radians (rx, ry, rz); times from a column t or,
// without one, from `rate` [Hz]. Units "m" unless a comment line "# units: mm" (or cm)
// before the header says otherwise. An empty or NaN position marks an invalid sample.
CaptureTrack read_csv_track(const std::string& path, std::optional<double> rate = std::nullopt);
// What a CSV file offers (its columns, rate, frames and units), as `isoemp import --list` prints
// it.
CaptureInfo read_csv_info(const std::string& path, std::optional<double> rate = std::nullopt);

}  // namespace isoemp
