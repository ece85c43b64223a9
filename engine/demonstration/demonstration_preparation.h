#pragma once

#include <string>

#include <Eigen/Core>

#include "demonstration/capture_track.h"
#include "demonstration/demonstration.h"
#include "demonstration/demonstration_options.h"

namespace isoemp {

// Turns a capture track into a Demonstration, in this order: units to metres, the up axis
// onto +z, trim, fill gaps of invalid samples (linear; slerp for orientations; held at the
// ends) up to max_gap, smooth (centred moving average whose window shrinks near the ends so
// the end points stay), resample (linear; slerp), the origin (the first sample or the centroid
// moved to D's origin, or as in the file). Times start at 0. Throws Error naming the file for
// what cannot be done (unknown units, a gap longer than max_gap, a trim outside the file,
// fewer than 2 samples left).
Demonstration prepare_demonstration(const CaptureTrack& track, const DemonstrationOptions& options);
// The most samples a prepared demonstration may have (after trim and resampling): beyond it
// the search's matrices would exhaust memory (docs/reliability.md "Limits").
constexpr int kMaxDemonstrationSamples = 1000000;
// Refuses a track whose times are not finite and strictly increasing or whose valid samples
// hold a non-finite coordinate, naming the file and the frame (from 1).
void check_capture_track(const CaptureTrack& track);

// Metres per unit for "m", "cm", "mm" (case-insensitive; also the spelled-out names).
// Throws Error naming `where` for anything else.
double metres_per_unit(const std::string& units, const std::string& where);

// The rotation taking a capture whose up axis is `axis` ("x", "y", "z") to one that is z-up,
// keeping it right-handed: y-up is a +90 deg turn about x, (x, y, z) -> (x, -z, y); x-up a
// -90 deg turn about y, (x, y, z) -> (-z, y, x). Throws Error naming `where` otherwise.
Eigen::Matrix3d up_axis_rotation(const std::string& axis, const std::string& where);

}  // namespace isoemp
