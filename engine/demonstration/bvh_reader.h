#pragma once

#include <string>

#include "demonstration/capture_info.h"
#include "demonstration/capture_track.h"

namespace isoemp {

// BVH skeleton motion through assimp: the joint hierarchy with its offsets and per-frame
// channels. A joint's world position and orientation per frame are the product of the
// local transforms from the root down. BVH states no unit: the track says "cm" (the usual
// one, e.g. the CMU library's conversions); override it with the options' units. Throws
// Error naming the file and assimp's reason (with the line where it gives one).
CaptureInfo read_bvh_info(const std::string& path);
// The world position and orientation of `joint` over every frame, in the file's units.
CaptureTrack read_bvh_track(const std::string& path, const std::string& joint);

}  // namespace isoemp
